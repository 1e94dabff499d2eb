# GPU benchmarks: frame time of the numeric profiles on the headless Vulkan runtime and the
# compile time of the ps1x pipeline. ps1x_bench_gpu_common is shared with bench/pow.
add_library(ps1x_bench_gpu_common STATIC shader_bench.cc)
target_include_directories(ps1x_bench_gpu_common PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_bench_gpu_common
  PUBLIC ps1x_vulkan ps1x_backend ps1x_spirv ps1x_interp ps1x_frontend ps1x_semantics)
ps1x_target_warnings(ps1x_bench_gpu_common)

add_executable(ps1x_bench_gpu gpu_profiles.cc)
target_link_libraries(ps1x_bench_gpu PRIVATE ps1x_bench_gpu_common CLI11::CLI11
                                             nlohmann_json::nlohmann_json)
ps1x_target_warnings(ps1x_bench_gpu)
target_compile_definitions(ps1x_bench_gpu PRIVATE PS1X_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(ps1x_bench_quantize quantize_forms.cc)
target_link_libraries(ps1x_bench_quantize PRIVATE ps1x_bench_gpu_common CLI11::CLI11
                                                  nlohmann_json::nlohmann_json)
ps1x_target_warnings(ps1x_bench_quantize)
ps1x_no_fp_contract(ps1x_bench_quantize)
