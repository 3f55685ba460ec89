#include "view3d/robot_view.h"

#include <QAction>
#include <QLabel>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "project/planning.h"
#include "shared/display_units.h"
#include "shared/palette.h"
#include "sim/scara_mjcf.h"
#include "sim/sim_model.h"
#include "view3d/gl_support.h"
#include "view3d/mujoco_view.h"
#include "view3d/overlay_legend.h"
#include "view3d/polyline_simplify.h"

namespace trajlab {

namespace {

// Points drawn per trace and per path at most, and knots marked at most: a file may have 100 000
// knots and 10⁶ samples a method, the scene holds MujocoView::kMaxGeoms geoms.
constexpr size_t kMaxTracePoints = 500;
constexpr size_t kMaxPathPoints = 300;
constexpr size_t kMaxKnotMarks = 400;
// Then only the points a polyline needs within half a millimetre (a fraction of a pixel at the
// views' scales): every point is a line geom, a draw call of its own.
constexpr double kLineTolerance = 0.0005;  // [m]
constexpr float kGhostAlpha = 0.35f;
constexpr int kActualDarker = 220;  // the simulated trace: the method's colour, this % darker

Rgba rgbaOf(const QColor& c, float alpha = 1.0f) {
  return {static_cast<float>(c.redF()), static_cast<float>(c.greenF()),
          static_cast<float>(c.blueF()), alpha};
}

// Every `stride`-th of n indices and the last one: at most about `most` of them.
template <class F>
void forDecimated(size_t n, size_t most, F&& f) {
  if (n == 0) return;
  const size_t stride = std::max<size_t>(1, n / most);
  for (size_t i = 0; i < n; i += stride) f(i);
  if ((n - 1) % stride != 0) f(n - 1);
}

// The arm at time t: simulated (the sample held at t) when there is a simulation, else planned.
Joints poseAt(const PlanResult& plan, const SimulationResult* simulated, double t) {
  if (simulated && !simulated->samples.empty()) {
    const auto& samples = simulated->samples;
    auto it = std::upper_bound(samples.begin(), samples.end(), t,
                               [](double time, const TrackedSample& s) { return time < s.t; });
    return (it == samples.begin() ? it : it - 1)->q;
  }
  const Trajectory& trajectory = plan.trajectory;
  return trajectory.at(std::clamp(t, trajectory.startTime(), trajectory.endTime())).q;
}

const SimulationResult* orNull(const std::optional<SimulationResult>& s) {
  return s ? &*s : nullptr;
}

}  // namespace

// A ghost arm: its own copy of the model, posed by an overlay method.
struct RobotView::Ghost {
  const PlanResult* result;           // in plans_
  const SimulationResult* simulated;  // in plans_, or null
  SimModel sim;
  std::vector<Point3> trace, actual;  // planned and simulated tool traces
};

RobotView::RobotView(QWidget* parent)
    : QWidget(parent),
      resetView_(new QAction(tr("Reset 3D view"), this)),
      topView_(new QAction(tr("3D view from above"), this)) {
  resetView_->setShortcut(QKeySequence(tr("Shift+R")));
  resetView_->setToolTip(tr("Look at the robot from the front, slightly above (Shift+R)"));
  topView_->setShortcut(QKeySequence(tr("T")));
  topView_->setToolTip(tr("Look straight down on the table, as the canvas does (T)"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  const QString unavailable = openGlUnavailableReason();
  if (!unavailable.isEmpty()) {
    auto* note = new QLabel(tr("No 3D view here: %1.").arg(unavailable));
    note->setAlignment(Qt::AlignCenter);
    note->setWordWrap(true);
    layout->addWidget(note);
    resetView_->setEnabled(false);
    topView_->setEnabled(false);
    return;
  }
  auto* bar = new QToolBar;
  bar->addAction(resetView_);
  bar->addAction(topView_);
  layout->addWidget(bar);
  problem_ = new QLabel;
  problem_->setWordWrap(true);
  problem_->hide();
  layout->addWidget(problem_);
  legend_ = new OverlayLegend;
  layout->addWidget(legend_);
  view_ = new MujocoView;
  layout->addWidget(view_, 1);
  view_->setDecorator(
      [this](const mjModel& m, const mjvOption& o, mjvScene& s) { decorate(m, o, s); });
  connect(view_, &MujocoView::stepRequested, this, &RobotView::stepRequested);
  connect(resetView_, &QAction::triggered, this, &RobotView::resetCamera);
  connect(topView_, &QAction::triggered, this, &RobotView::topCamera);
}

RobotView::~RobotView() {
  // The view renders from the engine data: it lets go of them before they go.
  if (view_) view_->setModel(nullptr, nullptr);
}

void RobotView::setPlans(std::shared_ptr<const PlanSet> plans) {
  plans_ = std::move(plans);
  simulation_.reset();  // until the plans' own arrives
  if (!view_) return;
  const bool newRobot = showModel();
  if (sim_) makeGhosts();
  updateLegend();
  buildMarks();
  if (newRobot) resetCamera();
  updatePose();
}

void RobotView::setSimulation(std::shared_ptr<const ShownSimulation> simulation) {
  if (!simulation || simulation->plans != plans_) return;
  simulation_ = std::move(simulation);
  for (size_t i = 0, g = 0; i < plans_->overlays.size() && g < ghosts_.size(); ++i)
    if (plans_->overlays[i].result) ghosts_[g++]->simulated = orNull(simulation_->overlays[i]);
  buildMarks();
  updatePose();
}

void RobotView::setTime(double t) {
  time_ = t;
  updatePose();
}

void RobotView::setErrorGain(double gain) {
  errorGain_ = gain;
  buildMarks();
  if (view_) view_->update();
}

QImage RobotView::grabImage() {
  return view_ ? view_->grabFramebuffer() : QImage();
}

bool RobotView::showModel() {
  // Engine (mj_): a new model only when the robot changed (its MJCF differs).
  if (!plans_) return false;
  const Scenario& scenario = plans_->prepared.scenario;
  ghosts_.clear();
  std::string mjcf;
  try {
    mjcf = scaraMjcf(scenario);
    if (sim_ && mjcf == mjcf_) return false;
    view_->setModel(nullptr, nullptr);
    sim_.reset();
    sim_ = std::make_unique<SimModel>(scenario);
    problem_->hide();
  } catch (const std::exception& e) {  // a setting MuJoCo refuses: the dock says which
    view_->setModel(nullptr, nullptr);
    sim_.reset();
    mjcf_.clear();
    problem_->setText(tr("No 3D model: %1").arg(inDisplayUnits(e.what())));
    problem_->show();
    return false;
  }
  mjcf_ = std::move(mjcf);
  // The camera's headlight, dimmed: with the model's own lights at full strength it washes
  // the links' colours out when seen from above.
  for (int c = 0; c < 3; ++c) {
    sim_->model()->vis.headlight.diffuse[c] = 0.25f;
    sim_->model()->vis.headlight.specular[c] = 0.1f;
  }
  view_->setModel(sim_->model(), sim_->data());
  return true;
}

void RobotView::makeGhosts() {
  // The table's top (the plane named "table", else z = 0) and the tool tip's height (posed).
  sim_->setPose(poseAt(plans_->main, nullptr, time_));
  const mjModel* m = sim_->model();
  const int table = mj_name2id(m, mjOBJ_GEOM, "table");
  tableZ_ = table >= 0 ? m->geom_pos[3 * table + 2] : 0;
  toolZ_ = sim_->data()->site_xpos[3 * sim_->toolSite() + 2];
  // One copy of the model per overlay method that planned.
  for (const MethodOutcome& o : plans_->overlays)
    if (o.result)
      ghosts_.push_back(std::make_unique<Ghost>(Ghost{&*o.result, nullptr, sim_->clone(), {}, {}}));
}

void RobotView::updateLegend() {
  if (!plans_ || !sim_) return legend_->clear();
  std::vector<Method> ghosts;
  for (const auto& ghost : ghosts_) ghosts.push_back(ghost->result->settings.method);
  legend_->setMethods(plans_->main.settings.method, ghosts);
}

std::vector<Point3> RobotView::traceOf(const PlanResult& plan,
                                       const SimulationResult* simulated) const {
  // The simulation has one sample per planned one: the same desired point p_d(t_k).
  std::vector<Point3> trace;
  const auto& samples = plan.samples;
  if (simulated && simulated->samples.size() != samples.size()) return trace;
  forDecimated(samples.size(), kMaxTracePoints, [&](size_t i) {
    const Vec2& tool = simulated ? simulated->samples[i].tool : samples[i].tool;
    const Vec2 p = samples[i].desired + errorGain_ * (tool - samples[i].desired);
    trace.push_back({p.x(), p.y(), toolZ_});
  });
  return simplifyPolyline(trace, kLineTolerance);
}

void RobotView::buildMarks() {
  path_.clear();
  knots_.clear();
  trace_.clear();
  actual_.clear();
  if (!plans_ || !sim_) return;
  // On the table, a millimetre above it so that it does not flicker with the surface.
  const double z = tableZ_ + 0.001;
  const Path& path = plans_->prepared.path;
  pathCenter_ = Vec2::Zero();
  for (size_t i = 0; i <= kMaxPathPoints; ++i) {
    const Vec2 p = path.pointAt(path.length() * i / kMaxPathPoints);
    path_.push_back({p.x(), p.y(), z});
    pathCenter_ += p / (kMaxPathPoints + 1);
  }
  path_ = simplifyPolyline(path_, kLineTolerance);
  const auto& knots = plans_->prepared.knots.point;
  forDecimated(knots.size(), kMaxKnotMarks, [&](size_t i) {
    knots_.push_back({knots[i].x(), knots[i].y(), z});
  });
  trace_ = traceOf(plans_->main, nullptr);
  const SimulationResult* simulated = simulation_ ? orNull(simulation_->main) : nullptr;
  actual_ = simulated ? traceOf(plans_->main, simulated) : std::vector<Point3>();
  for (auto& ghost : ghosts_) {
    ghost->trace = traceOf(*ghost->result, nullptr);
    if (ghost->simulated) ghost->actual = traceOf(*ghost->result, ghost->simulated);
  }
}

void RobotView::updatePose() {
  if (!view_ || !plans_ || !sim_) return;
  // Engine (mj_): the current method's pose in the model, each overlay method's in its ghost's
  // copy (qpos, then mj_forward for the geoms' places).
  sim_->setPose(poseAt(plans_->main, simulation_ ? orNull(simulation_->main) : nullptr, time_));
  for (auto& ghost : ghosts_) ghost->sim.setPose(poseAt(*ghost->result, ghost->simulated, time_));
  view_->update();
}

void RobotView::decorate(const mjModel&, const mjvOption& option, mjvScene& scene) {
  // Abstract scene (mjv_): ghosts, then the path, the knots and the traces.
  if (!plans_) return;
  for (auto& ghost : ghosts_)
    addGhost(*ghost->sim.model(), *ghost->sim.data(), option, scene,
             rgbaOf(methodColor(ghost->result->settings.method), kGhostAlpha));
  addPolyline(scene, path_, {0.15f, 0.15f, 0.2f, 1}, 2);
  for (const Point3& k : knots_) addMarker(scene, k, 0.006, {1, 1, 1, 1});
  // Planned traces in the method's colour, simulated ones darker.
  for (auto& ghost : ghosts_) {
    const QColor color = methodColor(ghost->result->settings.method);
    addPolyline(scene, ghost->trace, rgbaOf(color), 1.5);
    addPolyline(scene, ghost->actual, rgbaOf(color.darker(kActualDarker)), 1.5);
  }
  const QColor color = methodColor(plans_->main.settings.method);
  addPolyline(scene, trace_, rgbaOf(color), 2.5);
  addPolyline(scene, actual_, rgbaOf(color.darker(kActualDarker)), 2.5);
}

void RobotView::lookFrom(double azimuth, double elevation) {
  if (!view_ || !plans_) return;
  // Abstract camera (mjv_): far enough to see the whole reach (vertical field of view 45°, some
  // margin) from above, or half way from the base to the path, nearer, from the side.
  const double reach = plans_->prepared.robot.outerRadius();
  const bool above = elevation < -89;
  mjvCamera camera = view_->camera();
  camera.type = mjCAMERA_FREE;
  camera.lookat[0] = above ? 0 : pathCenter_.x() / 2;
  camera.lookat[1] = above ? 0 : pathCenter_.y() / 2;
  camera.lookat[2] = above ? tableZ_ : tableZ_ + 0.15;
  camera.distance = (above ? 1.15 / std::tan(22.5 * kPi / 180) : 2.4) * reach;
  camera.azimuth = azimuth;
  camera.elevation = elevation;
  view_->setCamera(camera);
}

void RobotView::resetCamera() {
  // From beyond the path, 35° aside, looking back at the base: the path in front of the arm.
  lookFrom(radToDeg(std::atan2(pathCenter_.y(), pathCenter_.x())) + 180 + 35, -30);
}

void RobotView::topCamera() {
  lookFrom(90, -89.9);  // x to the right, y up: as the canvas
}

}  // namespace trajlab
