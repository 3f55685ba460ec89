#include "project/view_state.h"
#include "shared/method_text.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "common/error.h"

namespace trajlab {

namespace {

[[noreturn]] void refuse(const QString& key, const QJsonValue& value, const QString& rule) {
  QString text = value.isArray()    ? QJsonDocument(value.toArray()).toJson(QJsonDocument::Compact)
                 : value.isObject() ? QStringLiteral("{…}")
                 : value.isString() ? "\"" + value.toString() + "\""
                 : value.isDouble()
                     ? QString::number(value.toDouble(), 'g', 17)
                     : QJsonDocument(QJsonArray{value}).toJson(QJsonDocument::Compact);
  if (text.size() > 80) text = text.left(77) + "…";
  throw Error(QString("view.%1 = %2 %3").arg(key, text, rule).toStdString());
}

// The number at `key` in [lo, hi] (`fallback` when the key is missing).
double number(const QJsonObject& o, const QString& key, double lo, double hi, double fallback) {
  if (!o.contains(key)) return fallback;
  const QJsonValue v = o[key];
  const double x = v.toDouble(NAN);
  if (!v.isDouble() || !std::isfinite(x) || x < lo || x > hi)
    refuse(key, v, QString("must be a number in [%1, %2]").arg(lo).arg(hi));
  return x;
}

}  // namespace

std::string viewStateToJson(const ViewState& view) {
  QJsonObject o;
  if (view.canvasCenter) {
    o["canvas_center_m"] = QJsonArray{view.canvasCenter->x(), view.canvasCenter->y()};
    o["canvas_scale_px_per_m"] = view.canvasScale;
  }
  o["error_gain"] = view.errorGain;
  QJsonArray overlay;
  for (Method m : view.overlay) overlay.append(methodId(m));
  o["overlay"] = overlay;
  o["time_s"] = view.time;
  return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}

ViewState viewStateFromJson(const std::string& json) {
  ViewState view;
  if (json.empty()) return view;
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json));
  if (!doc.isObject()) throw Error("view must be an object");
  const QJsonObject o = doc.object();
  if (o.contains("canvas_center_m") || o.contains("canvas_scale_px_per_m")) {
    const QJsonValue c = o["canvas_center_m"];
    const QJsonArray center = c.toArray();
    const auto inRange = [](const QJsonValue& v) {
      return v.isDouble() && std::isfinite(v.toDouble()) &&
             std::abs(v.toDouble()) <= kMaxViewCenterM;
    };
    if (!c.isArray() || center.size() != 2 || !inRange(center[0]) || !inRange(center[1]))
      refuse("canvas_center_m", c,
             QString("must be [x, y] with |x|, |y| ≤ %1 m").arg(kMaxViewCenterM));
    view.canvasCenter = Vec2(center[0].toDouble(), center[1].toDouble());
    if (!o.contains("canvas_scale_px_per_m"))
      refuse("canvas_scale_px_per_m", QJsonValue(), "is missing (it goes with canvas_center_m)");
    view.canvasScale =
        number(o, "canvas_scale_px_per_m", kMinViewScalePxPerM, kMaxViewScalePxPerM, 0);
  }
  view.errorGain = number(o, "error_gain", kMinErrorGain, kMaxErrorGain, view.errorGain);
  if (o.contains("overlay")) {
    if (!o["overlay"].isArray()) refuse("overlay", o["overlay"], "must be an array of method ids");
    for (const QJsonValue& id : o["overlay"].toArray()) {
      if (!id.isString()) refuse("overlay", o["overlay"], "must be an array of method ids");
      try {
        view.overlay.push_back(methodFromId(id.toString().toStdString()));
      } catch (const Error&) {
        // A method this version does not know: not overlaid.
      }
    }
  }
  view.time = number(o, "time_s", -kMaxViewTimeS, kMaxViewTimeS, 0);
  return view;
}

}  // namespace trajlab
