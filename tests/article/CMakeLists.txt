# The chapter's shaders (testdata/article/): every scene's expectations on the reference
# interpreter, and every program against the ideal function within its derived allowance.
ps1x_add_test(article_test
  SOURCES article_test.cc ${PROJECT_SOURCE_DIR}/bench/article/article_cases.cc
  LIBS ps1x_scene ps1x_pow)
