# Bearing models (issue 5): white-box tests link the plugins' object libraries; the contract
# suite runs over every bearing key loaded from the plugin folder (and WHIRL_PLUGIN_PATH).
whirl_add_test(test_bearings
  test_table_bearing.cpp
  test_fluid_film.cpp
  test_ball_bearing.cpp)
target_link_libraries(test_bearings PRIVATE bearing_table_obj bearing_fluid_film_obj bearing_ball_obj)
target_include_directories(test_bearings PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_bearings PRIVATE
  WHIRL_FLUID_TABLE_DIR="${PROJECT_SOURCE_DIR}/plugins/bearing_fluid_film/tables"
  WHIRL_BEARING_TABLE_TOOL="$<TARGET_FILE:whirl-bearing-table>")
add_dependencies(test_bearings whirl-bearing-table)

# the default grid of reynolds_journal against fine grids, L/D 1/16 to 2 (about a minute)
add_executable(test_fluid_film_grid test_fluid_film_grid.cpp)
target_link_libraries(test_fluid_film_grid PRIVATE whirl::kernel GTest::gtest GTest::gtest_main whirl_warnings
                                                   bearing_fluid_film_obj)
target_include_directories(test_fluid_film_grid PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_fluid_film_grid PRIVATE WHIRL_TEST_PLUGIN_DIR="${WHIRL_PLUGIN_BUILD_DIR}"
                           WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WHIRL_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(test_fluid_film_grid ${WHIRL_PLUGINS})
gtest_discover_tests(test_fluid_film_grid DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow TIMEOUT 600)

# contract suite (plugins loaded at run time only)
whirl_add_test(test_bearing_contract test_bearing_contract.cpp)
target_include_directories(test_bearing_contract PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(test_bearing_contract PRIVATE tomlplusplus::tomlplusplus)

# SDK: install into a temporary prefix, build the out-of-tree example against it, run it.
add_test(NAME bearings_sdk_example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/sdk_work $<TARGET_FILE:test_bearing_contract>)
set_tests_properties(bearings_sdk_example PROPERTIES TIMEOUT 240 LABELS sdk)

if(WHIRL_BUILD_BENCHMARKS)
  whirl_add_benchmark(bench_bearings bench_bearings.cpp)
endif()

# every bearing kind through `whirl run` on the seed rotor
add_test(NAME bearings_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:whirl> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
set_tests_properties(bearings_cli PROPERTIES TIMEOUT 240 LABELS cli)

# static loads of fluid-film bearings from the static load distribution (app set-up)
whirl_add_test(test_static_load_fill test_static_load_fill.cpp)
target_include_directories(test_static_load_fill PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(test_static_load_fill PRIVATE whirl_app)
