# An out-of-tree Whirl ANALYSIS plugin, built against an INSTALLED Whirl:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<whirl prefix> && cmake --build build
#   whirl analyses bearing_load_margin --plugin-dir build/plugins
# An analysis needs the system it runs on: this one links whirl::rotor (RotorSystem, the static
# load distribution) besides whirl::sdk, which every plugin gets.
cmake_minimum_required(VERSION 3.20)
project(whirl_sdk_analysis_example LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(Whirl 0.1 REQUIRED)
whirl_add_plugin(bearing_load_margin
  SOURCES BearingLoadMargin.cpp
  ENTRY plugin_entry.cpp
  LIBS whirl::rotor)
target_compile_options(bearing_load_margin_obj PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Werror)
