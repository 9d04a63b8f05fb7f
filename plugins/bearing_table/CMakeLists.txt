# Bearing `table` and the table support shared by the bearing plugins (CSV reader with units,
# spline-interpolated coefficient tables). The support library is static, position
# independent and linked privately into each bearing plugin that uses it.
add_library(whirl_bearing_tables STATIC CsvTable.cpp CoefficientTable.cpp)
target_link_libraries(whirl_bearing_tables PUBLIC whirl::sdk PRIVATE whirl_warnings)
target_include_directories(whirl_bearing_tables PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

whirl_add_plugin(bearing_table
  SOURCES TableBearing.cpp
  ENTRY plugin_entry.cpp
  LIBS whirl_bearing_tables)
