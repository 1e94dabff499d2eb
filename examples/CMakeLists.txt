# Examples of embedding ps1x, built with the main build (PS1X_BUILD_EXAMPLES) and run as tests.
# They use only the public headers and the targets an installed package provides, so each
# also builds alone against an install: cmake -S examples/NAME -B build-NAME
# -DCMAKE_PREFIX_PATH=PREFIX.
add_subdirectory(vulkan_renderer)
add_subdirectory(c_compile)
