# ps1x_spirv: GLSL to SPIR-V with glslang (linked in-process), validation and disassembly with
# SPIRV-Tools. Only targets that produce SPIR-V link it, so glslang stays out of the others.
add_library(ps1x_spirv STATIC compiler.cc)
target_include_directories(ps1x_spirv PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_spirv
  PUBLIC ps1x_frontend
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          SPIRV-Tools-static Threads::Threads)
ps1x_target_warnings(ps1x_spirv)
