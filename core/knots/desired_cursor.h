#pragma once
// The time-synchronous desired motion (the paper's reference) walked forward in time: knots go in
// as they are made, p_d(t) and the joint values there come out for non-decreasing t. Arc length is
// piecewise linear in time through the knot times (KnotSet::desiredArcLength, the same formula),
// so the stored reference of prepare() and the on-line measuring of a method agree bit for bit.
// Holds only the knots around the last t asked for.

#include <cstddef>
#include <deque>

#include "common/vec2.h"

namespace trajlab {

class JointPath;

// The desired motion at one time.
struct DesiredState {
  double arcLength = 0;       // s_d(t) along the path [m]
  Vec2 point = Vec2::Zero();  // p_d(t) [m]
  Joints q = Joints::Zero();  // the joint path at p_d(t): θ1 continuous along the path [rad]
};

class DesiredCursor {
 public:
  // `jointPath` must outlive the cursor.
  explicit DesiredCursor(const JointPath& jointPath) : jointPath_(jointPath) {}

  // Knot k = 0, 1, …: its time [s] (strictly increasing) and arc length [m].
  void addKnot(double time, double arcLength);
  // The last knot was added: times beyond it are the path's end.
  void finish() { finished_ = true; }

  // The desired state at t [s], t not below the previous call's; before t_0: the start. Throws
  // std::logic_error for a t beyond the last knot added before finish(), or an earlier t than
  // the previous call's (a caller's bug: the knots it needs are not known yet, or gone).
  DesiredState at(double t);

 private:
  struct KnotTime {
    double time, arcLength;  // [s], [m]
  };
  const JointPath& jointPath_;
  std::deque<KnotTime> knots_;  // from the knot at or before the last t on
  bool finished_ = false;
  double lastT_ = -1e300;       // the last t asked for [s]
  std::size_t pathCursor_ = 0;  // where the path's last lookup ended
  std::size_t cursor_ = 0;      // where the joint path's last lookup ended
};

}  // namespace trajlab
