#include "shared/display_units.h"

#include <QRegularExpression>

#include "common/vec2.h"
#include "shared/method_text.h"

namespace trajlab {

namespace {

constexpr double kCmPerM = 100.0;

// A number as the core prints it (%g): "-0.3", "1e+06", "4.2e-05".
const QString kNumber = QStringLiteral(R"([-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?)");

QString shown(double value) {
  return QString::number(value, 'g', 6);
}

// Replaces every match of `pattern` by `replace(match)`.
template <class Replace>
QString rewrite(const QString& text, const QRegularExpression& pattern, Replace replace) {
  QString out;
  qsizetype last = 0;
  for (auto it = pattern.globalMatch(text); it.hasNext();) {
    const QRegularExpressionMatch m = it.next();
    out += text.mid(last, m.capturedStart() - last) + replace(m);
    last = m.capturedEnd();
  }
  return out + text.mid(last);
}

}  // namespace

QString inDisplayUnits(const std::string& message) {
  QString text = withMethodNames(QString::fromStdString(message));

  // A setting's unit in brackets: its value (the first "= N") and the bound before the bracket.
  static const struct {
    QString si, display;
    double factor;
  } units[] = {{"m", "cm", kCmPerM}, {"m/s", "cm/s", kCmPerM}, {"rad/s^2", "°/s²", radToDeg(1.0)}};
  for (const auto& unit : units) {
    const QString bracket = " [" + unit.si + "]";
    if (!text.contains(bracket)) continue;
    const auto convert = [&](const QString& number) {
      return shown(number.toDouble() * unit.factor) + " " + unit.display;
    };
    static const QRegularExpression value("= (" + kNumber + ")(?= )");
    const QRegularExpressionMatch first = value.match(text);
    if (first.hasMatch())
      text.replace(first.capturedStart(1), first.capturedLength(1), convert(first.captured(1)));
    const QRegularExpression bound("(" + kNumber + ")" + QRegularExpression::escape(bracket));
    text = rewrite(text, bound,
                   [&](const QRegularExpressionMatch& m) { return convert(m.captured(1)); });
    text.remove(bracket);
  }

  // Points "(x, y) m", then lengths "N m".
  static const QRegularExpression point(R"(\(()" + kNumber + "), (" + kNumber + R"()\) m\b)");
  text = rewrite(text, point, [](const QRegularExpressionMatch& m) {
    return "(" + shown(m.captured(1).toDouble() * kCmPerM) + ", " +
           shown(m.captured(2).toDouble() * kCmPerM) + ") cm";
  });
  static const QRegularExpression length(R"((?<![\w.])()" + kNumber + R"() m(?![\w/²]))");
  return rewrite(text, length, [](const QRegularExpressionMatch& m) {
    return shown(m.captured(1).toDouble() * kCmPerM) + " cm";
  });
}

}  // namespace trajlab
