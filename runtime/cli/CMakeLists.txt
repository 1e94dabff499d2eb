# The ps1x executable: a thin layer over the public API (runtime/include/ps1x).
file(GLOB PS1X_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(ps1x ${PS1X_CLI_SOURCES})
target_link_libraries(ps1x PRIVATE
  ps1x::ps1x                            # `run`, `check`, `trade`, `devices`
  ps1x_frontend ps1x_semantics ps1x_io  # `compile`, and `compile --precision`
  ps1x_backend ps1x_spirv               # `compile --emit glsl|spirv|spirv-asm` and `--reflect`
  ps1x_scene ps1x_image                 # `run` on the reference interpreter
  ps1x_vulkan ps1x_vulkan_scene         # `run --backend vulkan`, `devices`, `--device`
  ps1x_compare ps1x_compare_vulkan      # `check`: the GPU-versus-reference cross-check
  ps1x_pow ps1x_pow_optimize            # `pow`, and `pow optimize` on the interpreter
  ps1x_fuzz                             # `fuzz`: random programs cross-checked on the device
  CLI11::CLI11 nlohmann_json::nlohmann_json)
ps1x_target_warnings(ps1x)
ps1x_sanitizer_executable(ps1x)
