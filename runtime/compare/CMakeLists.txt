# ps1x_compare: frame diffs, heat maps, the classification of differences, the cross-check
# driver (with the GPU side as a callback) and the JSON / HTML reports.
add_library(ps1x_compare STATIC diff.cc cross_check.cc report.cc gpu_trace.cc divergence.cc
                              first_mismatch.cc)
target_include_directories(ps1x_compare PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_compare
  PUBLIC ps1x_scene ps1x_interp ps1x_frontend ps1x_semantics nlohmann_json::nlohmann_json
  PRIVATE ps1x_image)
ps1x_target_warnings(ps1x_compare)
ps1x_no_fp_contract(ps1x_compare)

# ps1x_compare_vulkan: the GPU side of the cross-check, a GpuRunner over the GPU scene runner.
add_library(ps1x_compare_vulkan STATIC vulkan_runner.cc)
target_include_directories(ps1x_compare_vulkan PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_compare_vulkan PUBLIC ps1x_compare PRIVATE ps1x_vulkan_scene ps1x_vulkan)
ps1x_target_warnings(ps1x_compare_vulkan)
