// The `whirl` command-line program.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "Commands.hpp"

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    return whirl::app::runCommandLine(args, std::cout, std::cerr);
  } catch (...) {  // runCommandLine reports every error; this is one thrown while reporting one
    std::fputs("whirl: error: an error occurred while reporting an error (memory exhausted?)\n", stderr);
    return 1;
  }
}
