# Sanitizer and fuzzer builds. UBSan's vptr check needs RTTI for every polymorphic class it
# sees, and Debian's glslang is built without RTTI, so that one check is left out.
if(PS1X_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(PS1X_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PS1X_FUZZ needs clang (libFuzzer)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# ps1x_sanitizer_executable(TARGET): in sanitizer builds, links the no-op dlclose of
# cmake/sanitizer/no_dlclose.cc into an executable so that leak reports at exit name the
# library they come from.
function(ps1x_sanitizer_executable target)
  if(PS1X_SANITIZE)
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/sanitizer/no_dlclose.cc)
  endif()
endfunction()
