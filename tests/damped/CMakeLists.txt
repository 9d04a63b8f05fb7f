# Damped analyses (issue 4): unbalance and asynchronous response, damped modes and stability
# with the two damped eigen strategies (seed_newton, state_space), damped critical speeds.
whirl_add_test(test_damped
  test_damped_campbell.cpp
  test_coupled_modes.cpp
  test_damped_columns.cpp
  test_damped_modes.cpp
  test_damped_response.cpp
  test_seed_numerics.cpp)
target_include_directories(test_damped PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/plugins/damped_seed_newton)
add_dependencies(test_damped whirl)
target_compile_definitions(test_damped PRIVATE WHIRL_EXE="$<TARGET_FILE:whirl>")
if(WHIRL_BUILD_BENCHMARKS)
  whirl_add_benchmark(bench_damped bench_damped.cpp)
endif()
# issue 16 item 2: seed_newton's verified roots and complete windows (a target of its own)
whirl_add_test(test_seed_verified test_seed_verified.cpp)
target_include_directories(test_seed_verified PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
