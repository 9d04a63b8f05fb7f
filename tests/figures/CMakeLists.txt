# Figures, the HTML report and the progress bar of `whirl` (issue 9). The figure tests run
# the `whirl` program (gnuplot); the browser test opens the report in headless chromium
# (several seconds per page: labelled slow).
whirl_add_test(test_figures test_progress.cpp test_figures.cpp)
target_link_libraries(test_figures PRIVATE whirl_app)
add_dependencies(test_figures whirl)
target_compile_definitions(test_figures PRIVATE WHIRL_EXE="$<TARGET_FILE:whirl>")

# The terminal test of the progress bar where no pseudo-terminal can be opened (/dev/pts
# hidden in a private mount namespace): it must skip, not fail. Skipped (77) where such a
# namespace cannot be made.
add_test(NAME progress_without_pty
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_pty_test.sh $<TARGET_FILE:test_figures>)
set_tests_properties(progress_without_pty PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)

add_executable(test_report_browser test_report_browser.cpp)
target_link_libraries(test_report_browser PRIVATE GTest::gtest GTest::gtest_main whirl_warnings)
target_compile_definitions(test_report_browser PRIVATE WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                       WHIRL_EXE="$<TARGET_FILE:whirl>")
add_dependencies(test_report_browser whirl ${WHIRL_PLUGINS})
gtest_discover_tests(test_report_browser DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)
