# Legacy input decks (issue 7 item 3): FORTRAN fields, the card reader's checks and errors,
# deck -> model/study -> deck round trips, and `whirl run` / `whirl convert` on the shipped decks.
whirl_add_test(test_decks
  test_card_fields.cpp
  test_deck_reader.cpp
  test_deck_round_trip.cpp
  test_deck_fuzz_regressions.cpp)
target_link_libraries(test_decks PRIVATE whirl_app)
target_include_directories(test_decks PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)

whirl_add_test(test_deck_cli test_deck_cli.cpp)
add_dependencies(test_deck_cli whirl)
target_compile_definitions(test_deck_cli PRIVATE WHIRL_EXE="$<TARGET_FILE:whirl>")
