#include "view_state.h"
#include "method_text.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace trajlab {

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
  const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
  const QJsonArray center = o["canvas_center_m"].toArray();
  const double scale = o["canvas_scale_px_per_m"].toDouble();
  if (center.size() == 2 && scale > 0) {
    view.canvasCenter = Vec2(center[0].toDouble(), center[1].toDouble());
    view.canvasScale = scale;
  }
  view.errorGain = o["error_gain"].toDouble(view.errorGain);
  for (const QJsonValue& id : o["overlay"].toArray()) {
    try {
      view.overlay.push_back(methodFromId(id.toString().toStdString()));
    } catch (const std::exception&) {
      // A method this version does not know: not overlaid.
    }
  }
  view.time = o["time_s"].toDouble();
  return view;
}

}  // namespace trajlab
