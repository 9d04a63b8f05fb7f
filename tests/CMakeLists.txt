find_package(GTest REQUIRED)
include(GoogleTest)

get_property(WHIRL_PLUGINS GLOBAL PROPERTY WHIRL_PLUGIN_TARGETS)

# whirl_add_test(<name> <sources...>): one gtest executable per area, run by CTest.
function(whirl_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE whirl::kernel GTest::gtest GTest::gtest_main whirl_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_definitions(${name} PRIVATE
    WHIRL_TEST_PLUGIN_DIR="${WHIRL_PLUGIN_BUILD_DIR}"
    WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WHIRL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(${name} ${WHIRL_PLUGINS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

whirl_add_test(test_kernel
  unit/test_units_params.cpp
  unit/test_band_matrix.cpp
  unit/test_spline.cpp
  unit/test_csv_reader.cpp
  unit/test_files.cpp
  unit/test_model_reader.cpp
  unit/test_toml_guard.cpp
  unit/test_fuzz_regressions.cpp)

whirl_add_test(test_numerics
  plugins/test_euler_beam.cpp
  plugins/test_gyroscopic.cpp
  plugins/test_search.cpp
  plugins/test_spline_estimate.cpp
  plugins/test_robustness.cpp)

# Shared objects the loader tests must refuse (built outside the plugin folder).
set(WHIRL_FIXTURE_DIR ${PROJECT_BINARY_DIR}/tests/fixtures)
foreach(fixture abi_mismatch not_a_plugin duplicate_key)
  add_library(fixture_${fixture} MODULE plugins/fixtures/${fixture}.cpp)
  target_link_libraries(fixture_${fixture} PRIVATE whirl::kernel Boost::headers)
  set_target_properties(fixture_${fixture} PROPERTIES PREFIX "" OUTPUT_NAME ${fixture}
    LIBRARY_OUTPUT_DIRECTORY ${WHIRL_FIXTURE_DIR})
endforeach()
whirl_add_test(test_impedance plugins/test_level2.cpp plugins/test_campbell.cpp plugins/test_static_loads.cpp plugins/test_pedestal.cpp)

whirl_add_test(test_plugins plugins/test_loader.cpp)
add_dependencies(test_plugins fixture_abi_mismatch fixture_not_a_plugin fixture_duplicate_key)
target_compile_definitions(test_plugins PRIVATE WHIRL_FIXTURE_DIR="${WHIRL_FIXTURE_DIR}")

# Faulty plugins (issue 17, item 5), each in a folder of its own so that a run loads only the
# one it is given with --plugin-dir: faulty_plugins (faults in every interface, one key each)
# and the plugins whose registration fails (bad_registration.cpp, one fault per object).
set(WHIRL_FAULTY_DIR ${PROJECT_BINARY_DIR}/tests/faulty)
add_library(fixture_faulty_plugins MODULE plugins/fixtures/faulty_plugins.cpp)
set(WHIRL_FAULTY_TARGETS fixture_faulty_plugins)
set_target_properties(fixture_faulty_plugins PROPERTIES OUTPUT_NAME faulty_plugins
  LIBRARY_OUTPUT_DIRECTORY ${WHIRL_FAULTY_DIR}/faulty_plugins)
set(bad_index 0)
foreach(bad bad_key_empty bad_key_chars registration_throws_int registration_throws_runtime)
  math(EXPR bad_index "${bad_index} + 1")
  add_library(fixture_${bad} MODULE plugins/fixtures/bad_registration.cpp)
  target_compile_definitions(fixture_${bad} PRIVATE BAD_REGISTRATION=${bad_index})
  set_target_properties(fixture_${bad} PROPERTIES OUTPUT_NAME ${bad} LIBRARY_OUTPUT_DIRECTORY ${WHIRL_FAULTY_DIR}/${bad})
  list(APPEND WHIRL_FAULTY_TARGETS fixture_${bad})
endforeach()
foreach(t ${WHIRL_FAULTY_TARGETS})
  target_link_libraries(${t} PRIVATE whirl::kernel Boost::headers)
  set_target_properties(${t} PROPERTIES PREFIX "")
endforeach()
whirl_add_test(test_plugin_faults plugins/test_plugin_faults.cpp)
add_dependencies(test_plugin_faults whirl ${WHIRL_FAULTY_TARGETS})
target_compile_definitions(test_plugin_faults PRIVATE WHIRL_EXE="$<TARGET_FILE:whirl>" WHIRL_FAULTY_DIR="${WHIRL_FAULTY_DIR}")

whirl_add_test(test_cli cli/test_cli.cpp)
add_dependencies(test_cli whirl)
target_compile_definitions(test_cli PRIVATE WHIRL_EXE="$<TARGET_FILE:whirl>")

# docs/reference/ is generated from the registry; documented defaults are the declared ones.
whirl_add_test(test_docs docs/test_docs.cpp)

whirl_add_test(test_study cli/test_study_sweeps.cpp)
target_link_libraries(test_study PRIVATE whirl_app)

whirl_add_test(test_study_report cli/test_study_report.cpp cli/test_study_inputs.cpp)
target_link_libraries(test_study_report PRIVATE whirl_app)

# issue 17: hostile model and study inputs give one InputError with file, line, key, value, range
whirl_add_test(test_hostile_input cli/test_hostile_input.cpp)
target_link_libraries(test_hostile_input PRIVATE whirl_app)

# issue 17: output that cannot be written, convert's overwrites, input files that are not
# regular files, the places of study and --set errors, library exceptions (the program)
whirl_add_test(test_output_errors cli/test_output_errors.cpp)
add_dependencies(test_output_errors whirl)
target_compile_definitions(test_output_errors PRIVATE WHIRL_EXE="$<TARGET_FILE:whirl>")
# issue 17: roots per window, shock memory, the bundled bearings' parameter ranges
whirl_add_test(test_resource_limits cli/test_resource_limits.cpp)
target_link_libraries(test_resource_limits PRIVATE whirl_app)

if(WHIRL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # whirl_add_benchmark(<name> <sources...>): a Google Benchmark target (not run by CTest).
  function(whirl_add_benchmark name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE whirl::kernel benchmark::benchmark whirl_warnings)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    target_compile_definitions(${name} PRIVATE WHIRL_TEST_PLUGIN_DIR="${WHIRL_PLUGIN_BUILD_DIR}"
      WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(${name} ${WHIRL_PLUGINS})
  endfunction()
  add_subdirectory(benchmarks)
endif()

# Areas with their own CMakeLists (isolated-mass analyses, bearing models).
foreach(area isolator bearings torsion damped figures compare decks golden contract sdk)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The seed report's sample rotor and its five studies (issue 7).
add_subdirectory(sample_rotor)
