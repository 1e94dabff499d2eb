# The fuzzers: libFuzzer with PS1X_FUZZ=ON (clang), otherwise gtests that replay the seed
# corpora plus mutations and hand-picked nasty inputs through the same invariant checks.
#   CXX=clang++ cmake -B build-fuzz -DPS1X_FUZZ=ON -DPS1X_BUILD_BENCH=OFF
#   ninja -C build-fuzz ps1x_parser_fuzz ps1x_scene_fuzz ps1x_bytecode_fuzz
#   build-fuzz/tests/fuzz/ps1x_parser_fuzz -max_total_time=60 corpus-dir testdata/parse
#   build-fuzz/tests/fuzz/ps1x_scene_fuzz -max_total_time=60 corpus-dir testdata/scenes
#   build-fuzz/tests/fuzz/ps1x_bytecode_fuzz -max_total_time=45 corpus-dir seed-dir
# (the bytecode seeds are the binary token streams of testdata/parse, see .ci/run)
if(PS1X_FUZZ)
  add_executable(ps1x_parser_fuzz parser_fuzz.cc parser_fuzz_main.cc)
  target_link_libraries(ps1x_parser_fuzz PRIVATE ps1x_frontend)
  target_link_options(ps1x_parser_fuzz PRIVATE -fsanitize=fuzzer)
  ps1x_target_warnings(ps1x_parser_fuzz)
  add_executable(ps1x_scene_fuzz scene_fuzz.cc scene_fuzz_main.cc)
  target_link_libraries(ps1x_scene_fuzz PRIVATE ps1x_scene)
  target_compile_definitions(ps1x_scene_fuzz PRIVATE PS1X_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(ps1x_scene_fuzz PRIVATE -fsanitize=fuzzer)
  ps1x_target_warnings(ps1x_scene_fuzz)
  add_executable(ps1x_bytecode_fuzz bytecode_fuzz.cc bytecode_fuzz_main.cc)
  target_link_libraries(ps1x_bytecode_fuzz PRIVATE ps1x_frontend)
  target_link_options(ps1x_bytecode_fuzz PRIVATE -fsanitize=fuzzer)
  ps1x_target_warnings(ps1x_bytecode_fuzz)
else()
  ps1x_add_test(ps1x_parser_fuzz_replay_test
    SOURCES parser_fuzz.cc parser_fuzz_replay_test.cc
    LIBS ps1x_frontend)
  ps1x_add_test(ps1x_scene_fuzz_replay_test
    SOURCES scene_fuzz.cc scene_fuzz_replay_test.cc
    LIBS ps1x_scene)
  ps1x_add_test(ps1x_bytecode_fuzz_replay_test
    SOURCES bytecode_fuzz.cc bytecode_fuzz_replay_test.cc
    LIBS ps1x_frontend)
endif()
