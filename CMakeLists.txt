cmake_minimum_required(VERSION 3.20)
project(whirl VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------
# Global settings shared by the kernel, every plugin, the app and the tests.
# Identical compiler flags for all binaries are part of the plugin ABI (Eigen
# alignment): never add -march=native here or per target.
# ---------------------------------------------------------------------------
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WHIRL_WERROR "Treat compiler warnings as errors" OFF)
option(WHIRL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WHIRL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WHIRL_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
# The libFuzzer build (scripts/fuzz.sh, tests/fuzz/README.md): clang only, the four kernel
# libraries the readers need (sdk, rotor, isolator, io) as static libraries and the fuzz
# targets; no plugins, app, tests or benchmarks.
option(WHIRL_FUZZ "Build only the readers' libFuzzer targets (clang; tests/fuzz)" OFF)

include(GNUInstallDirs)
set(WHIRL_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/whirl/plugins")
set(WHIRL_PLUGIN_BUILD_DIR "${PROJECT_BINARY_DIR}/${WHIRL_PLUGIN_SUBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)
if(WHIRL_FUZZ)
  include(tests/fuzz/FuzzBuild.cmake)
  return()
endif()
find_package(tomlplusplus REQUIRED)

add_library(whirl_warnings INTERFACE)
target_compile_options(whirl_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
if(WHIRL_WERROR)
  target_compile_options(whirl_warnings INTERFACE -Werror)
endif()
if(WHIRL_SANITIZE)
  # -O1 -g1 (after the build type's flags, so they win): the instrumented build compiles in less
  # than half the time of -O2 -g (SeedNewton.cpp: 43 s against 119 s), keeps the line tables the
  # reports need, and -O1 is what the AddressSanitizer documentation recommends.
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports false maybe-uninitialized warnings inside the standard library (std::regex,
  # std::function) once the sanitizers instrument it; the Release pass keeps the check.
  target_compile_options(whirl_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

include(cmake/WhirlPlugin.cmake)

add_subdirectory(kernel)
add_subdirectory(plugins)
# Convenience target: every plugin (used by scripts/setup-and-run.sh).
get_property(_whirl_all_plugins GLOBAL PROPERTY WHIRL_PLUGIN_TARGETS)
add_custom_target(whirl_plugins DEPENDS ${_whirl_all_plugins})
add_subdirectory(apps)

if(WHIRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
