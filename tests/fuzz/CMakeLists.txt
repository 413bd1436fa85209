# libFuzzer targets for our two text readers (clang only; -DMINNORM_FUZZ=ON).
# Run, e.g.:  build/tests/fuzz/fuzz_urdf -max_total_time=120 tests/fuzz/corpus_urdf
# (seed corpora: the model files themselves; crashes are written to the working directory).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "MINNORM_FUZZ needs clang (libFuzzer); CMAKE_CXX_COMPILER_ID is ${CMAKE_CXX_COMPILER_ID}: fuzz targets skipped")
  return()
endif()
foreach(name fuzz_urdf fuzz_gait)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE minnorm::minnorm minnorm_project_flags)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -g -O1)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
