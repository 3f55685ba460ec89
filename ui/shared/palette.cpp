#include "shared/palette.h"
#include "plan/method_info.h"

namespace trajlab {

QColor methodColor(Method method) {
  // The descriptor's colour (a colour-blind-friendly qualitative set, extended).
  return QColor::fromRgb(static_cast<QRgb>(methodInfo(method).color));
}

QColor jointColor(int joint) {
  return joint == 0 ? QColor(0x1f, 0x77, 0xb4) : QColor(0xd9, 0x5f, 0x02);
}

}  // namespace trajlab
