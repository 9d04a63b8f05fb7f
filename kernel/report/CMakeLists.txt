# whirl::report: the figures of a run drawn through gnuplot (SVG, PNG, PDF), the rotor and
# isolator drawings, the self-contained HTML report, and results read back from a folder.
file(GLOB_RECURSE WHIRL_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
find_package(nlohmann_json 3 REQUIRED)  # reads results.json back
whirl_add_library(report SOURCES ${WHIRL_REPORT_SOURCES} PUBLIC_LIBS whirl_study
  PRIVATE_LIBS nlohmann_json::nlohmann_json Boost::headers)
