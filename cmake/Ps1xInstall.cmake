# Installation: the ps1x executable, the embedding libraries with the static libraries they
# link, the public headers, a CMake package and pkg-config files, so that an application can
#
#   find_package(ps1x CONFIG REQUIRED)                      # both components
#   target_link_libraries(app PRIVATE ps1x::ps1x)
#   find_package(ps1x CONFIG REQUIRED COMPONENTS compile)   # the compiler alone
#   target_link_libraries(app PRIVATE ps1x::compile)
#
# or `pkg-config --cflags --libs ps1x` (ps1x-compile). Package components: `compile`
# (ps1x::compile: front end, GLSL writer, glslang; no Vulkan, OpenImageIO or JSON library) and
# `runtime` (ps1x::ps1x: the whole API, compile included). Install components: `Runtime` (the
# executable) and `Development` (libraries, headers, package files).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS ps1x RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)

set(PS1X_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ps1x)

# ps1x_link_closure(TARGET OUT): TARGET and every library of the project that it links,
# directly or through another one, in an order a static link accepts (each before those it
# links). A static library needs its private dependencies at the final link, a shared one only
# its interface.
function(ps1x_link_closure target out)
  set(order "")
  set(pending ${target})
  while(pending)
    list(POP_FRONT pending current)
    list(REMOVE_ITEM order ${current})
    list(APPEND order ${current})
    get_target_property(type ${current} TYPE)
    if(type STREQUAL "STATIC_LIBRARY")
      get_target_property(links ${current} LINK_LIBRARIES)
    else()
      get_target_property(links ${current} INTERFACE_LINK_LIBRARIES)
    endif()
    foreach(lib IN LISTS links)
      if(TARGET ${lib})
        get_target_property(imported ${lib} IMPORTED)
        get_target_property(aliased ${lib} ALIASED_TARGET)
        if(aliased)
          set(lib ${aliased})
        endif()
        if(NOT imported)
          list(APPEND pending ${lib})
        endif()
      endif()
    endforeach()
  endwhile()
  set(${out} ${order} PARENT_SCOPE)
endfunction()

ps1x_link_closure(ps1x_compile PS1X_COMPILE_LIBS)
ps1x_link_closure(ps1x_api PS1X_RUNTIME_LIBS)
list(REMOVE_ITEM PS1X_RUNTIME_LIBS ${PS1X_COMPILE_LIBS})

foreach(part COMPILE RUNTIME)
  string(TOLOWER ${part} name)
  string(SUBSTRING ${name} 0 1 first)
  string(TOUPPER ${first} first)
  string(SUBSTRING ${name} 1 -1 rest)
  install(TARGETS ${PS1X_${part}_LIBS}
          EXPORT ps1x${first}${rest}Targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT ps1x${first}${rest}Targets NAMESPACE ps1x::
          FILE ps1x${first}${rest}Targets.cmake
          DESTINATION ${PS1X_INSTALL_CMAKEDIR} COMPONENT Development)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/ps1x
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development
        FILES_MATCHING PATTERN "*.h")

# The package configuration: the dependencies of the requested components' libraries (a
# shared build's libraries carry their own), then their targets.
if(BUILD_SHARED_LIBS)
  set(PS1X_COMPILE_DEPENDENCIES "")
  set(PS1X_RUNTIME_DEPENDENCIES "find_dependency(Vulkan)")
else()
  set(PS1X_COMPILE_DEPENDENCIES [=[
find_dependency(Threads)  # before glslang
find_dependency(glslang CONFIG)
find_dependency(SPIRV-Tools CONFIG)
find_dependency(Boost 1.74 CONFIG COMPONENTS wave)]=])
  set(PS1X_RUNTIME_DEPENDENCIES [=[
find_dependency(Vulkan)
find_dependency(glm CONFIG)
find_dependency(nlohmann_json CONFIG)
find_dependency(PkgConfig)
# OpenImageIO's CMake package is broken on Debian 12; the libraries use its pkg-config file.
if(NOT TARGET PkgConfig::OIIO)
  pkg_check_modules(OIIO QUIET IMPORTED_TARGET OpenImageIO)
  if(NOT TARGET PkgConfig::OIIO)
    set(ps1x_FOUND FALSE)
    set(ps1x_NOT_FOUND_MESSAGE "ps1x needs OpenImageIO (pkg-config module OpenImageIO)")
    return()
  endif()
endif()]=])
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/ps1xConfig.cmake.in
               ${PROJECT_BINARY_DIR}/ps1xConfig.cmake @ONLY)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ps1xConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ps1xConfig.cmake
              ${PROJECT_BINARY_DIR}/ps1xConfigVersion.cmake
        DESTINATION ${PS1X_INSTALL_CMAKEDIR} COMPONENT Development)

