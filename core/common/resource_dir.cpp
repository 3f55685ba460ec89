#include "common/resource_dir.h"

namespace trajlab {

const std::string& resourceDir() {
  static const std::string dir = TRAJLAB_RESOURCE_DIR;  // defined for this file only
  return dir;
}

std::string paperExampleFile() {
  return resourceDir() + "/scenarios/paper-fig6.json";
}

}  // namespace trajlab
