# Side-by-side comparisons with CGAL's (and other) peers; each prints one table and writes it as CSV.
function(ds_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE DeformableSurface::DeformableSurface ds_warnings)
  target_compile_definitions(${name} PRIVATE DS_DATA_DIR="${DS_DATA_DIR}")
endfunction()

ds_add_benchmark(bench_point_set_field)
