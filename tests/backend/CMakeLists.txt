# GLSL writer, reflection and SPIR-V tests. The goldens live in testdata/glsl/ (NAME.psh beside
# NAME.psh.<profile>.glsl and NAME.psh.reflect.json); PS1X_UPDATE_GOLDENS=1 rewrites them.
ps1x_add_test(ps1x_backend_test
  SOURCES numeric_helpers_test.cc reflection_test.cc writer_test.cc
  LIBS ps1x_backend ps1x_frontend)
ps1x_add_test(ps1x_glsl_golden_test
  SOURCES golden_test.cc random_ir_test.cc spirv_test.cc
  LIBS ps1x_backend ps1x_spirv ps1x_frontend)
# The traced variant (glsl::Options::trace); goldens in testdata/glsl-trace/.
ps1x_add_test(ps1x_glsl_trace_test SOURCES trace_test.cc
              LIBS ps1x_backend ps1x_spirv ps1x_frontend)
