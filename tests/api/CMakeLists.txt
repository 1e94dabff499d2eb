# The embedding API through its public headers only (ps1x::ps1x carries no internal include
# path), and an installed package used by a separate consumer project.
ps1x_add_test(api_test SOURCES api_test.cc LIBS ps1x::ps1x)
ps1x_add_test(api_edges_test SOURCES edges_test.cc LIBS ps1x::ps1x)
ps1x_add_test(api_no_vulkan_test SOURCES no_vulkan_test.cc LIBS ps1x::ps1x)
ps1x_add_test(api_cache_test SOURCES cache_test.cc LIBS ps1x::ps1x)
# CompileInput, the token-stream texts, bytecode_error and CompileOptions::optimize.
ps1x_add_test(api_compile_input_test SOURCES compile_input_test.cc LIBS ps1x::ps1x)
# <ps1x/ps1x_pow.h>: the power-function fit, multiplier tables, emission and optimization.
ps1x_add_test(api_pow_test SOURCES pow_test.cc LIBS ps1x::ps1x)
# <ps1x/ps1x_fuzz.h>: a short campaign on the device, the seed rule and the option checks.
ps1x_add_test(api_fuzz_test SOURCES fuzz_test.cc LIBS ps1x::ps1x nlohmann_json::nlohmann_json)
# LoadScene / RunScene / CheckScene on a loaded Scene, devices, frame images and files.
ps1x_add_test(api_scene_api_test SOURCES scene_api_test.cc LIBS ps1x::ps1x)
# CompileOptions::layout: reflection and code per option, and RunVulkan through each layout.
ps1x_add_test(api_layout_test SOURCES layout_test.cc LIBS ps1x::ps1x)
ps1x_add_test(api_layout_vulkan_test SOURCES layout_vulkan_test.cc LIBS ps1x::ps1x)
# The alpha test and fog: reflection, errors, reference values and RunVulkan against the reference.
ps1x_add_test(api_post_shader_test SOURCES post_shader_test.cc LIBS ps1x::ps1x)
# CompileOptions::constants: compiled in, keyed, saved, checked at the draw, against the device.
ps1x_add_test(api_known_constants_test SOURCES known_constants_test.cc known_inputs_test.cc
              LIBS ps1x::ps1x)
# MakePassThroughVertexShader; links a pipeline with raw Vulkan calls on a ps1x device.
ps1x_add_test(api_layout_vertex_test SOURCES layout_vertex_test.cc LIBS ps1x::ps1x Vulkan::Vulkan)
# Every scene of testdata/scenes through RunScene and CheckScene, against `ps1x check`.
ps1x_add_test(api_scenes_test SOURCES scenes_test.cc LIBS ps1x::ps1x nlohmann_json::nlohmann_json)
target_compile_definitions(api_scenes_test PRIVATE PS1X_BINARY="$<TARGET_FILE:ps1x>")
add_dependencies(api_scenes_test ps1x)

# `cmake --install` (component Development) into a fresh prefix, then build and run consumers
# against it: tests/api/consumer with find_package(ps1x CONFIG REQUIRED), examples/c_compile
# with the compile component alone, and both through pkg-config (install_test.cmake). A
# sanitizer build's libraries need the sanitizer runtimes at the consumer's link step.
set(consumer_link_flags "")
if(PS1X_SANITIZE)
  set(consumer_link_flags "-fsanitize=address,undefined -fno-sanitize=vptr")
endif()
set(install_test_args
    -DPS1X_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DPS1X_C_CONSUMER_DIR=${PROJECT_SOURCE_DIR}/examples/c_compile
    -DPS1X_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DPS1X_C_COMPILER=${CMAKE_C_COMPILER}
    -DPS1X_GENERATOR=${CMAKE_GENERATOR}
    "-DPS1X_CONSUMER_LINK_FLAGS=${consumer_link_flags}"
    -DPS1X_CLI_DIR=${PROJECT_SOURCE_DIR}/runtime/cli
    -DPS1X_CLI_CONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cli_consumer
    -DPS1X_CLI_SCENE=${PROJECT_SOURCE_DIR}/testdata/scenes/1.0_add.json)
add_test(NAME api_install_consumer
         COMMAND ${CMAKE_COMMAND} -DPS1X_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DPS1X_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test ${install_test_args}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(api_install_consumer PROPERTIES TIMEOUT 900)

# PS1X_TEST_SHARED_BUILD: configure and build the embedding libraries of this source tree with
# BUILD_SHARED_LIBS (in the build folder's shared_build/, reused by later runs), then run the
# same install test on it, with the check that only the API is exported. A first run builds
# the libraries again (about 10 minutes on 2 cores), so the option is off by default.
if(PS1X_TEST_SHARED_BUILD AND NOT BUILD_SHARED_LIBS)
  set(shared_dir ${CMAKE_CURRENT_BINARY_DIR}/shared_build)
  add_test(NAME api_shared_build_configure
           COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${shared_dir}/build
                   -G ${CMAKE_GENERATOR} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
                   -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
                   -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                   -DBUILD_SHARED_LIBS=ON -DPS1X_BUILD_TESTS=OFF -DPS1X_BUILD_BENCH=OFF
                   -DPS1X_BUILD_EXAMPLES=OFF -DPS1X_WERROR=${PS1X_WERROR}
                   -DPS1X_SANITIZE=${PS1X_SANITIZE})
  add_test(NAME api_shared_build
           COMMAND ${CMAKE_COMMAND} --build ${shared_dir}/build --target ps1x_api)
  add_test(NAME api_shared_install_consumer
           COMMAND ${CMAKE_COMMAND} -DPS1X_BUILD_DIR=${shared_dir}/build
                   -DPS1X_WORK_DIR=${shared_dir}/install_test -DPS1X_SHARED_CHECK=ON
                   ${install_test_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(api_shared_build_configure PROPERTIES FIXTURES_SETUP ps1x_shared_config)
  set_tests_properties(api_shared_build PROPERTIES TIMEOUT 3600
                       FIXTURES_REQUIRED ps1x_shared_config FIXTURES_SETUP ps1x_shared_build)
  set_tests_properties(api_shared_install_consumer PROPERTIES TIMEOUT 300
                       FIXTURES_REQUIRED ps1x_shared_build)
endif()

# The C API from a C99 program (no gtest: a C program that counts its failed checks).
add_executable(ps1x_c_api_test c_api_test.c)
set_target_properties(ps1x_c_api_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                                                 C_EXTENSIONS OFF)
target_link_libraries(ps1x_c_api_test PRIVATE ps1x::compile)
target_compile_options(ps1x_c_api_test PRIVATE -Wall -Wextra -Wshadow -Wpedantic
                                               -Wstrict-prototypes $<$<BOOL:${PS1X_WERROR}>:-Werror>)
ps1x_sanitizer_executable(ps1x_c_api_test)
add_test(NAME api_c_test COMMAND ps1x_c_api_test)
