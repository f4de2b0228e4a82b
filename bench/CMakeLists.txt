# Google Benchmark programs (never run in CI). See docs/performance.md.
add_executable(bulkshift_bench dem_bench.cpp)
target_link_libraries(bulkshift_bench PRIVATE bulkshift_assess benchmark::benchmark bulkshift_flags)
target_compile_definitions(bulkshift_bench PRIVATE BULKSHIFT_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}")