# pkg-config files. A shared build's Libs name the libraries alone; a static build's list every
# library of the link in order, the project's and those of the dependencies (glslang,
# SPIRV-Tools, ... as the files their CMake packages name), and the C++ runtime, so that a C
# program links with `pkg-config --libs` alone.
# Visits the link graph below NODE depth first, appending each node's link item after those
# of everything it links (global property PS1X_PC_ORDER); the reverse of that order puts every
# library before the libraries it needs.
function(ps1x_pkgconfig_visit node)
  get_property(visited GLOBAL PROPERTY PS1X_PC_VISITED)
  if(node IN_LIST visited)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY PS1X_PC_VISITED "${node}")
  if(NOT TARGET ${node})
    if(node MATCHES "^-" OR IS_ABSOLUTE "${node}")
      set_property(GLOBAL APPEND PROPERTY PS1X_PC_ORDER "${node}")
    else()
      set_property(GLOBAL APPEND PROPERTY PS1X_PC_ORDER "-l${node}")
    endif()
    return()
  endif()
  get_target_property(type ${node} TYPE)
  get_target_property(imported ${node} IMPORTED)
  if(NOT imported AND type STREQUAL "STATIC_LIBRARY")
    get_target_property(links ${node} LINK_LIBRARIES)
  else()
    get_target_property(links ${node} INTERFACE_LINK_LIBRARIES)
  endif()
  if(NOT links)
    set(links "")
  endif()
  # Children last to first: the final reversal then keeps siblings in their order (one may need
  # the next one without saying so, as glslang's SPIRV-Tools-opt and SPIRV-Tools).
  list(REVERSE links)
  foreach(lib IN LISTS links)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
    if(lib STREQUAL "" OR lib MATCHES "^\\$<")
      continue()  # $<BUILD_INTERFACE:...>: header-only, needed to build the project only
    endif()
    if(TARGET ${lib})
      get_target_property(aliased ${lib} ALIASED_TARGET)
      if(aliased)
        set(lib ${aliased})
      endif()
    endif()
    ps1x_pkgconfig_visit("${lib}")
  endforeach()
  if(type STREQUAL "INTERFACE_LIBRARY")
    return()
  elseif(imported)
    set_property(GLOBAL APPEND PROPERTY PS1X_PC_ORDER "$<TARGET_LINKER_FILE:${node}>")
  else()
    get_target_property(name ${node} OUTPUT_NAME)
    if(NOT name)
      set(name ${node})
    endif()
    set_property(GLOBAL APPEND PROPERTY PS1X_PC_ORDER "-l${name}")
  endif()
endfunction()

# ps1x_pkgconfig_libs(TARGET OUT): the static link line of TARGET, as pkg-config Libs.
function(ps1x_pkgconfig_libs target out)
  set_property(GLOBAL PROPERTY PS1X_PC_VISITED "")
  set_property(GLOBAL PROPERTY PS1X_PC_ORDER "")
  ps1x_pkgconfig_visit(${target})
  get_property(items GLOBAL PROPERTY PS1X_PC_ORDER)
  list(REVERSE items)
  list(JOIN items " " joined)
  set(${out} "${joined}" PARENT_SCOPE)
endfunction()

foreach(pc ps1x-compile:ps1x_compile ps1x:ps1x_api)
  string(REPLACE ":" ";" pc ${pc})
  list(GET pc 0 pc_name)
  list(GET pc 1 pc_target)
  if(BUILD_SHARED_LIBS)
    get_target_property(name ${pc_target} OUTPUT_NAME)
    if(NOT name)
      set(name ${pc_target})
    endif()
    set(libs "-l${name}")
    if(pc_name STREQUAL "ps1x")
      set(libs "${libs} -lps1x_compile")  # its public dependency
    endif()
  else()
    ps1x_pkgconfig_libs(${pc_target} libs)
    set(libs "${libs} -lstdc++ -lm")
  endif()
  if(pc_name STREQUAL "ps1x")
    set(description "Direct3D 8 pixel shaders to GLSL and SPIR-V, the reference interpreter and the Vulkan runner")
  else()
    set(description "Direct3D 8 pixel shaders to GLSL and SPIR-V (the compiler alone)")
  endif()
  file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/pkgconfig/${pc_name}.pc CONTENT
"prefix=\${pcfiledir}/../..
libdir=\${prefix}/${CMAKE_INSTALL_LIBDIR}
includedir=\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}

Name: ${pc_name}
Description: ${description}
Version: ${PROJECT_VERSION}
Cflags: -I\${includedir}
Libs: -L\${libdir} ${libs}
")
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${pc_name}.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT Development)
endforeach()
