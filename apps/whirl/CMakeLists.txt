# The `whirl` command-line program: option parsing and printing only; everything it runs is
# in the libraries (kernel/). whirl_app holds the commands so that tests can call them in process.
add_library(whirl_app STATIC src/Commands.cpp src/Progress.cpp)
target_include_directories(whirl_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(whirl_app PRIVATE WHIRL_VERSION="${PROJECT_VERSION}")
target_link_libraries(whirl_app PUBLIC whirl::kernel Boost::program_options PRIVATE whirl_warnings)

add_executable(whirl main.cpp)
target_link_libraries(whirl PRIVATE whirl_app whirl_warnings)
set_target_properties(whirl PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS whirl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
