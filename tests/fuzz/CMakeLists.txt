# libFuzzer harnesses for the readers (configure with clang and -DPLASTER_FUZZ=ON; see run.sh).
foreach(format stl off obj ply vtu vtk)
  add_executable(fuzz_${format} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE PLASTER_FUZZ_EXTENSION=".${format}")
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${format} PRIVATE plaster_io plaster_core)
endforeach()
