# The `ps1x` command line built as a consumer of the installed package: its sources
# (runtime/cli, copied under this project's source folder by install_test.cmake) compile
# against the installed public headers and link ps1x::ps1x, CLI11 and nlohmann-json, with no
# other ps1x header or library reachable.
cmake_minimum_required(VERSION 3.20)
project(ps1x_cli_consumer CXX)
find_package(ps1x 0.1 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
file(GLOB sources ${PS1X_CLI_SOURCE_DIR}/runtime/cli/*.cc)
add_executable(ps1x ${sources})
target_include_directories(ps1x PRIVATE ${PS1X_CLI_SOURCE_DIR})
target_compile_features(ps1x PRIVATE cxx_std_20)
target_link_libraries(ps1x PRIVATE ps1x::ps1x CLI11::CLI11 nlohmann_json::nlohmann_json)
