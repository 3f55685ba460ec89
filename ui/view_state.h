#pragma once
// The GUI's view state as saved in a project file (scenario key "view"): canvas centre and zoom,
// error magnification, overlaid methods, time cursor. Reading is lenient: what is missing or
// not understood keeps its default, so a file from another version still opens.

#include <optional>
#include <string>
#include <vector>

#include "common/vec2.h"
#include "plan/method.h"

namespace trajlab {

struct ViewState {
  std::optional<Vec2> canvasCenter;  // [m]; none: fit to the workspace
  double canvasScale = 0;            // [px/m], with canvasCenter
  double errorGain = 10;             // path error magnification on the canvas
  std::vector<Method> overlay;       // methods shown besides the current one
  double time = 0;                   // time cursor [s]
};

std::string viewStateToJson(const ViewState& view);
ViewState viewStateFromJson(const std::string& json);

}  // namespace trajlab
