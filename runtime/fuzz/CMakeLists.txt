# ps1x_fuzz: the generator of random valid ps.1.x programs and scenes, the reducer, the
# metamorphic variants and the campaign driver of `ps1x fuzz` (the device is a callback).
add_library(ps1x_fuzz STATIC generator.cc generator_operands.cc generator_program.cc
                             generator_scene.cc reduce.cc metamorphic.cc campaign.cc)
target_include_directories(ps1x_fuzz PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_fuzz PUBLIC ps1x_compare ps1x_scene ps1x_frontend ps1x_semantics
                                       nlohmann_json::nlohmann_json)
ps1x_target_warnings(ps1x_fuzz)
ps1x_no_fp_contract(ps1x_fuzz)
