# ps1x_frontend: sources, diagnostics, the IR, lexer, parser, printer, validator, and the
# token-stream reader and writer (bytecode/).
add_subdirectory(support)
file(GLOB PS1X_FRONTEND_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/bytecode/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/ir/*.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/validate/*.cc)
add_library(ps1x_frontend STATIC ${PS1X_FRONTEND_SOURCES})
target_include_directories(ps1x_frontend PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(ps1x_frontend PUBLIC ps1x_support PRIVATE Boost::wave)
ps1x_target_warnings(ps1x_frontend)
add_subdirectory(semantics)
