#include "common/version.h"

namespace trajlab {

const char* trajlabVersion() {
  return TRAJLAB_VERSION;
}

}  // namespace trajlab
