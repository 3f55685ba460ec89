// trajlab-cli: thin main over the CLI library.

#include <iostream>

#include "cli/cli.h"
#include "common/last_resort.h"
#include "common/live_temporaries.h"
#include "common/memory_policy.h"

int main(int argc, char** argv) {
  return trajlab::runWithLastResort("trajlab-cli", std::cerr, [&] {
    trajlab::keepFreedMemory();
    trajlab::guardFileWrites();
    return trajlab::cli::run({argv + 1, argv + argc}, std::cout, std::cerr);
  });
}
