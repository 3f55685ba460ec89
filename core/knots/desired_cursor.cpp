#include "knots/desired_cursor.h"

#include <stdexcept>

#include "joint_path/joint_path.h"
#include "knots/knot_set.h"

namespace trajlab {

void DesiredCursor::addKnot(double time, double arcLength) {
  if (finished_ || (!knots_.empty() && !(time > knots_.back().time)))
    throw std::logic_error("DesiredCursor: knot times must increase, and come before finish()");
  knots_.push_back({time, arcLength});
}

DesiredState DesiredCursor::at(double t) {
  if (knots_.empty() || t < lastT_ || (!finished_ && t > knots_.back().time))
    throw std::logic_error("DesiredCursor: t outside the knots known, or earlier than before");
  lastT_ = t;
  // Forget the knots before the segment holding t: every later t lies at or after it.
  while (knots_.size() > 1 && knots_[1].time <= t) knots_.pop_front();

  // KnotSet::desiredArcLength on the two knots around t: the start before t_0, the last knot's
  // arc length at or after it.
  DesiredState d;
  if (t <= knots_.front().time || knots_.size() == 1)
    d.arcLength = knots_.front().arcLength;
  else
    d.arcLength = arcLengthBetween(knots_[0].time, knots_[1].time, knots_[0].arcLength,
                                   knots_[1].arcLength, t);
  d.point = jointPath_.path().pointAt(d.arcLength, pathCursor_);
  d.q = jointPath_.at(d.arcLength, d.point, cursor_);
  return d;
}

}  // namespace trajlab
