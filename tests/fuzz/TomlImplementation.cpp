// The toml++ implementation for the fuzz build (FuzzBuild.cmake): the library's own
// sources, compiled once here with the fuzz build's instrumentation.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
