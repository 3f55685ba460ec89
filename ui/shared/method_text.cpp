#include "shared/method_text.h"
#include "plan/method_info.h"

namespace trajlab {

namespace {
QString text(std::string_view s) {
  return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}
}  // namespace

QString methodName(Method method) {
  return text(methodInfo(method).name);
}
QString methodId(Method method) {
  return text(methodInfo(method).id);
}
QString methodSummary(Method method) {
  return text(methodInfo(method).summary);
}

}  // namespace trajlab
