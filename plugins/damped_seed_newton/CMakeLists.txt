whirl_add_plugin(damped_seed_newton
  SOURCES SeedNewton.cpp SeedPolish.cpp SeedReport.cpp RootScan.cpp RootCheck.cpp
  ENTRY plugin_entry.cpp)
