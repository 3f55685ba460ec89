#pragma once
// A scenario holds everything a user sets: robot (and its dynamics), path, knots, timing, planner,
// servo period and the simulated servo.
// It mirrors the JSON file one to one (degrees stay degrees), so that load ∘ save is exact.

#include <array>
#include <string>
#include <vector>

#include "common/vec2.h"
#include "knots/knot_spec.h"
#include "metrics/rate_limits.h"
#include "path/path_piece.h"
#include "plan/planner_settings.h"
#include "robot/scara.h"
#include "sim/dynamics.h"

namespace trajlab {

class Path;

struct RobotSpec {
  double l1 = 0.294;  // [m]
  double l2 = 0.362;  // [m]
  int elbow = 1;      // 1: θ2 ∈ [0, π]; −1: θ2 ∈ [−π, 0]
  std::array<std::array<double, 2>, 2> jointLimitsDeg{
      {{-360, 360}, {-180, 180}}};  // [[lo, hi] θ1, θ2] [deg]
  RobotDynamics dynamics;           // masses, friction, motors: what the simulation uses
  // robot.limits: the joints' velocity [deg/s], acceleration [deg/s²] and jerk [deg/s³] limits,
  // each optional (a compare row reports where a plan exceeds them).
  RateLimits rateLimitsDeg{};

  ScaraParams params() const;     // in SI
  RateLimits rateLimits() const;  // in SI: rad/s, rad/s², rad/s³
};

struct PathSpec {
  enum class Type { Polyline, Arc, Freehand, Compound };
  Type type = Type::Polyline;
  std::vector<Vec2> points;            // Polyline, Freehand [m]
  Vec2 center = Vec2::Zero();          // Arc [m]
  double radius = 0.1;                 // Arc [m]
  double startDeg = 0;                 // Arc [deg]
  double endDeg = 90;                  // Arc [deg]
  bool ccw = true;                     // Arc
  double smoothing = 0.005;            // Freehand: Gaussian standard deviation [m]
  Vec2 start = Vec2::Zero();           // Compound: where the first piece starts [m]
  std::vector<PathPiece> pieces = {};  // Compound: lines and arcs end to end [m]

  Path build() const;  // throws Error for a degenerate path
};

struct Scenario {
  std::string name = "untitled";
  RobotSpec robot;
  PathSpec path;
  KnotSpec knots;
  TimingSpec timing;
  PlannerSettings planner;
  double servoPeriod = 0.001;  // [s], > 0
  ServoSettings servo;         // the simulated joint servo and MuJoCo's timestep
  std::string viewJson;        // the GUI's view state, kept verbatim as JSON text ("" = none)
};

// Equal in everything a file holds (the knots: the settings their mode uses, KnotSpec's ==).
bool operator==(const Scenario& a, const Scenario& b);

// The paper's example (Fig. 6) as reconstructed in paper-notes; the GUI's default.
Scenario paperExample();

}  // namespace trajlab
