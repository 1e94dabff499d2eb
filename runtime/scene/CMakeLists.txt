# ps1x_image: image files through OpenImageIO (kept apart: its headers and library are slow).
add_library(ps1x_image STATIC image_io.cc)
target_include_directories(ps1x_image PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_image PRIVATE PkgConfig::OIIO PUBLIC ps1x_io)
ps1x_target_warnings(ps1x_image)

# ps1x_scene: scene files, procedural textures, loading a scene for the interpreter. Image
# files are read through a reader the caller passes (scene::ReadImage from ps1x_image), so
# programs without image files do not load OpenImageIO.
add_library(ps1x_scene STATIC scene.cc scene_reader.cc scene_texture.cc scene_geometry.cc
  scene_expect.cc scene_post.cc json_locator.cc scene_loader.cc scene_textures.cc scene_probes.cc)
target_include_directories(ps1x_scene PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_scene
  PUBLIC ps1x_frontend ps1x_interp ps1x_texture ps1x_semantics ps1x_geometry ps1x_io
  PRIVATE nlohmann_json::nlohmann_json glm::glm)
ps1x_target_warnings(ps1x_scene)
# Gradient inputs are evaluated in float32 exactly as documented (no fused multiply-add).
ps1x_no_fp_contract(ps1x_scene)
