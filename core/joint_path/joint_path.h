#pragma once
// The path as the robot follows it: θ1 and θ2 at every arc length, on the robot's elbow branch,
// θ1 continuous along the whole path (unwrapped densely along the path, never knot to knot and
// never moved a turn to fit a limit), both joints within their limits everywhere. The one place
// that decides which turn θ1 is on: knots, the reference motion and the geometric error all ask it.

#include <cstddef>
#include <string>
#include <vector>

#include "common/vec2.h"
#include "path/path.h"
#include "robot/scara.h"

namespace trajlab {

class JointPath {
 public:
  // Walks the path from its start in steps of at most kStep [m] (and at most 1/512 of its
  // length), halving a step while a joint moves more than kMaxJointStep [rad] over it. Of the
  // turns θ1 can start on, it takes the one that keeps θ1 within its limit along the whole path,
  // the start closest to 0 if several do. Throws Error naming the arc length and the point where
  // the path leaves the reach or a joint limit (for θ1: on the start turn closest to 0 within
  // the limit), and the joint and the limit. Keeps its own copies of both (a value type).
  JointPath(Path path, Scara robot);

  static constexpr double kStep = 0.001;         // longest walking step [m]
  static constexpr double kMaxJointStep = 0.02;  // largest joint move between samples [rad]

  const Path& path() const { return path_; }
  const Scara& robot() const { return robot_; }

  // Joint angles at arc length s [m] (clamped to the path), θ1 on the path's turn. Throws Error
  // naming s when that point lies beyond a joint limit (possible only between two walking
  // samples, by less than kMaxJointStep).
  Joints at(double s) const;
  // The same for a sequence of nearby arc lengths (servo samples): `point` is the path point at s
  // (already known to the caller), `cursor` remembers where the last lookup ended (start it at 0).
  Joints at(double s, const Vec2& point, std::size_t& cursor) const;
  // θ1 over the whole path: its lowest and highest value [rad].
  double theta1Min() const { return theta1Min_; }
  double theta1Max() const { return theta1Max_; }

 private:
  // θ1 of the walk at arc length s, linearly between the samples around it [rad]; the second
  // form searches from `cursor` and leaves it at the interval found.
  double theta1Guess(double s) const;
  double theta1Near(double s, std::size_t& cursor) const;
  std::string where(double s) const;  // "path at s = 0.3 m of 0.57 m"

  Path path_;
  Scara robot_;
  std::vector<double> s_;       // walking samples: arc length [m], increasing from 0 to length
  std::vector<double> theta1_;  // θ1 there, continuous, on the chosen turn [rad]
  double theta1Min_ = 0, theta1Max_ = 0;
};

}  // namespace trajlab
