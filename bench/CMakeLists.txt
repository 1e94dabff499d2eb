add_subdirectory(interpreter)
add_subdirectory(vulkan)
add_subdirectory(gpu)
add_subdirectory(pow)  # links bench/gpu's ps1x_bench_gpu_common
add_subdirectory(article)
add_subdirectory(cache)
