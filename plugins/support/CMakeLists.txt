# Support shared by several plugins; no plugin folder owns it, and no plugin is built here.
#   whirl_bearing_tables  bearing coefficients tabulated against speed (and frequency),
#                         natural-spline interpolated, and the names of the 16 coefficient
#                         slots (CoefficientTable.hpp): the bearings `table`, `ball_bearing`
#                         (stiffness_table) and `fluid_film_table`.
# The CSV reader itself is the SDK's (whirl/core/CsvReader.hpp). The library is static and
# position independent, linked privately into each plugin that uses it, so it adds nothing
# to the plugin ABI (the SDK is the only library a plugin links dynamically).
add_library(whirl_bearing_tables STATIC CoefficientTable.cpp)
target_link_libraries(whirl_bearing_tables PUBLIC whirl::sdk PRIVATE whirl_warnings)
target_include_directories(whirl_bearing_tables PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
