# ps1x_geometry: meshes for lit scenes (a tessellated sphere, a bump-mapped plane) with
# per-vertex attributes computed with GLM, and the reference CPU rasterizer.
add_library(ps1x_geometry STATIC mesh.cc raster.cc)
target_include_directories(ps1x_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_geometry PUBLIC ps1x_support PRIVATE glm::glm)
ps1x_target_warnings(ps1x_geometry)
# Vertex attributes and interpolation are float32 in a documented order (no fused multiply-add).
ps1x_no_fp_contract(ps1x_geometry)
