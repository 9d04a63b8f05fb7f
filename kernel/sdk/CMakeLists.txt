# whirl::sdk: core (errors, units, parameters, numbers), the plugin interfaces (element,
# bearing, search, damped search, time integrator), the registry and plugin loader (the only
# user of Boost.DLL). The plugin ABI (kKernelAbiVersion) is this library's.
file(GLOB_RECURSE WHIRL_SDK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
whirl_add_library(sdk SOURCES ${WHIRL_SDK_SOURCES}
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS Boost::headers ${CMAKE_DL_LIBS})
target_compile_definitions(whirl_sdk PRIVATE WHIRL_PLUGIN_SUBDIR="${WHIRL_PLUGIN_SUBDIR}")
# The plugin guards (src/plugin/Guard.cpp) call a plugin's object, never another guard: GCC's
# guess that impl_ might be a guard (nested inline copies tested on every call) only costs time.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(src/plugin/Guard.cpp PROPERTIES COMPILE_OPTIONS -fno-devirtualize-speculatively)
endif()
