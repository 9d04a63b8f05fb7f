# libFuzzer targets of the readers (scripts/fuzz.sh; built only with WHIRL_FUZZ=ON).
# Each fuzz_<target> has a seed corpus in corpus/<target>/ and a dictionary <target>.dict.
function(whirl_add_fuzzer target)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE whirl::fuzz_readers)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endfunction()

foreach(target model isolator deck study)
  whirl_add_fuzzer(${target})
endforeach()
add_custom_target(fuzzers DEPENDS fuzz_model fuzz_isolator fuzz_deck fuzz_study)
