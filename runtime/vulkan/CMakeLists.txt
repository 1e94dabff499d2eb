# ps1x_vulkan: the headless Vulkan runtime (context, RAII handles, full-screen-quad draws with
# readback of colour, depth, discard mask and the interpolated inputs).
file(GLOB PS1X_VULKAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(ps1x_vulkan STATIC ${PS1X_VULKAN_SOURCES})
target_include_directories(ps1x_vulkan PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_vulkan PUBLIC Vulkan::Vulkan ps1x_support ps1x_texture
                      PRIVATE glslang::glslang glslang::SPIRV
                              glslang::glslang-default-resource-limits)
ps1x_target_warnings(ps1x_vulkan)
