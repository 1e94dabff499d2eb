ps1x_add_test(scene_test
  SOURCES scene_parse_test.cc scene_resources_test.cc scene_texture_test.cc
          scene_expect_test.cc scene_post_test.cc
  LIBS ps1x_scene)
ps1x_no_fp_contract(scene_test)

ps1x_add_test(scene_image_test SOURCES image_io_test.cc LIBS ps1x_scene ps1x_image)

# Every scene of testdata/scenes in every profile it lists.
ps1x_add_test(scene_corpus_test SOURCES scene_corpus_test.cc LIBS ps1x_scene ps1x_image)

ps1x_add_test(run_command_test SOURCES run_command_test.cc LIBS ps1x_scene)
target_compile_definitions(run_command_test PRIVATE PS1X_BINARY="$<TARGET_FILE:ps1x>")
add_dependencies(run_command_test ps1x)
