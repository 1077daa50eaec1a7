# libFuzzer targets, one per reader (clang: cmake -DKIN_FUZZ=ON; `make fuzz` runs them).
foreach(target lammps_dump extxyz h5md)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/formats/src)
  target_link_libraries(fuzz_${target} PRIVATE kin::formats hdf5::hdf5 ZLIB::ZLIB)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# The library itself is instrumented for coverage and checks.
target_compile_options(formats PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_compile_options(kin PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
