# Benchmarks (Google Benchmark). Not part of ctest's timing: numbers are printed, never asserted.
find_package(benchmark REQUIRED)
add_executable(bench_bake bake_bench.cpp)
target_link_libraries(bench_bake PRIVATE inkbake_core inkfin_test_support benchmark::benchmark)
