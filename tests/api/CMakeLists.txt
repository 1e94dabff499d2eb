# The embedding API through its public headers only (ps1x::ps1x carries no internal include
# path), and an installed package used by a separate consumer project.
ps1x_add_test(api_test SOURCES api_test.cc LIBS ps1x::ps1x)
ps1x_add_test(api_edges_test SOURCES edges_test.cc LIBS ps1x::ps1x)
ps1x_add_test(api_no_vulkan_test SOURCES no_vulkan_test.cc LIBS ps1x::ps1x)
ps1x_add_test(api_cache_test SOURCES cache_test.cc LIBS ps1x::ps1x)
# Every scene of testdata/scenes through RunScene and CheckScene, against `ps1x check`.
ps1x_add_test(api_scenes_test SOURCES scenes_test.cc LIBS ps1x::ps1x nlohmann_json::nlohmann_json)
target_compile_definitions(api_scenes_test PRIVATE PS1X_BINARY="$<TARGET_FILE:ps1x>")
add_dependencies(api_scenes_test ps1x)

# `cmake --install` (component Development) into a fresh prefix, then configure, build and run
# tests/api/consumer against it with find_package(ps1x CONFIG REQUIRED). A sanitizer build's
# libraries need the sanitizer runtimes at the consumer's link step.
set(consumer_link_flags "")
if(PS1X_SANITIZE)
  set(consumer_link_flags "-fsanitize=address,undefined -fno-sanitize=vptr")
endif()
add_test(NAME api_install_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DPS1X_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DPS1X_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DPS1X_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DPS1X_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DPS1X_GENERATOR=${CMAKE_GENERATOR}
                 "-DPS1X_CONSUMER_LINK_FLAGS=${consumer_link_flags}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(api_install_consumer PROPERTIES TIMEOUT 300)

# The C API from a C99 program (no gtest: a C program that counts its failed checks).
add_executable(ps1x_c_api_test c_api_test.c)
set_target_properties(ps1x_c_api_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                 C_EXTENSIONS OFF)
target_link_libraries(ps1x_c_api_test PRIVATE ps1x::ps1x)
target_compile_options(ps1x_c_api_test PRIVATE -Wall -Wextra -Wshadow -Wpedantic
                                               -Wstrict-prototypes $<$<BOOL:${PS1X_WERROR}>:-Werror>)
ps1x_sanitizer_executable(ps1x_c_api_test)
add_test(NAME api_c_test COMMAND ps1x_c_api_test)
