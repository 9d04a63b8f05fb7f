# The `whirl` command-line program. Study handling, settings and result output live in the
# whirl_app library so that tests and later commands (compare, report) share them.
add_library(whirl_app STATIC
  src/Study.cpp
  src/Progress.cpp
  src/compare/Variation.cpp
  src/compare/ResultValues.cpp
  src/compare/Comparison.cpp
  src/compare/MarkdownTable.cpp
  src/compare/CompareCommand.cpp
  src/figures/ResultsReader.cpp
  src/figures/TableSeries.cpp
  src/figures/Gnuplot.cpp
  src/figures/FigureKinds.cpp
  src/figures/CampbellFigure.cpp
  src/figures/ModeShapeFigure.cpp
  src/figures/TorsionFigures.cpp
  src/figures/ResponseFigures.cpp
  src/figures/StabilityFigure.cpp
  src/figures/DeterminantFigure.cpp
  src/figures/IsolatorFigures.cpp
  src/figures/CompareFigure.cpp
  src/figures/FigureWriter.cpp
  src/figures/RotorDrawing.cpp
  src/figures/HtmlReport.cpp
  src/figures/ReportCommand.cpp
  src/Commands.cpp
  src/deck/CardFields.cpp
  src/deck/CardLayout.cpp
  src/deck/CardStream.cpp
  src/deck/Deck.cpp
  src/deck/DeckReader.cpp
  src/deck/DeckWriter.cpp
  src/deck/DeckToWhirl.cpp
  src/deck/DeckStudy.cpp
  src/deck/StudyGrids.cpp
  src/deck/WhirlToDeck.cpp
  src/deck/ReportLayout.cpp
  src/deck/WhirlInput.cpp
  src/deck/DeckCommands.cpp)
target_include_directories(whirl_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(whirl_app PRIVATE WHIRL_VERSION="${PROJECT_VERSION}")
find_package(nlohmann_json 3 REQUIRED)  # reads results.json back for figures and reports
target_link_libraries(whirl_app PUBLIC whirl::kernel Boost::program_options PRIVATE nlohmann_json::nlohmann_json whirl_warnings)

add_executable(whirl main.cpp)
target_link_libraries(whirl PRIVATE whirl_app whirl_warnings)
set_target_properties(whirl PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS whirl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
