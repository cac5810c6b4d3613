# One short program per use case; binaries go to bin/.
function(ds_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE DeformableSurface::DeformableSurface ds_warnings)
  target_compile_definitions(${name} PRIVATE DS_DATA_DIR="${DS_DATA_DIR}")
endfunction()

ds_add_example(point_set_tangent_planes)
