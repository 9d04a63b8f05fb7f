# whirl::rotor: the rotor model, the lateral and torsional systems, Level I / Level II of the
# impedance method, the conservative, damped and torsional analyses.
file(GLOB_RECURSE WHIRL_ROTOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
whirl_add_library(rotor SOURCES ${WHIRL_ROTOR_SOURCES} PUBLIC_LIBS whirl_sdk)
