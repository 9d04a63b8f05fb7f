# The Whirl libraries, in layers (docs/architecture.md):
#   sdk/      whirl::sdk      core, units, parameters, the interfaces and the registry: the
#                             only thing a plugin needs, and the plugin ABI
#   rotor/    whirl::rotor    the rotor model and its analyses (impedance method, damped, torsion)
#   isolator/ whirl::isolator the six-degree-of-freedom isolated mass and its analyses
#   io/       whirl::io       model and study files, time histories, result writers, decks
#   study/    whirl::study    a study run, the built-in analyses' registration, comparisons, decks
#   report/   whirl::report   figures through gnuplot, the HTML report, results read back
# None of them includes a plugin header; each library's include/ and src/ mirror each other.
# whirl::kernel is the set of all of them (what tests and the program link).
include(CMakePackageConfigHelpers)

function(whirl_add_library name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(whirl_${name} SHARED ${L_SOURCES})
  add_library(whirl::${name} ALIAS whirl_${name})
  target_include_directories(whirl_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(whirl_${name} PUBLIC ${L_PUBLIC_LIBS} PRIVATE ${L_PRIVATE_LIBS} whirl_warnings)
  target_compile_features(whirl_${name} PUBLIC cxx_std_17)
  target_link_options(whirl_${name} PRIVATE -Wl,--no-undefined)
  set_target_properties(whirl_${name} PROPERTIES OUTPUT_NAME whirl_${name} VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME ${name} INSTALL_RPATH "$ORIGIN")
  install(TARGETS whirl_${name} EXPORT WhirlTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY include/whirl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_subdirectory(sdk)
add_subdirectory(rotor)
add_subdirectory(isolator)
add_subdirectory(io)
add_subdirectory(study)
add_subdirectory(report)

add_library(whirl_kernel INTERFACE)
add_library(whirl::kernel ALIAS whirl_kernel)
target_link_libraries(whirl_kernel INTERFACE whirl_sdk whirl_rotor whirl_isolator whirl_io whirl_study whirl_report)
set_target_properties(whirl_kernel PROPERTIES EXPORT_NAME kernel)
install(TARGETS whirl_kernel EXPORT WhirlTargets)

# Install: libraries, headers and the CMake package (find_package(Whirl) -> whirl::sdk,
# whirl::rotor, whirl::isolator, whirl::io, whirl::kernel and whirl_add_plugin();
# cmake/WhirlConfig.cmake.in) for third-party plugins.
set(WHIRL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Whirl)
install(EXPORT WhirlTargets NAMESPACE whirl:: DESTINATION ${WHIRL_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/WhirlConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/WhirlConfig.cmake INSTALL_DESTINATION ${WHIRL_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/WhirlConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/WhirlConfig.cmake ${PROJECT_BINARY_DIR}/cmake/WhirlConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/WhirlPlugin.cmake DESTINATION ${WHIRL_CMAKE_DIR})
