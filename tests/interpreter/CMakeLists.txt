ps1x_add_test(ps1x_interp_test
  SOURCES arith_test.cc texture_ops_test.cc sampler_test.cc sampler_lanes_test.cc texture_test.cc
          fetch_range_test.cc
          run_test.cc post_shader_test.cc test_util.cc
  LIBS ps1x_interp)
ps1x_no_fp_contract(ps1x_interp_test)
# The tiled executor against the simple one on random programs (tiled_test.cc).
# The plan's use of the value analysis (tiled_plan_test.cc).
ps1x_add_test(ps1x_interp_tiled_test SOURCES tiled_test.cc tiled_plan_test.cc test_util.cc
  LIBS ps1x_interp ps1x_fuzz ps1x_scene)
ps1x_no_fp_contract(ps1x_interp_tiled_test)
# Gradient inputs against their pixel arrays, and the colour output's opt-out (io_test.cc).
ps1x_add_test(ps1x_interp_io_test SOURCES io_test.cc LIBS ps1x_interp ps1x_fuzz ps1x_scene)
ps1x_no_fp_contract(ps1x_interp_io_test)
# The result-pipeline kernels against semantics.h (finish_kernels_test.cc).
ps1x_add_test(ps1x_interp_finish_test SOURCES finish_kernels_test.cc LIBS ps1x_interp ps1x_fuzz)
ps1x_no_fp_contract(ps1x_interp_finish_test)
