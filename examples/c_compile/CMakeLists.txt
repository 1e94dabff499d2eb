# ps1x from C: the compile of the vulkan_renderer example's shaders, with its resource layout
# and vertex shader, through <ps1x/ps1x_c.h>.
# The C API needs only the compile component (ps1x::compile).
cmake_minimum_required(VERSION 3.25)
# Alone (not inside the ps1x build), the example is a project of its own over an install.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(ps1x_c_compile LANGUAGES C CXX)  # CXX: the library is C++, linked with its runtime
  find_package(ps1x 0.1 CONFIG REQUIRED COMPONENTS compile)
endif()
add_executable(ps1x_example_c_compile main.c)
set_target_properties(ps1x_example_c_compile PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(ps1x_example_c_compile PRIVATE ps1x::compile)
if(COMMAND ps1x_sanitizer_executable)
  target_compile_options(ps1x_example_c_compile PRIVATE -Wall -Wextra -Wpedantic
                                                        $<$<BOOL:${PS1X_WERROR}>:-Werror>)
  ps1x_sanitizer_executable(ps1x_example_c_compile)
endif()
add_test(NAME example_c_compile COMMAND ps1x_example_c_compile)
