# ps1x_interp: the reference interpreter (it samples through ps1x_texture).
add_library(ps1x_interp STATIC interpreter.cc)
target_include_directories(ps1x_interp PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_interp PUBLIC ps1x_frontend ps1x_semantics ps1x_texture glm::glm
                                         Threads::Threads)
ps1x_target_warnings(ps1x_interp)
# Bit-exact agreement with the generated GLSL requires separate multiplies and adds.
ps1x_no_fp_contract(ps1x_interp)
