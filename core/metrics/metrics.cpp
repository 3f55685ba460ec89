#include "metrics/metrics.h"

namespace trajlab {

const char* continuityName(Continuity c) {
  switch (c) {
    case Continuity::C0:
      return "C0";
    case Continuity::C1:
      return "C1";
    case Continuity::C2:
      break;
  }
  return "C2";
}

long limitsExceededCount(const Metrics& m) {
  long count = 0;
  for (const LimitCheck& check : m.limitChecks) count += check.exceeded();
  return count;
}

}  // namespace trajlab
