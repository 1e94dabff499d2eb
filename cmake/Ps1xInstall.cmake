# Installation: the ps1x executable, the embedding library ps1x::ps1x with the static
# libraries it links, its public headers, and a CMake package so that an application can
#
#   find_package(ps1x CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE ps1x::ps1x)
#
# Components: `Runtime` (the executable) and `Development` (libraries, headers, package).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS ps1x RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)

set(PS1X_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ps1x)
# Every library of the project that ps1x::ps1x links, directly or through another one, so
# the exported link closure is complete (imported targets come from find_dependency).
set(PS1X_EXPORTED ps1x_api)
set(pending ps1x_api)
while(pending)
  list(POP_FRONT pending current)
  get_target_property(links ${current} LINK_LIBRARIES)
  if(NOT links)
    set(links "")
  endif()
  foreach(lib IN LISTS links)
    if(TARGET ${lib} AND NOT lib IN_LIST PS1X_EXPORTED)
      get_target_property(imported ${lib} IMPORTED)
      get_target_property(aliased ${lib} ALIASED_TARGET)
      if(NOT imported AND NOT aliased)
        list(APPEND PS1X_EXPORTED ${lib})
        list(APPEND pending ${lib})
      endif()
    endif()
  endforeach()
endwhile()
install(TARGETS ${PS1X_EXPORTED}
        EXPORT ps1xTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/ps1x
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development
        FILES_MATCHING PATTERN "*.h")
install(EXPORT ps1xTargets NAMESPACE ps1x:: FILE ps1xTargets.cmake
        DESTINATION ${PS1X_INSTALL_CMAKEDIR} COMPONENT Development)

# The package configuration: the dependencies of the static libraries, then the targets.
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/ps1xConfig.cmake @ONLY CONTENT [=[
# ps1x @PROJECT_VERSION@: find_package(ps1x CONFIG) provides ps1x::ps1x (<ps1x/ps1x.h>).
include(CMakeFindDependencyMacro)
find_dependency(Threads)  # before glslang
find_dependency(glslang CONFIG)
find_dependency(SPIRV-Tools CONFIG)
find_dependency(Vulkan)
find_dependency(glm CONFIG)
find_dependency(nlohmann_json CONFIG)
find_dependency(Boost 1.74 CONFIG COMPONENTS wave)
find_dependency(PkgConfig)
# OpenImageIO's CMake package is broken on Debian 12; the libraries use its pkg-config file.
if(NOT TARGET PkgConfig::OIIO)
  pkg_check_modules(OIIO QUIET IMPORTED_TARGET OpenImageIO)
  if(NOT TARGET PkgConfig::OIIO)
    set(ps1x_FOUND FALSE)
    set(ps1x_NOT_FOUND_MESSAGE "ps1x needs OpenImageIO (pkg-config module OpenImageIO)")
    return()
  endif()
endif()
include("${CMAKE_CURRENT_LIST_DIR}/ps1xTargets.cmake")
]=])
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ps1xConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ps1xConfig.cmake
              ${PROJECT_BINARY_DIR}/ps1xConfigVersion.cmake
        DESTINATION ${PS1X_INSTALL_CMAKEDIR} COMPONENT Development)
