# ps1x_test_support: helpers shared by the test suites (files, temporary folders, goldens,
# running a command and capturing its output).
add_library(ps1x_test_support STATIC files.cc golden.cc process.cc)
target_include_directories(ps1x_test_support PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_test_support PUBLIC GTest::gtest ps1x_support)
ps1x_target_warnings(ps1x_test_support)

ps1x_add_test(ps1x_test_support_test SOURCES support_test.cc)
