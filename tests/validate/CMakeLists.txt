# The validator: hand-built IR unit tests, the inline-expectation runner over
# testdata/errors/, and the valid corpora (testdata/parse/, testdata/valid/).
ps1x_add_test(ps1x_validate_test
  SOURCES validate_test.cc errors_test.cc corpus_test.cc test_files.cc
  LIBS ps1x_frontend)
