# ps1x_semantics: what both executors share, below them and above the IR: the NumericModel
# (profiles, --precision), semantics.h, the documented float32 operation order that the
# reference interpreter runs and the GLSL writer emits, and the value analysis that bounds
# those operations' results (built without contraction, as they are).
add_library(ps1x_semantics STATIC numeric_model.cc value_analysis.cc code_domain.cc)
target_include_directories(ps1x_semantics PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_semantics PUBLIC ps1x_frontend)
ps1x_target_warnings(ps1x_semantics)
ps1x_no_fp_contract(ps1x_semantics)
