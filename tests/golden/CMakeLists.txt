# The golden outputs (tests/golden/README.md): every bundled model, study and deck, plus cases
# for the analyses, options and plugins the bundled studies do not reach, run through the
# `whirl` program and compared file by file with the recorded outputs (numbers to 1e-12).
find_package(nlohmann_json REQUIRED)
add_executable(test_golden test_golden.cpp)
target_link_libraries(test_golden PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json whirl_warnings)
target_compile_definitions(test_golden PRIVATE WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WHIRL_EXE="$<TARGET_FILE:whirl>")
add_dependencies(test_golden whirl ${WHIRL_PLUGINS})
gtest_discover_tests(test_golden DISCOVERY_TIMEOUT 60 PROPERTIES LABELS golden)
