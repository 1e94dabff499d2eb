# Installs the Development component of the build at PS1X_BUILD_DIR into a fresh prefix under
# PS1X_WORK_DIR, then builds and runs consumers of the installed package. Any failing step
# fails the test.
#
#  1. PS1X_CONSUMER_DIR (C++): find_package(ps1x CONFIG REQUIRED), ps1x::ps1x.
#  2. PS1X_C_CONSUMER_DIR (C, the C API): find_package(ps1x COMPONENTS compile), ps1x::compile.
#     Neither the configure step nor the program may reach Vulkan, OpenImageIO or
#     nlohmann-json: the consumer's CMake cache has no entry of theirs, and the executable
#     needs neither libvulkan nor libOpenImageIO.
#  3. The same C program and the C++ consumer compiled and linked with nothing but
#     `pkg-config --cflags --libs ps1x-compile` (ps1x).
#  4. PS1X_CLI_DIR (optional): the `ps1x` command line's sources (runtime/cli) copied alone
#     into the work folder and built against the install (PS1X_CLI_CONSUMER_DIR), so that
#     they can include nothing but the public headers; the program then compiles a shader
#     and runs a scene (PS1X_CLI_SCENE) on the reference interpreter.
#
# PS1X_SHARED_CHECK (optional): the build is a shared one; the libraries must then export only
# the API (every exported function is in namespace ps1x or starts with ps1x_).
foreach(var PS1X_BUILD_DIR PS1X_CONSUMER_DIR PS1X_C_CONSUMER_DIR PS1X_WORK_DIR
            PS1X_CXX_COMPILER PS1X_C_COMPILER PS1X_GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_test.cmake needs -D${var}=...")
  endif()
endforeach()

set(prefix ${PS1X_WORK_DIR}/prefix)
file(REMOVE_RECURSE ${PS1X_WORK_DIR})
file(MAKE_DIRECTORY ${PS1X_WORK_DIR})

function(run_step name)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step("install" ${CMAKE_COMMAND} --install ${PS1X_BUILD_DIR} --prefix ${prefix}
         --component Development)
foreach(f include/ps1x/ps1x.h include/ps1x/ps1x_vulkan.h include/ps1x/ps1x_c.h
          include/ps1x/ps1x_export.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
file(GLOB_RECURSE config ${prefix}/*/ps1xConfig.cmake)
file(GLOB_RECURSE pc_files ${prefix}/*/pkgconfig/ps1x.pc ${prefix}/*/pkgconfig/ps1x-compile.pc)
list(LENGTH pc_files pc_count)
if(NOT config OR NOT pc_count EQUAL 2)
  message(FATAL_ERROR "the install lacks ps1xConfig.cmake, ps1x.pc or ps1x-compile.pc")
endif()
list(GET pc_files 0 pc_file)
get_filename_component(pc_dir ${pc_file} DIRECTORY)

# PS1X_CONSUMER_LINK_FLAGS (optional): linker flags a sanitizer build's libraries need. Such a
# consumer runs without the leak check: it lacks the no-op dlclose of the project's own
# sanitizer executables, so a leak inside the unloaded Vulkan driver could not be suppressed
# (the API's own tests run with the leak check).
set(run_env ${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/lib)
if(PS1X_CONSUMER_LINK_FLAGS)
  list(APPEND run_env ASAN_OPTIONS=detect_leaks=0)
endif()
function(build_consumer source_dir build_dir)
  run_step("configure ${source_dir}" ${CMAKE_COMMAND} -S ${source_dir} -B ${build_dir}
           -G ${PS1X_GENERATOR} -DCMAKE_CXX_COMPILER=${PS1X_CXX_COMPILER}
           -DCMAKE_C_COMPILER=${PS1X_C_COMPILER}
           -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_PREFER_CONFIG=ON
           "-DCMAKE_EXE_LINKER_FLAGS=${PS1X_CONSUMER_LINK_FLAGS}" ${ARGN})
  run_step("build ${source_dir}" ${CMAKE_COMMAND} --build ${build_dir} -j 2)
endfunction()

# 1. The C++ consumer of ps1x::ps1x.
build_consumer(${PS1X_CONSUMER_DIR} ${PS1X_WORK_DIR}/consumer-build)
run_step("run the C++ consumer" ${run_env} ${PS1X_WORK_DIR}/consumer-build/ps1x_consumer)
if(NOT step_output MATCHES "consumer: ok")
  message(FATAL_ERROR "the consumer did not report success:\n${step_output}")
endif()
message(STATUS "${step_output}")

# 2. The C consumer of ps1x::compile alone.
set(c_build ${PS1X_WORK_DIR}/c-consumer-build)
build_consumer(${PS1X_C_CONSUMER_DIR} ${c_build})
file(READ ${c_build}/CMakeCache.txt cache)
foreach(dependency Vulkan OpenImageIO OIIO nlohmann)
  if(cache MATCHES "${dependency}")
    message(FATAL_ERROR "configuring a consumer of ps1x::compile looked for ${dependency}")
  endif()
endforeach()
file(GLOB c_program ${c_build}/ps1x_example_c_compile)
run_step("read the C consumer's dependencies" readelf -d ${c_program})
if(step_output MATCHES "libvulkan|OpenImageIO")
  message(FATAL_ERROR "the consumer of ps1x::compile needs Vulkan or OpenImageIO:\n${step_output}")
endif()
run_step("run the C consumer" ${run_env} ${c_program})
message(STATUS "${step_output}")

# 3. pkg-config, for build systems other than CMake.
set(pkg_env ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${pc_dir})
run_step("pkg-config ps1x-compile" ${pkg_env} pkg-config --cflags --libs ps1x-compile)
string(STRIP "${step_output}" compile_flags)
if(compile_flags MATCHES "vulkan|OpenImageIO")
  message(FATAL_ERROR "ps1x-compile.pc names Vulkan or OpenImageIO: ${compile_flags}")
endif()
separate_arguments(compile_flags UNIX_COMMAND "${compile_flags}")
separate_arguments(link_flags UNIX_COMMAND "${PS1X_CONSUMER_LINK_FLAGS}")
file(GLOB c_sources ${PS1X_C_CONSUMER_DIR}/*.c)
# A sanitizer build's libraries need the C++ sanitizer runtimes, which only the C++ driver
# links: the program is then compiled as C and linked by the C++ compiler.
set(c_linker ${PS1X_C_COMPILER})
if(PS1X_CONSUMER_LINK_FLAGS)
  set(c_linker ${PS1X_CXX_COMPILER})
endif()
run_step("compile the C consumer" ${PS1X_C_COMPILER} -std=c99 -c ${c_sources}
         -o ${PS1X_WORK_DIR}/c-consumer.o ${compile_flags})
run_step("link the C consumer with pkg-config" ${c_linker} ${PS1X_WORK_DIR}/c-consumer.o
         -o ${PS1X_WORK_DIR}/c-consumer-pkgconfig ${compile_flags} ${link_flags})
run_step("run the pkg-config C consumer" ${run_env} ${PS1X_WORK_DIR}/c-consumer-pkgconfig)
run_step("pkg-config ps1x" ${pkg_env} pkg-config --cflags --libs ps1x)
string(STRIP "${step_output}" runtime_flags)
separate_arguments(runtime_flags UNIX_COMMAND "${runtime_flags}")
file(GLOB cxx_sources ${PS1X_CONSUMER_DIR}/*.cc)
run_step("compile the C++ consumer with pkg-config" ${PS1X_CXX_COMPILER} -std=c++20
         ${cxx_sources} -o ${PS1X_WORK_DIR}/consumer-pkgconfig ${runtime_flags} ${link_flags})
run_step("run the pkg-config C++ consumer" ${run_env} ${PS1X_WORK_DIR}/consumer-pkgconfig)
if(NOT step_output MATCHES "consumer: ok")
  message(FATAL_ERROR "the pkg-config consumer did not report success:\n${step_output}")
endif()

# 4. The command line, built from its own sources against the install alone.
if(PS1X_CLI_DIR)
  set(cli_src ${PS1X_WORK_DIR}/cli-src)
  file(MAKE_DIRECTORY ${cli_src}/runtime)
  file(COPY ${PS1X_CLI_DIR} DESTINATION ${cli_src}/runtime)
  build_consumer(${PS1X_CLI_CONSUMER_DIR} ${PS1X_WORK_DIR}/cli-build
                 -DPS1X_CLI_SOURCE_DIR=${cli_src})
  set(cli ${PS1X_WORK_DIR}/cli-build/ps1x)
  file(WRITE ${PS1X_WORK_DIR}/cli.psh "ps.1.1\nmul r0, v0, c3\n")
  run_step("the installed-package command line compiles" ${run_env} ${cli} compile
           ${PS1X_WORK_DIR}/cli.psh --emit glsl)
  if(NOT step_output MATCHES "#version 450")
    message(FATAL_ERROR "ps1x compile printed no GLSL:\n${step_output}")
  endif()
  run_step("the installed-package command line runs a scene" ${run_env} ${cli} run
           ${PS1X_CLI_SCENE} --json)
  if(NOT step_output MATCHES "\"failed\": ?0")
    message(FATAL_ERROR "ps1x run of ${PS1X_CLI_SCENE} failed:\n${step_output}")
  endif()
endif()

# A shared build exports the API and nothing else of its own: every exported function is
# ps1x::... or ps1x_... (weak instantiations of standard templates aside).
if(PS1X_SHARED_CHECK)
  file(GLOB shared_libs ${prefix}/lib/libps1x.so ${prefix}/lib/libps1x_compile.so)
  list(LENGTH shared_libs shared_count)
  if(NOT shared_count EQUAL 2)
    message(FATAL_ERROR "the shared install lacks libps1x.so or libps1x_compile.so")
  endif()
  foreach(lib IN LISTS shared_libs)
    run_step("list the symbols of ${lib}" nm -D -C --defined-only ${lib})
    string(REPLACE "\n" ";" symbols "${step_output}")
    set(foreign "")
    foreach(line IN LISTS symbols)
      if(line MATCHES "^[0-9a-f]+ [TDBR] (.*)$")
        set(name "${CMAKE_MATCH_1}")
        if(NOT name MATCHES "ps1x" AND NOT name MATCHES "^_(init|fini)$")
          list(APPEND foreign "${name}")
        endif()
      endif()
    endforeach()
    if(foreign)
      list(JOIN foreign "\n  " foreign)
      message(FATAL_ERROR "${lib} exports symbols outside the API:\n  ${foreign}")
    endif()
  endforeach()
  message(STATUS "the shared libraries export only the API")
endif()
