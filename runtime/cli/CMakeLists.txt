# The ps1x executable: a thin layer over the libraries.
file(GLOB PS1X_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(ps1x ${PS1X_CLI_SOURCES})
target_link_libraries(ps1x PRIVATE ps1x_frontend ps1x_io CLI11::CLI11 nlohmann_json::nlohmann_json)
ps1x_target_warnings(ps1x)
ps1x_sanitizer_executable(ps1x)
# Commands whose libraries exist are compiled in (each helper adds its line here).
# `compile --precision` checks the numeric model before emitting.
target_link_libraries(ps1x PRIVATE ps1x_semantics)
# `run`: scenes and the reference interpreter (image output through ps1x_image).
if(TARGET ps1x_scene)
  target_link_libraries(ps1x PRIVATE ps1x_scene ps1x_image nlohmann_json::nlohmann_json)
  target_compile_definitions(ps1x PRIVATE PS1X_HAVE_RUN_COMMAND)
endif()
# `pow`: the power-function toolkit.
if(TARGET ps1x_pow)
  target_link_libraries(ps1x PRIVATE ps1x_pow nlohmann_json::nlohmann_json)
  target_compile_definitions(ps1x PRIVATE PS1X_HAVE_POW_COMMAND)
endif()
# `pow optimize`: measures emitted programs on the reference interpreter.
if(TARGET ps1x_pow_optimize)
  target_link_libraries(ps1x PRIVATE ps1x_pow_optimize)
  target_compile_definitions(ps1x PRIVATE PS1X_HAVE_POW_OPTIMIZE)
endif()
# `compile --emit glsl|spirv|spirv-asm` and `--reflect`: the GLSL writer and glslang.
if(TARGET ps1x_backend AND TARGET ps1x_spirv)
  target_link_libraries(ps1x PRIVATE ps1x_backend ps1x_spirv)
  target_compile_definitions(ps1x PRIVATE PS1X_HAVE_BACKEND)
endif()
# `run --backend vulkan`: the headless Vulkan runtime (needs the GLSL writer and glslang).
if(TARGET ps1x_vulkan AND TARGET ps1x_backend AND TARGET ps1x_spirv AND TARGET ps1x_scene)
  target_link_libraries(ps1x PRIVATE ps1x_vulkan ps1x_vulkan_scene ps1x_backend ps1x_spirv
                                    ps1x_compare_vulkan)
  target_compile_definitions(ps1x PRIVATE PS1X_HAVE_VULKAN)
else()
  # Without the Vulkan runtime the hook is not compiled (run reports the backend missing).
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/run_vulkan.cc PROPERTY HEADER_FILE_ONLY ON)
endif()
# `check`: the GPU-versus-reference cross-check (the GPU side needs the Vulkan runtime).
if(TARGET ps1x_compare)
  target_link_libraries(ps1x PRIVATE ps1x_compare ps1x_image nlohmann_json::nlohmann_json)
  target_compile_definitions(ps1x PRIVATE PS1X_HAVE_CHECK_COMMAND)
  if(TARGET ps1x_compare_vulkan AND TARGET ps1x_backend AND TARGET ps1x_spirv)
    target_link_libraries(ps1x PRIVATE ps1x_compare_vulkan)
    target_compile_definitions(ps1x PRIVATE PS1X_HAVE_CHECK_VULKAN)
  endif()
endif()
# `fuzz`: random valid programs cross-checked on the device (needs the Vulkan cross-check).
if(TARGET ps1x_fuzz AND TARGET ps1x_compare_vulkan AND TARGET ps1x_backend AND TARGET ps1x_spirv)
  target_link_libraries(ps1x PRIVATE ps1x_fuzz ps1x_compare_vulkan)
  target_compile_definitions(ps1x PRIVATE PS1X_HAVE_FUZZ_COMMAND)
else()
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_cmd.cc PROPERTY HEADER_FILE_ONLY ON)
endif()
