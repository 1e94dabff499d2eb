# ps1x_tradeoff: x^n methods on ps.1.x (the chapter's approximation, successive
# multiplication, lookup textures, GLSL pow): error against cost, one table and one SVG plot.
# The GPU part shares bench/gpu's ps1x_bench_gpu_common.
add_executable(ps1x_tradeoff tradeoff.cc addition_chain.cc ideal_eval.cc plot.cc)
target_link_libraries(ps1x_tradeoff PRIVATE ps1x_bench_gpu_common ps1x_pow ps1x_interp
                                            CLI11::CLI11)
ps1x_target_warnings(ps1x_tradeoff)
