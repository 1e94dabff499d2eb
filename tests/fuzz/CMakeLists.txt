# The parser fuzzer: libFuzzer with PS1X_FUZZ=ON (clang), otherwise a gtest that replays the
# seed corpus (testdata/parse) plus mutations and hand-picked nasty inputs through the same
# invariant checks.
#   CXX=clang++ cmake -B build-fuzz -DPS1X_FUZZ=ON -DPS1X_BUILD_BENCH=OFF
#   ninja -C build-fuzz ps1x_parser_fuzz
#   build-fuzz/tests/fuzz/ps1x_parser_fuzz -max_total_time=60 corpus-dir testdata/parse
if(PS1X_FUZZ)
  add_executable(ps1x_parser_fuzz parser_fuzz.cc parser_fuzz_main.cc)
  target_link_libraries(ps1x_parser_fuzz PRIVATE ps1x_frontend)
  target_link_options(ps1x_parser_fuzz PRIVATE -fsanitize=fuzzer)
  ps1x_target_warnings(ps1x_parser_fuzz)
else()
  ps1x_add_test(ps1x_parser_fuzz_replay_test
    SOURCES parser_fuzz.cc parser_fuzz_replay_test.cc
    LIBS ps1x_frontend)
endif()
