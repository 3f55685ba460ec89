#include "scenario/view_state.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "plan/method_info.h"
#include "scenario/strict_json.h"

namespace trajlab {

namespace {

[[noreturn]] void refuse(const std::string& key, const Json& value, const std::string& rule) {
  throw Error("view." + key + " = " + shownJson(value) + " " + rule);
}

// The number at `key` in [lo, hi] (`fallback` when the key is missing).
double number(const Json& o, const std::string& key, double lo, double hi, double fallback) {
  if (!o.contains(key)) return fallback;
  const Json& v = o[key];
  if (!v.is_number()) refuse(key, v, "must be a number in [" + fmt(lo) + ", " + fmt(hi) + "]");
  const double x = v.get<double>();
  if (!(x >= lo && x <= hi))
    throw Error("view." + key + " = " + fmtBeside(x, x < lo ? lo : hi) + " must be a number in [" +
                fmtBeside(lo, x) + ", " + fmtBeside(hi, x) + "]");
  return x;
}

}  // namespace

std::string viewStateToJson(const ViewState& view) {
  Json o = Json::object();
  if (view.canvasCenter) {
    o["canvas_center_m"] = {view.canvasCenter->x(), view.canvasCenter->y()};
    o["canvas_scale_px_per_m"] = view.canvasScale;
  }
  o["error_gain"] = view.errorGain;
  Json overlay = Json::array();
  for (Method m : view.overlay) overlay.push_back(std::string(methodInfo(m).id));
  o["overlay"] = overlay;
  o["time_s"] = view.time;
  return o.dump();
}

ViewState viewStateFromJson(const std::string& json) {
  ViewState view;
  if (json.empty()) return view;
  const Json o = parseStrictJson(json);
  if (!o.is_object()) throw Error("view must be an object");
  if (o.contains("canvas_center_m") || o.contains("canvas_scale_px_per_m")) {
    const Json center = o.contains("canvas_center_m") ? o["canvas_center_m"] : Json();
    const auto inRange = [](const Json& v) {
      return v.is_number() && std::abs(v.get<double>()) <= kMaxViewCenterM;
    };
    if (!center.is_array() || center.size() != 2 || !inRange(center[0]) || !inRange(center[1]))
      refuse("canvas_center_m", center,
             "must be [x, y] with |x|, |y| ≤ " + fmt(kMaxViewCenterM) + " m");
    view.canvasCenter = Vec2(center[0].get<double>(), center[1].get<double>());
    if (!o.contains("canvas_scale_px_per_m"))
      throw Error("view.canvas_scale_px_per_m is missing (it goes with canvas_center_m)");
    view.canvasScale =
        number(o, "canvas_scale_px_per_m", kMinViewScalePxPerM, kMaxViewScalePxPerM, 0);
  }
  view.errorGain = number(o, "error_gain", kMinErrorGain, kMaxErrorGain, view.errorGain);
  if (o.contains("overlay")) {
    const Json& overlay = o["overlay"];
    if (!overlay.is_array()) refuse("overlay", overlay, "must be an array of method ids");
    for (const Json& id : overlay) {
      if (!id.is_string()) refuse("overlay", overlay, "must be an array of method ids");
      try {
        view.overlay.push_back(methodFromId(id.get<std::string>()));
      } catch (const Error&) {
        // A method this version does not know: not overlaid.
      }
    }
  }
  view.time = number(o, "time_s", -kMaxViewTimeS, kMaxViewTimeS, 0);
  return view;
}

}  // namespace trajlab
