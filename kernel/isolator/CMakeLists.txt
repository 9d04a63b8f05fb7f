# whirl::isolator: the six-degree-of-freedom isolated mass and its analyses (modes,
# transmissibility, sine, random, shock, SRS).
file(GLOB_RECURSE WHIRL_ISOLATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
whirl_add_library(isolator SOURCES ${WHIRL_ISOLATOR_SOURCES} PUBLIC_LIBS whirl_sdk)
