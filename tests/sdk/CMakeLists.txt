# The SDK as users install it (issue 14 item 6): an out-of-tree analysis plugin built against
# this build's installation, and an installation of a build without the test packages.

# install this build, build analysis_example/ against it, list, run and check it (~30 s)
add_test(NAME sdk_analysis_example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_analysis_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/analysis_work $<TARGET_FILE:test_contract>)
set_tests_properties(sdk_analysis_example PROPERTIES TIMEOUT 300 LABELS sdk)
