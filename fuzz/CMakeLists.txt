# libFuzzer targets, one per reader (clang: cmake -DKIN_FUZZ=ON; `make fuzz` runs them).
foreach(target lammps_dump extxyz h5md h5md_reader mercury vtk kin_stream)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/formats/src)
  target_link_libraries(fuzz_${target} PRIVATE kin::formats kin::kin hdf5::hdf5 ZLIB::ZLIB)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# kin-shear's checkpoint reader, and the program that writes its seed.
add_executable(fuzz_checkpoint fuzz_checkpoint.cpp)
target_link_libraries(fuzz_checkpoint PRIVATE kin::sim ZLIB::ZLIB)
target_compile_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer,address,undefined)
add_executable(make_checkpoint_seed make_checkpoint_seed.cpp)
target_link_libraries(make_checkpoint_seed PRIVATE kin::sim)
target_link_options(make_checkpoint_seed PRIVATE -fsanitize=address,undefined)
# kin's H5MD reader process, which fuzz_h5md reads through, with the same checks (a crash of
# kin's own code there is an error line to fuzz_h5md; fuzz_h5md_reader finds those).
target_link_options(kin-h5md-reader PRIVATE -fsanitize=address,undefined)
add_dependencies(fuzz_h5md kin-h5md-reader)
# The libraries themselves are instrumented for coverage and checks.
target_compile_options(formats PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_compile_options(kin PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_compile_options(kin_sim PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
