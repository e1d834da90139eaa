find_package(benchmark REQUIRED)
add_executable(cdpr_benchmarks ModelBenchmarks.cpp BackendBenchmarks.cpp)
target_link_libraries(cdpr_benchmarks PRIVATE cdpr_arena benchmark::benchmark_main)
target_include_directories(cdpr_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(cdpr_benchmarks PRIVATE CDPR_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Not a timing: the conditioning of the branch's two formulations over sub-boxes of a case.
add_executable(cdpr_conditioning ConditioningProbe.cpp)
target_link_libraries(cdpr_conditioning PRIVATE cdpr_io)
