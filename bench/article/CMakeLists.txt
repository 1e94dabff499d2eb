# The chapter's shaders rendered for the README: reference images in fixed8 and float and the
# ideal image in double precision (testdata/article/images/).
add_executable(ps1x_article_images article_images.cc article_cases.cc)
target_link_libraries(ps1x_article_images PRIVATE ps1x_scene ps1x_image ps1x_pow)
ps1x_target_warnings(ps1x_article_images)
