# ps1x_interp: the reference interpreter (it samples through ps1x_texture).
# The tiled executor's kernels are compiled for the baseline instruction set and, on x86-64,
# for AVX2 by a target attribute (tiled_kernels.h); both without contraction.
add_library(ps1x_interp STATIC interpreter.cc simple_executor.cc tiled_executor.cc tiled_plan.cc tiled_inputs.cc
                               kernels_baseline.cc kernels_avx2.cc thread_pool.cc
                               post_shader.cc)
target_include_directories(ps1x_interp PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(ps1x_interp PUBLIC ps1x_frontend ps1x_semantics ps1x_texture glm::glm
                                         Threads::Threads)
ps1x_target_warnings(ps1x_interp)
# Bit-exact agreement with the generated GLSL requires separate multiplies and adds.
ps1x_no_fp_contract(ps1x_interp)
# GCC keeps a select of two computed values as a branch when it must assume that a
# floating-point operation may trap, which stops the vectorizer. No value depends on it (it
# is clang's default); it only lets the kernels' loops vectorize.
set_source_files_properties(kernels_baseline.cc kernels_avx2.cc PROPERTIES
                            COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fno-trapping-math>")
