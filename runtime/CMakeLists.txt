# The runtime, each library after those it links: file output, textures, the reference
# interpreter, geometry, scenes, the power-function toolkit, the Vulkan runtime, the
# cross-check, the fuzzer, the embedding API, and the ps1x executable over all of them.
add_subdirectory(io)
add_subdirectory(texture)
add_subdirectory(interpreter)
add_subdirectory(geometry)
add_subdirectory(scene)
add_subdirectory(pow)
add_subdirectory(vulkan)
add_subdirectory(compare)
add_subdirectory(fuzz)
add_subdirectory(api)
add_subdirectory(cli)
