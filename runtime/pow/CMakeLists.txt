# ps1x_pow: the non-integer power function x^n ~ max(A*x + B, 0)^m (fit, multiplier tables,
# shader emission).
add_library(ps1x_pow STATIC fit.cc range.cc emit.cc)
target_include_directories(ps1x_pow PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_pow PUBLIC ps1x_support)
ps1x_target_warnings(ps1x_pow)

# ps1x_pow_optimize: constants tuned by measuring emitted programs on the reference
# interpreter under a precision model.
add_library(ps1x_pow_optimize STATIC optimize.cc)
target_link_libraries(ps1x_pow_optimize PUBLIC ps1x_pow ps1x_interp ps1x_frontend ps1x_semantics)
ps1x_target_warnings(ps1x_pow_optimize)
