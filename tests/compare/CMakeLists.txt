# The comparison library on hand-built frames and a scripted GPU (no device needed).
ps1x_add_test(compare_test
  SOURCES diff_test.cc cross_check_test.cc report_test.cc
  LIBS ps1x_compare ps1x_image)
ps1x_no_fp_contract(compare_test)
# The first diverging instruction (scripted GPU traces, trace-buffer decoding).
ps1x_add_test(compare_divergence_test SOURCES divergence_test.cc LIBS ps1x_compare)
ps1x_no_fp_contract(compare_divergence_test)

# The cross-check of every corpus scene on the Vulkan device (skipped without one).
# With it, the scene runner's specialization on what a scene states.
ps1x_add_test(check_corpus_test SOURCES check_corpus_test.cc scene_facts_test.cc
              LIBS ps1x_compare_vulkan ps1x_image)

# `ps1x check` itself over every corpus scene.
ps1x_add_test(check_command_test SOURCES check_command_test.cc
              LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(check_command_test PRIVATE PS1X_BINARY="$<TARGET_FILE:ps1x>")
add_dependencies(check_command_test ps1x)
