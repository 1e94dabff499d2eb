# The embedding libraries behind the public headers (runtime/include/ps1x), in two parts:
#
# ps1x_compile (ps1x::compile): Compile, CompileBytecode, ResolvePrecision, DisassembleSpirv,
#   the reflection, the shader cache of <ps1x/ps1x_cache.h> and the C API of <ps1x/ps1x_c.h>:
#   the front end, the GLSL writer and glslang, with no Vulkan, OpenImageIO or JSON library
#   among its dependencies.
# ps1x_api (ps1x::ps1x, the file libps1x): everything else in <ps1x/ps1x.h> and
#   <ps1x/ps1x_vulkan.h> (the reference interpreter, the Vulkan runner, scene files), and the
#   power-function toolkit of <ps1x/ps1x_pow.h> and the fuzz campaign of <ps1x/ps1x_fuzz.h>,
#   over ps1x_compile.
#
# Both are static libraries, or shared ones with BUILD_SHARED_LIBS, which then export only the
# declarations marked PS1X_API (the project builds with hidden visibility, and the static
# libraries linked in, glslang's included, keep their symbols to themselves). Their public
# interface is runtime/include alone; the libraries they wrap are private link dependencies.
#
# ps1x_api_numeric: the NumericProfile <-> NumericModel conversions both libraries use, static
#   and linked into each (in a shared build each library keeps its own hidden copy).
add_library(ps1x_api_numeric STATIC numeric.cc)
target_include_directories(ps1x_api_numeric
  PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include ${PROJECT_SOURCE_DIR})
target_link_libraries(ps1x_api_numeric PRIVATE ps1x_semantics)
ps1x_target_warnings(ps1x_api_numeric)
ps1x_no_fp_contract(ps1x_api_numeric)

add_library(ps1x_compile c_api.cc cache.cc cache_format.cc compile.cc files.cc profile.cc saved.cc
                         vertex.cc)
add_library(ps1x::compile ALIAS ps1x_compile)
set_target_properties(ps1x_compile PROPERTIES EXPORT_NAME compile)
target_include_directories(ps1x_compile
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_features(ps1x_compile PUBLIC cxx_std_20)
target_link_libraries(ps1x_compile
  PRIVATE ps1x_api_numeric ps1x_frontend ps1x_semantics ps1x_texture ps1x_backend ps1x_spirv
          ps1x_io)
ps1x_target_warnings(ps1x_compile)
ps1x_no_fp_contract(ps1x_compile)

add_library(ps1x_api checks.cc devices.cc fuzz.cc pow.cc run.cc scenes.cc)
add_library(ps1x::ps1x ALIAS ps1x_api)
set_target_properties(ps1x_api PROPERTIES EXPORT_NAME ps1x OUTPUT_NAME ps1x)
target_include_directories(ps1x_api PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ps1x_api
  PUBLIC ps1x_compile Vulkan::Headers
  PRIVATE ps1x_api_numeric ps1x_frontend ps1x_semantics ps1x_interp ps1x_scene ps1x_image
          ps1x_vulkan ps1x_vulkan_scene ps1x_compare ps1x_compare_vulkan ps1x_backend ps1x_spirv
          ps1x_pow ps1x_pow_optimize ps1x_fuzz)
ps1x_target_warnings(ps1x_api)
ps1x_no_fp_contract(ps1x_api)

if(BUILD_SHARED_LIBS)
  foreach(lib ps1x_compile ps1x_api)
    set_target_properties(${lib} PROPERTIES VERSION ${PROJECT_VERSION}
                                            SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
    target_link_options(${lib} PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
  endforeach()
endif()
