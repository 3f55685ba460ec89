#pragma once
// The GUI's view state as saved in a project file (scenario key "view"): canvas centre and zoom,
// error magnification, overlaid methods, time cursor. Missing keys keep their defaults, unknown
// keys and method ids this version does not know are skipped (a file from another version still
// opens), but a value of the wrong type, not finite or outside its range below is refused with an
// Error that names the key, the value and the range: the canvas loops over what these set.

#include <optional>
#include <string>
#include <vector>

#include "common/vec2.h"
#include "plan/method_id.h"

namespace trajlab {

struct ViewState {
  std::optional<Vec2> canvasCenter;  // [m]; none: fit to the workspace
  double canvasScale = 0;            // [px/m], with canvasCenter
  double errorGain = 10;             // path error magnification on the canvas
  std::vector<Method> overlay;       // methods shown besides the current one
  double time = 0;                   // time cursor [s]
};

// The ranges a file's view may take.
constexpr double kMaxViewCenterM = 1000;     // |x|, |y| of canvas_center_m [m]
constexpr double kMinViewScalePxPerM = 20;   // canvas_scale_px_per_m, as the canvas zooms
constexpr double kMaxViewScalePxPerM = 2e5;  //
constexpr double kMinErrorGain = 1;          // error_gain
constexpr double kMaxErrorGain = 100;        //
constexpr double kMaxViewTimeS = 1e6;        // |time_s| [s]

std::string viewStateToJson(const ViewState& view);
// Throws Error "view.KEY = VALUE must be …" for a value it refuses.
ViewState viewStateFromJson(const std::string& json);

}  // namespace trajlab
