#include "view3d/scene_marks.h"

namespace trajlab {

namespace {

constexpr float kGhostGrowth = 1.06f;

// The next free geom of the scene, initialised as a decoration, or null when the scene is full.
mjvGeom* newGeom(mjvScene& scene, int type, const mjtNum* size, const mjtNum* pos,
                 const Rgba& color) {
  if (scene.ngeom >= scene.maxgeom) return nullptr;
  mjvGeom* g = scene.geoms + scene.ngeom++;
  mjv_initGeom(g, type, size, pos, nullptr, color.data());
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = -1;
  return g;
}

}  // namespace

void addPolyline(mjvScene& scene, const std::vector<Point3>& points, const Rgba& color,
                 double widthPx) {
  for (size_t i = 1; i < points.size(); ++i) {
    mjvGeom* g = newGeom(scene, mjGEOM_LINE, nullptr, nullptr, color);
    if (!g) return;
    const Point3& a = points[i - 1];
    const Point3& b = points[i];
    mjv_makeConnector(g, mjGEOM_LINE, widthPx, a[0], a[1], a[2], b[0], b[1], b[2]);
  }
}

void addMarker(mjvScene& scene, const Point3& center, double radius, const Rgba& color) {
  const mjtNum size[3] = {radius, radius, radius};
  newGeom(scene, mjGEOM_SPHERE, size, center.data(), color);
}

void addGhost(const mjModel& model, mjData& data, const mjvOption& option, mjvScene& scene,
              const Rgba& tint) {
  const int first = scene.ngeom;
  mjv_addGeoms(&model, &data, &option, nullptr, mjCAT_DYNAMIC, &scene);
  for (int i = first; i < scene.ngeom; ++i) {
    mjvGeom& g = scene.geoms[i];
    // A little larger than the model's: where the ghost and the model coincide, the ghost is a
    // shell around it instead of a surface flickering through it.
    for (float& size : g.size) size *= kGhostGrowth;
    for (int c = 0; c < 3; ++c) g.rgba[c] = 0.4f * g.rgba[c] + 0.6f * tint[c];
    g.rgba[3] = tint[3];
    g.segid = -1;  // not selectable: the ghost is not the model
  }
}

}  // namespace trajlab
