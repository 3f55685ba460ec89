#pragma once
// Decorations added to MuJoCo's abstract scene (mjvScene) after the model's own geoms: polylines,
// markers and translucent copies ("ghosts") of a model at another pose. Only mjv_ calls; what
// does not fit in the scene (mjvScene::maxgeom) is left out.

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace trajlab {

using Point3 = std::array<double, 3>;  // [m], the model's world frame
using Rgba = std::array<float, 4>;

// Line segments through `points`, `widthPx` pixels wide.
void addPolyline(mjvScene& scene, const std::vector<Point3>& points, const Rgba& color,
                 double widthPx);
// A sphere of `radius` [m] at `center`.
void addMarker(mjvScene& scene, const Point3& center, double radius, const Rgba& color);
// The moving bodies' geoms at the pose in `data` (mj_forward already run), blended towards
// `tint` and drawn with the tint's alpha.
void addGhost(const mjModel& model, mjData& data, const mjvOption& option, mjvScene& scene,
              const Rgba& tint);

}  // namespace trajlab
