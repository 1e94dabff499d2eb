# Installs the Development component of the build at PS1X_BUILD_DIR into a fresh prefix under
# PS1X_WORK_DIR, configures and builds the consumer project at PS1X_CONSUMER_DIR against it,
# and runs the consumer. Any failing step fails the test.
foreach(var PS1X_BUILD_DIR PS1X_CONSUMER_DIR PS1X_WORK_DIR PS1X_CXX_COMPILER PS1X_GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_test.cmake needs -D${var}=...")
  endif()
endforeach()

set(prefix ${PS1X_WORK_DIR}/prefix)
set(build ${PS1X_WORK_DIR}/consumer-build)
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
foreach(f include/ps1x/ps1x.h include/ps1x/ps1x_vulkan.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
file(GLOB_RECURSE config ${prefix}/*/ps1xConfig.cmake)
if(NOT config)
  message(FATAL_ERROR "the install lacks ps1xConfig.cmake")
endif()

# PS1X_CONSUMER_LINK_FLAGS (optional): linker flags a sanitizer build's libraries need. Such a
# consumer runs without the leak check: it lacks the no-op dlclose of the project's own
# sanitizer executables, so a leak inside the unloaded Vulkan driver could not be suppressed
# (the API's own tests run with the leak check).
set(run_env "")
if(PS1X_CONSUMER_LINK_FLAGS)
  set(run_env ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0)
endif()
run_step("configure" ${CMAKE_COMMAND} -S ${PS1X_CONSUMER_DIR} -B ${build}
         -G ${PS1X_GENERATOR} -DCMAKE_CXX_COMPILER=${PS1X_CXX_COMPILER}
         -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_PACKAGE_PREFER_CONFIG=ON
         "-DCMAKE_EXE_LINKER_FLAGS=${PS1X_CONSUMER_LINK_FLAGS}")
run_step("build" ${CMAKE_COMMAND} --build ${build} -j 2)
run_step("run" ${run_env} ${build}/ps1x_consumer)
if(NOT step_output MATCHES "consumer: ok")
  message(FATAL_ERROR "the consumer did not report success:\n${step_output}")
endif()
message(STATUS "${step_output}")
