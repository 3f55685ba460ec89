#pragma once
// Top view of the SCARA: the reachable workspace to scale, the base, the arm at the current time,
// the desired path with its numbered knots, the planned tool path(s) with the path error magnified,
// and the drawing and editing tools. Edits leave as whole scenarios (undoable by the project).

#include <QFont>
#include <QImage>
#include <QRectF>
#include <QWidget>
#include <memory>
#include <vector>

#include "common/vec2.h"
#include "scenario/scenario.h"

namespace trajlab {

struct Scenario;

struct PlanSet;

class WorkspaceCanvas : public QWidget {
  Q_OBJECT
 public:
  enum class Tool { Select, Line, Polyline, Arc, Freehand };

  explicit WorkspaceCanvas(QWidget* parent = nullptr);

  void setScenario(const Scenario& scenario);
  // The last valid plans; `error` (may be empty) says why the current scenario is not planned.
  void setPlans(std::shared_ptr<const PlanSet> plans, const QString& error);
  void setTime(double t);  // [s]

  Tool tool() const { return tool_; }
  void setTool(Tool tool);
  bool snap() const { return snap_; }
  void setSnap(bool on);
  double errorGain() const { return errorGain_; }
  void setErrorGain(double gain);  // path error magnification, 1 … 100

  // View: world point at the widget's centre [m] and scale [px/m].
  Vec2 viewCenter() const { return center_; }
  double viewScale() const { return scale_; }
  void setView(const Vec2& center, double pxPerM);
  // A view saved with a file: set as setView does (clamped to its ranges), but fitted to the path
  // (fitToView) when none of the path would be on the canvas; judged again on resizes until the
  // user zooms or pans (a file saved in a larger window).
  void restoreView(const Vec2& center, double pxPerM);
  // Whether some of the path is on the canvas now (its samples, inside the widget).
  bool showsPath() const;
  void fitToView();       // the path and the arm's reach, with a margin
  void fitToWorkspace();  // the whole reachable annulus
  void zoomBy(double factor);
  QPointF toScreen(const Vec2& p) const;
  Vec2 toWorld(const QPointF& p) const;
  double gridStep() const;  // minor grid spacing = snap step [m]

  void deleteSelection();
  void cancelDrawing();
  // Selects the polyline's vertex `index` (−1, or a path without vertex handles: none), as a click
  // on it does, without emitting vertexSelected.
  void selectVertex(int index);

  QSize sizeHint() const override { return {640, 560}; }

  // A knot's label as drawn: the knot's index and the label's box in widget pixels. The labels
  // drawn now (thinned where they would crowd, inside the widget, the first and last always).
  struct KnotLabel {
    int knot;
    QRectF box;
  };
  std::vector<KnotLabel> knotLabels() const;

 signals:
  void edited(const trajlab::Scenario& scenario, const QString& text, const QString& mergeKey);
  void cursorMoved(const QString& text);  // coordinates in cm (and why unreachable)
  void message(const QString& text);      // refusals and hints for the status bar
  void vertexSelected(int index);         // a click selected vertex `index` (−1: no vertex)

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void keyPressEvent(QKeyEvent*) override;
  void leaveEvent(QEvent*) override;

 private:
  // A point of the path or of the knots that the Select tool can drag.
  struct Handle {
    enum Kind { None, Knot, Vertex, ArcCenter, ArcStart, ArcEnd } kind = None;
    int index = 0;
    bool operator==(const Handle&) const = default;
  };

  // Painting, back to front.
  void paintWorkspace(QPainter& p) const;
  void paintGrid(QPainter& p) const;
  void paintBase(QPainter& p) const;
  void paintPath(QPainter& p) const;
  void paintToolPaths(QPainter& p) const;
  void paintKnots(QPainter& p) const;
  QFont knotFont() const;
  void paintArm(QPainter& p) const;
  void paintHandles(QPainter& p) const;
  void paintDrawing(QPainter& p) const;
  void paintOverlayText(QPainter& p) const;

  // Editing.
  Vec2 snapped(const Vec2& p) const;
  QString whyUnreachable(const Vec2& p) const;
  QString whyUnreachableAlong(const std::vector<Vec2>& points) const;  // first failing sample
  std::vector<Vec2> handlePoints(Handle::Kind kind) const;
  Handle handleAt(const QPointF& screen) const;
  void dragHandleTo(const Vec2& p);
  void finishPolyline();
  // A newly drawn path: `text` for the undo step, `name` the scenario's new name.
  void emitPath(const PathSpec& path, const QString& text, const QString& name);
  void refuse(const QString& reason, const QPointF& at);
  void updateCursorText(const QPointF& screen);
  void rebuildWorkspaceImage();

  Scenario scenario_;
  std::shared_ptr<const PlanSet> plans_;
  QString planError_;
  double time_ = 0;
  Tool tool_ = Tool::Select;
  bool snap_ = false;
  double errorGain_ = 10;

  Vec2 center_ = Vec2::Zero();
  double scale_ = 400;
  enum class AutoFit { None, View, Workspace, Restored };
  AutoFit autoFit_ = AutoFit::View;  // refit on resize and new paths until the user zooms or pans

  QImage workspaceImage_;         // reachable area, classified by the core's kinematics
  double workspaceHalfSize_ = 1;  // the image covers [−h, h]² [m]

  // Interaction state.
  Handle hover_, selected_, dragging_;
  int dragSerial_ = 0;  // tells successive drags apart for undo merging
  bool panning_ = false;
  QPointF lastMouse_;
  std::vector<Vec2> drawing_;  // points placed so far by the active drawing tool
  double arcSweep_ = 0;        // Arc tool: accumulated signed sweep of the end point [rad]
  Vec2 cursorWorld_ = Vec2::Zero();
  bool cursorInside_ = false;
  QString refusal_;
  QPointF refusalAt_;
};

}  // namespace trajlab
