ps1x_add_test(ps1x_frontend_test
  SOURCES lexer_test.cc parser_test.cc parser_errors_test.cc printer_test.cc verify_test.cc
          corpus_test.cc preprocess_test.cc analysis_test.cc
  LIBS ps1x_frontend)

# The compile command, run as a process: exit codes, stdin, -o, diagnostics on stderr.
ps1x_add_test(ps1x_compile_cmd_test SOURCES compile_cmd_test.cc LIBS ps1x_frontend)
target_compile_definitions(ps1x_compile_cmd_test PRIVATE PS1X_EXE="$<TARGET_FILE:ps1x>")
add_dependencies(ps1x_compile_cmd_test ps1x)

# PS1X_CHECK / PS1X_UNREACHABLE (death tests) and Result<T> / Status / Error.
ps1x_add_test(ps1x_support_test SOURCES support_test.cc LIBS ps1x_support)
