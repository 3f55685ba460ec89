#pragma once
// The 3D dock: the SCARA's MuJoCo model (core/sim) at the time cursor, rendered by MuJoCo, with
// the desired path on the table, the knots, the planned and simulated tool traces of the current
// method and translucent ghost arms with their own traces for the methods ticked for the overlay.
// The arms move as simulated (core/sim's servo run, which planning makes for the shown methods),
// else as planned. The traces show the path error magnified like the canvas (p_d + k·(p − p_d)). A
// toolbar resets the camera or looks from above. Without OpenGL (the offscreen platform of the
// widget tests) the dock says why instead.

#include <QImage>
#include <QWidget>
#include <memory>
#include <string>
#include <vector>

#include "common/vec2.h"
#include "view3d/scene_marks.h"

class QAction;
class QLabel;

namespace trajlab {

class MujocoView;
class OverlayLegend;
struct PlanResult;
struct PlanSet;
class SimModel;
struct ShownSimulation;
struct SimulationResult;

class RobotView : public QWidget {
  Q_OBJECT
 public:
  explicit RobotView(QWidget* parent = nullptr);
  ~RobotView() override;

  void setPlans(std::shared_ptr<const PlanSet> plans);
  // The simulated motion of the plans shown (ignored when it is of other plans).
  void setSimulation(std::shared_ptr<const ShownSimulation> simulation);
  void setTime(double t);          // [s]
  void setErrorGain(double gain);  // the traces' path error magnification, as on the canvas

  // Null when the platform has no OpenGL (then the dock shows why).
  MujocoView* view() const { return view_; }
  // The 3D image alone, rendered now; null without OpenGL.
  QImage grabImage();
  QAction* resetViewAction() const { return resetView_; }
  QAction* topViewAction() const { return topView_; }
  // The legend above the view: the current method and each ghost in its colour. Null without
  // OpenGL.
  OverlayLegend* legend() const { return legend_; }

 signals:
  void stepRequested(int direction);  // ← / → in the view: one servo period back / on

 private:
  struct Ghost;
  bool showModel();   // true when the robot (its model) is new
  void makeGhosts();  // the table and tool heights, and one ghost per overlay method
  void buildMarks();
  void updatePose();
  void decorate(const mjModel& model, const mjvOption& option, mjvScene& scene);
  // The tool trace, path error magnified: planned, or simulated when `simulated` is given.
  std::vector<Point3> traceOf(const PlanResult& plan, const SimulationResult* simulated) const;
  void lookFrom(double azimuth, double elevation);  // [deg]
  void resetCamera();
  void topCamera();

  MujocoView* view_ = nullptr;
  QAction* resetView_;
  QAction* topView_;
  QLabel* problem_ = nullptr;  // why there is no model
  OverlayLegend* legend_ = nullptr;
  void updateLegend();  // of plans_ and ghosts_
  std::shared_ptr<const PlanSet> plans_;
  std::shared_ptr<const ShownSimulation> simulation_;  // of plans_, or null
  double time_ = 0;
  double errorGain_ = 1;
  // The engine: the model of the plans' robot (its MJCF, to tell when the robot changed), and one
  // data per ghost.
  std::unique_ptr<SimModel> sim_;
  std::string mjcf_;
  std::vector<std::unique_ptr<Ghost>> ghosts_;
  // Decorations in the model's world frame [m], made once per plan set.
  double tableZ_ = 0, toolZ_ = 0;
  std::vector<Point3> path_, knots_, trace_, actual_;  // actual_: the simulated tool trace
  Vec2 pathCenter_ = Vec2::Zero();
};

}  // namespace trajlab
