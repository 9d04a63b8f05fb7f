# Bearing `table`: 16 coefficients tabulated against speed (and frequency). The table
# support it shares with bearing_ball and bearing_fluid_film is in plugins/support.
whirl_add_plugin(bearing_table
  SOURCES TableBearing.cpp
  ENTRY plugin_entry.cpp
  LIBS whirl_bearing_tables)
