# Interface contract suites (tests/contract/README.md): element, search, damped search,
# integrator and analysis, over every key registered in the build and on WHIRL_PLUGIN_PATH
# (plugins are loaded at run time only; nothing here links a plugin).
add_executable(test_contract
  ContractSupport.cpp
  test_element_contract.cpp
  test_search_contract.cpp
  test_damped_contract.cpp
  test_integrator_contract.cpp
  test_analysis_contract.cpp)
target_link_libraries(test_contract PRIVATE whirl::kernel GTest::gtest GTest::gtest_main tomlplusplus::tomlplusplus
                                            Threads::Threads whirl_warnings)
target_compile_definitions(test_contract PRIVATE WHIRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_contract ${WHIRL_PLUGINS})
gtest_discover_tests(test_contract DISCOVERY_TIMEOUT 60 PROPERTIES LABELS contract)
