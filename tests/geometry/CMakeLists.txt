# Mesh generation and the reference rasterizer (no device needed).
ps1x_add_test(geometry_test SOURCES mesh_test.cc raster_test.cc LIBS ps1x_geometry)
ps1x_no_fp_contract(geometry_test)

# A Vulkan mesh draw against the reference rasterizer (skipped without a device).
ps1x_add_test(geometry_vulkan_test SOURCES vulkan_mesh_test.cc ../vulkan/vulkan_test_env.cc
              LIBS ps1x_geometry ps1x_vulkan)

# The scene key "geometry": parsing, loading and the reference render.
ps1x_add_test(geometry_scene_test SOURCES geometry_scene_test.cc LIBS ps1x_scene)
