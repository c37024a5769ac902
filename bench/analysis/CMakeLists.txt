find_package(benchmark REQUIRED)
add_executable(bench_dtw dtw_bench.cpp)
target_link_libraries(bench_dtw PRIVATE ballast_analysis benchmark::benchmark ballast_warnings)
