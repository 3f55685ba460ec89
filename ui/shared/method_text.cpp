#include "shared/method_text.h"

#include <QRegularExpression>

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

QString withMethodNames(const QString& message) {
  static const QRegularExpression named(R"(\bmethod '([^']*)')");
  QString out;
  qsizetype last = 0;
  for (auto it = named.globalMatch(message); it.hasNext();) {
    const QRegularExpressionMatch m = it.next();
    QString name = m.captured(0);
    for (const MethodInfo& info : allMethods())
      if (m.captured(1) == text(info.id)) name = methodName(info.method);
    out += message.mid(last, m.capturedStart() - last) + name;
    last = m.capturedEnd();
  }
  return out + message.mid(last);
}

}  // namespace trajlab
