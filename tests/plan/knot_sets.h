#pragma once
// Synthetic joint knots for the planner tests: joint values from smooth functions of the path
// parameter u ∈ [0, 1], knots spaced as the paper's (end segments s times shorter), constant speed.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "plan/joint_knot.h"

namespace trajlab::test {

struct Shape {
  std::string name;
  std::function<double(double)> q1, q2;  // joint values [rad] of u
};

inline std::vector<Shape> shapes() {
  return {
      {"straightish", [](double u) { return 0.3 + 0.8 * u + 0.05 * std::sin(2 * u); },
       [](double u) { return 1.2 - 0.6 * u + 0.1 * u * u; }},
      {"curved", [](double u) { return std::sin(3 * u + 0.2); },
       [](double u) { return 0.7 * std::cos(2 * u) + 0.3 * u; }},
  };
}

// n segments over u ∈ [0, 1] with end segments s times shorter, t from t0 over `duration` [s].
inline std::vector<JointKnot<double>> makeKnots(const Shape& shape, int n, double s,
                                                double t0 = 0.37, double duration = 3.0) {
  std::vector<double> u = {0.0};
  if (n == 1) {
    u.push_back(1.0);
  } else if (n == 2) {
    u.push_back(0.5);
    u.push_back(1.0);
  } else {
    const double d = 1.0 / (n - 2 + 2 / s);
    u.push_back(d / s);
    for (int i = 1; i < n - 1; ++i) u.push_back(d / s + i * d);
    u.push_back(1.0);
  }
  std::vector<JointKnot<double>> knots;
  for (double x : u) knots.push_back({t0 + duration * x, {shape.q1(x), shape.q2(x)}});
  return knots;
}

}  // namespace trajlab::test
