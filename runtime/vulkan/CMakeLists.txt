# ps1x_vulkan: the headless Vulkan runtime (context, RAII handles, full-screen-quad and mesh
# draws with readback of colour, depth, discard mask and the interpolated inputs).
add_library(ps1x_vulkan STATIC context.cc draw.cc draw_check.cc draw_pipeline.cc draw_readback.cc
                               draw_record.cc draw_resources.cc draw_submit.cc draw_texture.cc
                               pipeline.cc reflection_request.cc resources.cc)
target_include_directories(ps1x_vulkan PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_vulkan PUBLIC Vulkan::Vulkan ps1x_support ps1x_texture
                      PRIVATE ps1x_spirv)
ps1x_target_warnings(ps1x_vulkan)

# ps1x_vulkan_scene: the GPU scene runner (scene_draw.h), a loaded scene translated, compiled
# and drawn on the runtime, and the process's device; used by `ps1x run`, `ps1x check`, the
# fuzz campaign and the embedding API.
add_library(ps1x_vulkan_scene STATIC scene_draw.cc)
target_include_directories(ps1x_vulkan_scene PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_vulkan_scene PUBLIC ps1x_vulkan ps1x_scene ps1x_backend
                                        PRIVATE ps1x_spirv)
ps1x_target_warnings(ps1x_vulkan_scene)
