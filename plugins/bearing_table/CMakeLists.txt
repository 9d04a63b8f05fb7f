# Bearing `table` and the table support shared by the bearing plugins (spline-interpolated
# coefficient tables; the CSV reader is the SDK's, whirl/core/CsvReader.hpp). The support
# library is static, position independent and linked privately into each bearing plugin
# that uses it.
add_library(whirl_bearing_tables STATIC CoefficientTable.cpp)
target_link_libraries(whirl_bearing_tables PUBLIC whirl::sdk PRIVATE whirl_warnings)
target_include_directories(whirl_bearing_tables PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

whirl_add_plugin(bearing_table
  SOURCES TableBearing.cpp
  ENTRY plugin_entry.cpp
  LIBS whirl_bearing_tables)
