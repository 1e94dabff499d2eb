# The token-stream front end: hand-written encodings, the corpus round trip (text, tokens,
# IR and GLSL), the golden token lists, the malformed-stream corpus, and the command line.
ps1x_add_test(ps1x_bytecode_test
  SOURCES encoding_test.cc round_trip_test.cc errors_test.cc test_corpus.cc
  LIBS ps1x_backend ps1x_frontend nlohmann_json::nlohmann_json)

ps1x_add_test(ps1x_bytecode_cli_test SOURCES cli_test.cc)
target_compile_definitions(ps1x_bytecode_cli_test PRIVATE PS1X_EXE="$<TARGET_FILE:ps1x>")
add_dependencies(ps1x_bytecode_cli_test ps1x)

# CompileBytecode through the public header only.
ps1x_add_test(ps1x_bytecode_api_test SOURCES api_test.cc LIBS ps1x::ps1x)
