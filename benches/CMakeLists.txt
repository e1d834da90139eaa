find_package(benchmark REQUIRED)
add_executable(cdpr_benchmarks ModelBenchmarks.cpp BackendBenchmarks.cpp)
target_link_libraries(cdpr_benchmarks PRIVATE cdpr_arena benchmark::benchmark_main)
target_compile_definitions(cdpr_benchmarks PRIVATE CDPR_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
