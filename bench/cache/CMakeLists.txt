add_executable(ps1x_bench_cache bench_cache.cc)
target_link_libraries(ps1x_bench_cache PRIVATE ps1x::ps1x benchmark::benchmark)
ps1x_target_warnings(ps1x_bench_cache)
