# The ps1x executable: a thin layer over the public API (runtime/include/ps1x).
file(GLOB PS1X_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_executable(ps1x ${PS1X_CLI_SOURCES})
# It includes only the public headers (<ps1x/...>) and its own (runtime/cli); the install test
# builds these sources against the installed package alone.
target_include_directories(ps1x PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ps1x PRIVATE ps1x::ps1x CLI11::CLI11 nlohmann_json::nlohmann_json)
ps1x_target_warnings(ps1x)
ps1x_sanitizer_executable(ps1x)
