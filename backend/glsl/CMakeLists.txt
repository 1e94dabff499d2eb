# ps1x_backend: ir::Program + NumericModel + sampler variant -> GLSL 450 text and Reflection.
file(GLOB PS1X_GLSL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(ps1x_backend STATIC ${PS1X_GLSL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/../reflection.cc)
target_include_directories(ps1x_backend PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
# nlohmann_json is header-only: needed to build, and not by what links ps1x::compile.
target_link_libraries(ps1x_backend PUBLIC ps1x_frontend ps1x_semantics
                                   PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
ps1x_target_warnings(ps1x_backend)
# def constants are folded with the same float32 operations the shader would execute.
ps1x_no_fp_contract(ps1x_backend)
