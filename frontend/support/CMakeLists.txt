# ps1x_support: header-only definitions every layer shares: PS1X_CHECK/PS1X_UNREACHABLE
# (check.h) and ps1x::Error, Result<T>, Status (result.h).
add_library(ps1x_support INTERFACE)
target_include_directories(ps1x_support INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
