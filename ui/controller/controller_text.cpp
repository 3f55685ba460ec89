#include "controller/controller_text.h"

#include "link/message_names.h"
#include "link/rate_limits_in_pulses.h"

#include <QObject>
#include <QStringList>
#include <cmath>

namespace trajlab {

namespace {

// "[16703, 35127]".
QString counts(const std::array<std::int64_t, kAxes>& c) {
  return QString("[%1, %2]").arg(c[0]).arg(c[1]);
}

// A number with a thin space every three digits: "32 000 000".
QString grouped(std::uint64_t value) {
  QString digits = QString::number(value);
  for (int at = digits.size() - 3; at > 0; at -= 3) digits.insert(at, QChar(0x2009));
  return digits;
}

// Three significant digits, without an exponent for everyday sizes: "1", "7.54", "1005", "0.0312".
QString readable(double value) {
  if (std::fabs(value) >= 1000) return QString::number(value, 'f', 0);
  return QString::number(value, 'g', 3);
}

}  // namespace

QString stateText(ControllerState state) {
  return QString::fromUtf8(stateName(state));
}

QString helloText(const Hello& hello, const RateLimits& scenarioLimits) {
  const double periodS = hello.timerPeriodUs * 1e-6;
  // Its name and modes, then the timer and the buffer.
  const QString name =
      hello.name.empty()
          ? QObject::tr("a controller without a name")
          : QObject::tr("<b>%1</b>").arg(QString::fromStdString(hello.name).toHtmlEscaped());
  QString html = QObject::tr("%1 · runs <b>%2</b> · protocol %3<br>")
                     .arg(name, QString::fromStdString(modesText(hello.modes)))
                     .arg(hello.protocolVersion) +
                 QObject::tr(
                     "timer period <b>%1 µs</b> (%2 kHz) · buffer <b>%3 entries</b> "
                     "(%4 s of ticks)")
                     .arg(grouped(hello.timerPeriodUs))
                     .arg(readable(1e-3 / periodS))
                     .arg(grouped(hello.bufferCapacity))
                     .arg(readable(hello.bufferCapacity * periodS));
  // The axes, in pulses and in the joint's units; one line for both when they are alike.
  const auto axisLine = [](const QString& name, const AxisInfo& axis) {
    return QObject::tr(
               "<br><b>%1</b>: %2 pulses/rad · max rate %3 pulses/s (%4 rad/s)"
               "<br>&nbsp;&nbsp;&nbsp;&nbsp;max ramp %5 pulses/s² (%6 rad/s²)")
        .arg(name)
        .arg(readable(axis.pulsesPerRad))
        .arg(grouped(axis.maxPulseRate))
        .arg(readable(axis.maxPulseRate / axis.pulsesPerRad))
        .arg(grouped(axis.maxPulseAccel))
        .arg(readable(axis.maxPulseAccel / axis.pulsesPerRad));
  };
  if (hello.axes[0] == hello.axes[1]) {
    html += axisLine("θ1, θ2", hello.axes[0]);
  } else {
    for (std::size_t i = 0; i < kAxes; ++i)
      html += axisLine(QString("θ%1").arg(i + 1), hello.axes[i]);
  }
  // The scenario's limits in the same units, beside the controller's: above it in red.
  const auto inPulses = rateLimitsInPulses(scenarioLimits, hello);
  const auto beside = [](const std::optional<double>& scenario, std::uint32_t controller,
                         const QString& what, const QString& unit) {
    if (!scenario) return QString();
    const QString value = QObject::tr("%1 %2 %3").arg(what, readable(*scenario), unit);
    if (*scenario <= controller) return value;
    return QObject::tr("<span style='color:#b00020'>%1 (above the controller's %2)</span>")
        .arg(value, grouped(controller));
  };
  for (std::size_t i = 0; i < kAxes; ++i) {
    const QStringList parts{beside(inPulses[i].rate, hello.axes[i].maxPulseRate,
                                   QObject::tr("rate"), QObject::tr("pulses/s")),
                            beside(inPulses[i].accel, hello.axes[i].maxPulseAccel,
                                   QObject::tr("ramp"), QObject::tr("pulses/s²"))};
    QStringList shown;
    for (const QString& part : parts)
      if (!part.isEmpty()) shown << part;
    if (!shown.isEmpty())
      html += QObject::tr("<br>scenario's limits (robot.limits), θ%1: %2")
                  .arg(i + 1)
                  .arg(shown.join(" · "));
  }
  return html;
}

QString reportText(const StreamReport& report, std::size_t ticks, std::uint32_t periodUs) {
  // The verdict.
  QString text = report.ok ? QObject::tr("ok: the controller ended at %1 pulses, as planned")
                                 .arg(counts(report.controllerPulses))
                           : QString::fromStdString(report.error);
  // The faults, whatever the verdict.
  if (!report.faults.empty()) {
    QStringList names;
    for (const std::string& fault : report.faults) names << QString::fromStdString(fault);
    text += "\n" + QObject::tr("faults: %1").arg(names.join(", "));
  }
  if (report.underruns > 0) text += QObject::tr(" (underruns: %1)").arg(report.underruns);
  // The totals.
  text += "\n" + QObject::tr(
                     "%1 ticks (%2 s planned) in %3 s · %4 frames, %5 bytes · %6 "
                     "resends, %7 NAKs")
                     .arg(ticks)
                     .arg(readable(ticks * (periodUs * 1e-6)))
                     .arg(readable(report.durationS))
                     .arg(report.framesSent)
                     .arg(grouped(static_cast<std::uint64_t>(report.bytesSent)))
                     .arg(report.resends)
                     .arg(report.naks);
  return text;
}

}  // namespace trajlab
