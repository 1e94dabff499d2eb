# A Vulkan renderer of its own that draws ps1x's SPIR-V behind ps1x's pass-through vertex
# shader, with a resource layout of its own (textures in set 1, constants in push constants),
# a pipeline built from the reflection and the vertex interface, and compares the pixels with
# ps1x::RunReference (exit 77: no Vulkan device).
cmake_minimum_required(VERSION 3.25)
# Alone (not inside the ps1x build), the example is a project of its own over an install.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(ps1x_vulkan_renderer LANGUAGES CXX)
  find_package(ps1x 0.1 CONFIG REQUIRED)
endif()
find_package(Vulkan REQUIRED)

add_executable(ps1x_example_vulkan_renderer main.cc gpu.cc renderer.cc)
set_target_properties(ps1x_example_vulkan_renderer PROPERTIES CXX_STANDARD 20
                                                              CXX_STANDARD_REQUIRED ON)
target_link_libraries(ps1x_example_vulkan_renderer PRIVATE ps1x::ps1x Vulkan::Vulkan)
if(COMMAND ps1x_target_warnings)
  ps1x_target_warnings(ps1x_example_vulkan_renderer)
  ps1x_sanitizer_executable(ps1x_example_vulkan_renderer)
endif()
add_test(NAME example_vulkan_renderer COMMAND ps1x_example_vulkan_renderer)
set_tests_properties(example_vulkan_renderer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
