// trajlab-cli: thin main over the CLI library.

#include <iostream>

#include "cli/cli.h"

int main(int argc, char** argv) {
  return trajlab::cli::run({argv + 1, argv + argc}, std::cout, std::cerr);
}
