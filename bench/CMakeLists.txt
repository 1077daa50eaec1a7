# Benchmarks (make bench), never part of the tests.
add_executable(bench_make_trajectory make_trajectory.cpp)
target_link_libraries(bench_make_trajectory PRIVATE kin::formats)
add_executable(bench_read read_bench.cpp)
target_link_libraries(bench_read PRIVATE kin::formats benchmark::benchmark)
add_executable(bench_gradient gradient_bench.cpp)
target_link_libraries(bench_gradient PRIVATE kin::kin kin::formats benchmark::benchmark)
