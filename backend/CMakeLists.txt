# The backend: the GLSL writer and its reflection (ps1x_backend), then GLSL to SPIR-V (ps1x_spirv).
add_subdirectory(glsl)
add_subdirectory(spirv)
