add_executable(ps1x_bench_interp bench_interp.cc)
target_link_libraries(ps1x_bench_interp PRIVATE ps1x_interp ps1x_scene benchmark::benchmark)
target_compile_definitions(ps1x_bench_interp PRIVATE PS1X_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ps1x_target_warnings(ps1x_bench_interp)
