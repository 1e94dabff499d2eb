cmake_minimum_required(VERSION 3.25)
project(ps1x VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PS1X_WERROR "Treat warnings as errors" OFF)
option(PS1X_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PS1X_FUZZ "Build the libFuzzer targets (clang only)" OFF)
option(PS1X_BUILD_TESTS "Build the tests" ON)
option(PS1X_BUILD_BENCH "Build the benchmarks" ON)
option(PS1X_BUILD_EXAMPLES "Build the examples (and run them as tests)" ON)
option(PS1X_DEBUG_LINES_ONLY
       "Keep only line tables in the debug information: a third of the disk, backtraces still name lines"
       OFF)
option(PS1X_TEST_SHARED_BUILD
       "Add a test that builds and installs a shared (BUILD_SHARED_LIBS) copy of the libraries" OFF)
# BUILD_SHARED_LIBS makes the embedding libraries (ps1x::compile, ps1x::ps1x) shared; the
# libraries below them stay static (position-independent) and are linked into them. Everything
# is compiled with hidden visibility so that only the PS1X_API declarations are exported.
if(BUILD_SHARED_LIBS)
  set(CMAKE_C_VISIBILITY_PRESET hidden)
  set(CMAKE_CXX_VISIBILITY_PRESET hidden)
  set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
endif()

# Full DWARF is nine tenths of every test executable (each links the libraries statically): a
# RelWithDebInfo build takes 4.1 GiB with it and 1.3 GiB with line tables only.
if(PS1X_DEBUG_LINES_ONLY)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-gline-tables-only)
  else()
    add_compile_options(-g1)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Ps1xWarnings)
include(Ps1xSanitizers)
include(Ps1xDependencies)

add_subdirectory(frontend)
add_subdirectory(backend)
add_subdirectory(runtime)

if(PS1X_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PS1X_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PS1X_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

include(Ps1xInstall)
