#include "window/workspaces.h"

#include <QDockWidget>

namespace trajlab {

// --- The workspaces ---
// Shares are chosen for 1366×768 and hold from the minimum window size up: the canvas keeps the
// rest of the width, the parameters their own width.
const std::vector<WorkspaceInfo>& allWorkspaces() {
  constexpr auto L = Qt::LeftDockWidgetArea, R = Qt::RightDockWidgetArea,
                 B = Qt::BottomDockWidgetArea;
  static const std::vector<WorkspaceInfo> list = {
      {"draw",
       "Draw && tune",
       "Draw the path, tune s, n and the planner, watch the plots",
       {{"parameters", L, nullptr, 0},
        {"plots", R, nullptr, 0.42},
        {"view3d", R, "plots", 0},
        {"sweep", R, "plots", 0},
        {"points", R, "plots", 0},
        {"comparison", B, nullptr, 0.22}}},
      {"compare",
       "Compare",
       "Table 2 with every method and the paper's values; Table 1 and the ranking one tab away",
       {{"comparison", R, nullptr, 0.74}, {"ranking", R, "comparison", 0}}},
      {"simulate",
       "Simulate",
       "The simulated SCARA in 3D beside the plots",
       {{"parameters", L, nullptr, 0}, {"view3d", R, nullptr, 0.5}, {"plots", R, "view3d", 0}}},
      {"stream",
       "Stream",
       "Stream the plan to a controller (or the emulator) and watch it run",
       {{"parameters", L, nullptr, 0},
        {"controller", R, nullptr, 0.5},
        {"plots", R, "controller", 0},
        {"view3d", R, "controller", 0}}},
      {"learn",
       "Learn",
       "The method's equations explained, the guided tour and the sweeps",
       {{"parameters", L, nullptr, 0},
        {"explain", R, nullptr, 0.45},
        {"sweep", R, "explain", 0},
        {"plots", R, "explain", 0}}},
  };
  return list;
}

const WorkspaceInfo* findWorkspace(const QString& id) {
  for (const WorkspaceInfo& w : allWorkspaces())
    if (id == w.id) return &w;
  return nullptr;
}

// --- Arranging the docks ---
std::map<QString, double> arrangeDocks(QMainWindow& window, const WorkspaceInfo& workspace) {
  const auto dock = [&](const char* name) { return window.findChild<QDockWidget*>(name); };
  // Hide what the workspace does not show (the tour's dock follows the tour alone).
  for (QDockWidget* d : window.findChildren<QDockWidget*>()) {
    if (d->objectName() == "tour") continue;
    bool shown = false;
    for (const DockPlace& p : workspace.docks) shown = shown || d->objectName() == p.dock;
    if (!shown) d->hide();
  }
  // Place each dock: the first of an area by itself, the others as tabs behind it.
  std::map<QString, double> shares;
  for (const DockPlace& p : workspace.docks) {
    QDockWidget* d = dock(p.dock);
    if (!d) continue;
    d->setFloating(false);
    if (p.tabBehind && dock(p.tabBehind))
      window.tabifyDockWidget(dock(p.tabBehind), d);
    else
      window.addDockWidget(p.area, d);
    d->show();
    if (p.share > 0) shares[p.dock] = p.share;
  }
  // Raise the first of each area (the window gives the docks their shares: applyShares).
  for (const DockPlace& p : workspace.docks)
    if (!p.tabBehind && dock(p.dock)) dock(p.dock)->raise();
  return shares;
}

}  // namespace trajlab
