# The SDK as users install it (issue 14 item 6): an out-of-tree analysis plugin built against
# this build's installation, and an installation of a build without the test packages.

# install this build, build analysis_example/ against it, list, run and check it (~30 s)
add_test(NAME sdk_analysis_example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_analysis_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/analysis_work $<TARGET_FILE:test_contract>)
set_tests_properties(sdk_analysis_example PROPERTIES TIMEOUT 300 LABELS sdk)

# a build configured without tests and benchmarks (GoogleTest and Google Benchmark hidden),
# installed, with both out-of-tree examples built against it. It compiles the libraries, the
# plugins and `whirl` once more, at -O0: not in the sanitizer pass (label sdk).
add_test(NAME sdk_install_without_test_packages
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_install_test.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install_work)
set_tests_properties(sdk_install_without_test_packages PROPERTIES TIMEOUT 2400 LABELS sdk)
