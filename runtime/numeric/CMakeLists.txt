add_library(ps1x_numeric STATIC numeric_model.cc)
target_include_directories(ps1x_numeric PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
ps1x_target_warnings(ps1x_numeric)
