include(GoogleTest)
# ps1x_add_test(NAME SOURCES... LIBS ...): one gtest binary, registered with ctest.
function(ps1x_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} ps1x_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PS1X_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  ps1x_target_warnings(${name})
  ps1x_sanitizer_executable(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(support)

foreach(dir frontend bytecode validate numeric interpreter geometry scene backend vulkan compare pow cli fuzz differential api article)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
