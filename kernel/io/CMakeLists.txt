# whirl::io: model files (rotor and isolated-mass TOML), study settings (INI), time histories,
# the result writers (text report, CSV, JSON).
file(GLOB_RECURSE WHIRL_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
whirl_add_library(io SOURCES ${WHIRL_IO_SOURCES}
  PUBLIC_LIBS whirl_rotor whirl_isolator
  PRIVATE_LIBS tomlplusplus::tomlplusplus)
