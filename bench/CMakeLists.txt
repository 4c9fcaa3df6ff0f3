find_package(benchmark REQUIRED)
add_executable(bench_model bench_model.cc)
target_link_libraries(bench_model PRIVATE fleetplay_core benchmark::benchmark)
