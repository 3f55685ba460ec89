// trajlab-cli: thin main over the CLI library.

#include <iostream>

#include "cli/cli.h"
#include "common/memory_policy.h"

int main(int argc, char** argv) {
  trajlab::keepFreedMemory();
  return trajlab::cli::run({argv + 1, argv + argc}, std::cout, std::cerr);
}
