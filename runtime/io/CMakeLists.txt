# ps1x_io: checked, atomic output files and path display, shared by the command line, the
# image writer and the HTML report.
add_library(ps1x_io STATIC file_io.cc)
target_include_directories(ps1x_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_io PUBLIC ps1x_support)
ps1x_target_warnings(ps1x_io)
