# The token-stream front end: hand-written encodings, the corpus round trip (text, tokens,
# IR and GLSL), the golden token lists and the malformed-stream corpus.
ps1x_add_test(ps1x_bytecode_test
  SOURCES encoding_test.cc round_trip_test.cc errors_test.cc test_corpus.cc
  LIBS ps1x_backend ps1x_frontend nlohmann_json::nlohmann_json)
