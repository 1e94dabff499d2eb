# ps1x_texture: the texture data model (shapes, texel formats and their decoding, sampler and
# stage state) and the CPU sampler, shared by the scene loader, the reference interpreter and
# the Vulkan runtime.
add_library(ps1x_texture STATIC texture.cc sampler.cc fetch_range.cc sampler_lanes.cc sampler_lanes_baseline.cc
                                 sampler_lanes_avx2.cc)
target_include_directories(ps1x_texture PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_texture PUBLIC ps1x_semantics)
ps1x_target_warnings(ps1x_texture)
# The sampler's float32 arithmetic follows a documented order (no fused multiply-add but the
# explicit fma of its lerps). sampler_lanes_avx2.cc enables AVX2 and FMA by a target attribute
# (chosen at run time); contraction stays off there too.
ps1x_no_fp_contract(ps1x_texture)
