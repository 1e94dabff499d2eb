# ps1x_api (exported as ps1x::ps1x): the embedding library behind <ps1x/ps1x.h>. Its public
# interface is only runtime/include; the libraries it wraps are private link dependencies.
add_library(ps1x_api STATIC c_api.cc cache.cc cache_format.cc compile.cc profile.cc run.cc
                            saved.cc scenes.cc)
add_library(ps1x::ps1x ALIAS ps1x_api)
set_target_properties(ps1x_api PROPERTIES EXPORT_NAME ps1x)
target_include_directories(ps1x_api
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_features(ps1x_api PUBLIC cxx_std_20)
target_link_libraries(ps1x_api
  PUBLIC Vulkan::Headers
  PRIVATE ps1x_frontend ps1x_semantics ps1x_interp ps1x_scene ps1x_image ps1x_vulkan
          ps1x_vulkan_scene ps1x_compare ps1x_compare_vulkan ps1x_backend ps1x_spirv)
ps1x_target_warnings(ps1x_api)
ps1x_no_fp_contract(ps1x_api)
