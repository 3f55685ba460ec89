#pragma once
// The samples of a planned motion at the servo times, and the desired motion at the same times:
// plain values, the output of sampling and the input of the metrics, plots and files.

#include <vector>

#include "common/vec2.h"

namespace trajlab {

// One servo sample of a planned trajectory.
struct Sample {
  double t = 0;                 // [s]
  Joints q = Joints::Zero();    // [rad]
  Joints dq = Joints::Zero();   // [rad/s]
  Joints ddq = Joints::Zero();  // [rad/s²] (finite part)
  Vec2 tool = Vec2::Zero();     // FK(q) [m]
  Vec2 desired = Vec2::Zero();  // time-synchronous desired point p_d(t) [m]
};

// The time-synchronous desired motion at the servo times, shared by every method (all methods
// start at t_0 and end at t_n, so they share the sample grid).
struct Reference {
  std::vector<double> t;    // servo times t_k = t_0 + k·dt, plus t_n [s]
  std::vector<Vec2> point;  // p_d(t_k): arc length piecewise linear in time through the knots [m]
  std::vector<Joints> q;    // the joint path at p_d(t_k): θ1 continuous along the path [rad]
};

}  // namespace trajlab
