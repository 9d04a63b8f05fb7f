# whirl_add_plugin(<name> SOURCES <impl.cpp...> ENTRY <plugin_entry.cpp> [LIBS <libs...>])
#
# Builds one shared-object plugin `whirl_<name>.so` into ${WHIRL_PLUGIN_BUILD_DIR}. The
# implementation sources go into an OBJECT library <name>_obj that white-box tests may link;
# the entry file (the only translation unit with the exported alias) goes only into the
# MODULE. Used in the Whirl tree and, through find_package(Whirl), by third-party plugins:
# there WHIRL_PLUGIN_BUILD_DIR defaults to <build>/plugins and the plugin installs into
# <prefix>/${WHIRL_PLUGIN_SUBDIR}. The plugin ABI needs the kernel's compiler settings: C++17,
# hidden visibility, position-independent code (set on the targets here).
include(GNUInstallDirs)
if(NOT DEFINED WHIRL_PLUGIN_SUBDIR)
  set(WHIRL_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/whirl/plugins")
endif()
if(NOT DEFINED WHIRL_PLUGIN_BUILD_DIR)
  set(WHIRL_PLUGIN_BUILD_DIR "${CMAKE_BINARY_DIR}/plugins")
endif()

function(whirl_add_plugin name)
  cmake_parse_arguments(P "" "ENTRY" "SOURCES;LIBS" ${ARGN})
  if(NOT P_ENTRY)
    message(FATAL_ERROR "whirl_add_plugin(${name}): ENTRY <plugin_entry.cpp> is required")
  endif()
  set(_warnings "")
  if(TARGET whirl_warnings)
    set(_warnings whirl_warnings)
  endif()
  set(_boost "")
  if(TARGET Boost::headers)
    set(_boost Boost::headers)
  endif()
  add_library(${name}_obj OBJECT ${P_SOURCES})
  target_link_libraries(${name}_obj PUBLIC whirl::sdk ${_boost} ${P_LIBS} PRIVATE ${_warnings})
  target_include_directories(${name}_obj PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  add_library(${name} MODULE ${P_ENTRY})
  target_link_libraries(${name} PRIVATE ${name}_obj ${_warnings})
  target_link_options(${name} PRIVATE -Wl,--no-undefined)
  foreach(t ${name}_obj ${name})
    set_target_properties(${t} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON POSITION_INDEPENDENT_CODE ON)
  endforeach()
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME "whirl_${name}"
    LIBRARY_OUTPUT_DIRECTORY ${WHIRL_PLUGIN_BUILD_DIR}
    INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS ${name} LIBRARY DESTINATION ${WHIRL_PLUGIN_SUBDIR})
  set_property(GLOBAL APPEND PROPERTY WHIRL_PLUGIN_TARGETS ${name})
endfunction()
