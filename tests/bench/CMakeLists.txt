# Benchmarks (Google Benchmark); run by hand, not part of the test suite.
find_package(benchmark REQUIRED)

add_executable(metric_bench metric_bench.cpp)
target_link_libraries(metric_bench PRIVATE vamir::vamir benchmark::benchmark)
vamir_warnings(metric_bench)

add_executable(baselines_bench baselines_bench.cpp)
target_link_libraries(baselines_bench PRIVATE vamir::vamir benchmark::benchmark)
vamir_warnings(baselines_bench)

add_executable(levelset_bench levelset_bench.cpp)
target_link_libraries(levelset_bench PRIVATE vamir::vamir benchmark::benchmark)
vamir_warnings(levelset_bench)

add_executable(seed_bench seed_bench.cpp)
target_link_libraries(seed_bench PRIVATE vamir_topology vamir_cases benchmark::benchmark)
vamir_warnings(seed_bench)

add_executable(explicit_bench explicit_bench.cpp)
target_link_libraries(explicit_bench PRIVATE vamir::vamir benchmark::benchmark)
vamir_warnings(explicit_bench)

add_executable(scaling_bench scaling_bench.cpp)
target_link_libraries(scaling_bench PRIVATE vamir::vamir)
vamir_warnings(scaling_bench)
