find_package(benchmark REQUIRED)

add_executable(rrsim_bench_foundation foundation_bench.cpp)
target_link_libraries(rrsim_bench_foundation PRIVATE rrsim::import benchmark::benchmark rrsim_warnings)
target_compile_definitions(rrsim_bench_foundation PRIVATE RRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
