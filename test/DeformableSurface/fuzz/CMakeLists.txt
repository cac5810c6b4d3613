# Fuzz targets (LLVMFuzzerTestOneInput in fuzz_<name>.cpp). With DS_FUZZ (clang, scripts/fuzz.sh)
# they are libFuzzer programs under AddressSanitizer and UndefinedBehaviorSanitizer; otherwise each
# is linked to fuzz_main.cpp and the test suite runs it on its seeds (corpus/<name>) and on the
# inputs that once made it fail (regressions/<name>).
set(DS_FUZZ_TARGETS gray_image off_mesh point_cloud image_3)

foreach(name ${DS_FUZZ_TARGETS})
  if(DS_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_compile_options(fuzz_${name} PRIVATE -O1 -g -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_main.cpp)
    add_test(NAME test_fuzz_${name}
      COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  target_link_libraries(fuzz_${name} PRIVATE DeformableSurface::DeformableSurface ds_warnings)
  target_compile_definitions(fuzz_${name} PRIVATE DS_DATA_DIR="${DS_DATA_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
endforeach()
