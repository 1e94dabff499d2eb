# All dependencies come from Debian 12 packages (see .ci/install-deps.sh).
find_package(Threads REQUIRED) # must precede glslang (toolchain.md)
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# Boost.Wave: the C preprocessor in front of the ps.1.x parser (frontend/preprocess.h). Its
# CMake package needs those of Boost.Thread and its dependencies (libboost-thread-dev).
find_package(Boost 1.74 CONFIG REQUIRED COMPONENTS wave)
find_package(PkgConfig REQUIRED)
# find_package(OpenImageIO CONFIG) is broken on Debian 12; use pkg-config.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
if(PS1X_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()
if(PS1X_BUILD_BENCH)
  find_package(benchmark CONFIG REQUIRED)
endif()
