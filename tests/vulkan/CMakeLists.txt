ps1x_add_test(vulkan_draw_test SOURCES draw_test.cc texture_test.cc vulkan_test_env.cc
              LIBS ps1x_vulkan ps1x_spirv)
ps1x_add_test(vulkan_no_device_test SOURCES no_device_test.cc LIBS ps1x_vulkan)
# Translated ps.1.x shaders through the GLSL writer, glslang and the reflection.
ps1x_add_test(vulkan_translated_test SOURCES translated_test.cc vulkan_test_env.cc
              LIBS ps1x_vulkan ps1x_backend ps1x_spirv ps1x_frontend)
# The traced variant: same image, registers equal to the interpreter's TracePixel.
ps1x_add_test(vulkan_trace_test SOURCES trace_test.cc vulkan_test_env.cc
              LIBS ps1x_vulkan ps1x_backend ps1x_spirv ps1x_frontend ps1x_interp)
ps1x_no_fp_contract(vulkan_trace_test)
