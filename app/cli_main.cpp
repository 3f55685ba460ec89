// trajlab-cli: thin main over the CLI library.

#include <iostream>

#include "cli/cli.h"
#include "common/checked_output.h"
#include "common/file_io.h"
#include "common/last_resort.h"
#include "common/live_temporaries.h"
#include "common/memory_policy.h"

int main(int argc, char** argv) {
  return trajlab::runWithLastResort("trajlab-cli", std::cerr, [&] {
    trajlab::keepFreedMemory();
    trajlab::guardFileWrites();
    // Standard output through a check: output cut short (a full disk, a file size limit) ends
    // the run with exit 1 and the reason, not 0.
    trajlab::CheckedOutput checked(std::cout.rdbuf());
    std::ostream out(&checked);
    int code = trajlab::cli::run({argv + 1, argv + argc}, out, std::cerr);
    out.flush();
    if (checked.error() != 0) {
      std::cerr << "trajlab-cli: cannot write standard output: "
                << trajlab::writeFailureReason(checked.error()) << "\n";
      if (code == 0) code = 1;
    }
    return code;
  });
}
