#pragma once
// The window's layouts by task: each workspace shows the docks one part of a lesson needs, arranged
// so that at 1366×768 nothing is off-screen. One list (here) drives the Workspace menu, the
// toolbar's buttons, Ctrl+1…5, `trajlab --screenshot --view` and the remembered arrangements.

#include <QMainWindow>
#include <QString>
#include <map>
#include <vector>

namespace trajlab {

// Where a workspace puts one dock.
struct DockPlace {
  const char* dock;  // the dock's object name ("plots", "comparison", …)
  Qt::DockWidgetArea area;
  const char* tabBehind;  // nullptr: the first of its area (raised); else tabbed behind that dock
  double share;           // width (left, right) or height (bottom) as a share of the window; 0: any
};

struct WorkspaceInfo {
  const char* id;                // "compare": the settings key and the --view name
  const char* title;             // "Compare", shown in the menu and on the toolbar
  const char* summary;           // one line for the tooltip
  std::vector<DockPlace> docks;  // every dock shown; the others are hidden
};

// Draw & tune, Compare, Simulate, Stream, Learn (Ctrl+1 … Ctrl+5, in this order).
const std::vector<WorkspaceInfo>& allWorkspaces();
// The workspace with this id; nullptr when there is none.
const WorkspaceInfo* findWorkspace(const QString& id);

// Arranges `window`'s docks as `workspace` places them (the tour's dock is left as it is); the
// docks it does not name are hidden. Returns each placed dock's share by object name, for the
// window to apply.
std::map<QString, double> arrangeDocks(QMainWindow& window, const WorkspaceInfo& workspace);

}  // namespace trajlab
