# The command line's error handling as a table: every subcommand against unreadable,
# unwritable, full-disk, FIFO and oversized inputs and outputs (exit code, message, and that no
# partial file is left).
ps1x_add_test(cli_errors_test SOURCES cli_errors_test.cc LIBS)
target_compile_definitions(cli_errors_test PRIVATE PS1X_BINARY="$<TARGET_FILE:ps1x>")
add_dependencies(cli_errors_test ps1x)
# Messages: byte order mark, operand counts, suggestions, scene keys, paths, decoder output.
ps1x_add_test(cli_messages_test SOURCES cli_messages_test.cc LIBS ps1x_frontend)
target_compile_definitions(cli_messages_test PRIVATE PS1X_BINARY="$<TARGET_FILE:ps1x>")
add_dependencies(cli_messages_test ps1x)
# The HTML report in headless Chromium (skipped without the `chromium` package).
ps1x_add_test(report_browser_test SOURCES report_browser_test.cc LIBS ps1x_compare ps1x_image)
# The README's pictures: the script that makes them runs (into a scratch folder) and succeeds.
add_test(NAME readme_images
         COMMAND bash ${PROJECT_SOURCE_DIR}/docs/images/make-images.sh $<TARGET_FILE:ps1x>
                 ${CMAKE_CURRENT_BINARY_DIR}/readme_images)
# `ps1x trade`: errors against the truth derived by hand.
ps1x_add_test(trade_test SOURCES trade_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(trade_test PRIVATE PS1X_BINARY="$<TARGET_FILE:ps1x>")
add_dependencies(trade_test ps1x)
