#include "teach/lookahead_timeline.h"

#include <algorithm>

#include "plan/online_planner.h"
#include "plan/planner_settings.h"

namespace trajlab {

LookaheadTimeline::LookaheadTimeline(const PlannerSettings& settings,
                                     const std::vector<JointKnot<double>>& knots) {
  const int segments = knots.empty() ? 0 : static_cast<int>(knots.size()) - 1;
  // As the streaming pipeline (eval/KnotSampler) runs it: n given in advance.
  OnlinePlanner<double> planner(settings, segments);
  lookahead_ = planner.lookahead();
  blockSize_ = planner.blockSize();
  pieces_.reserve(knots.size());
  holds_.reserve(knots.size());
  int received = 0;
  const auto collect = [&] {
    while (planner.hasPiece()) {
      const Piece<double> p = planner.popPiece();
      pieces_.push_back(
          {p.t0, p.duration, p.degree, p.segment, p.block, received, (p.degree + 1) * kJoints});
    }
  };
  for (const JointKnot<double>& knot : knots) {
    planner.push(knot);
    ++received;
    holds_.push_back({planner.heldKnots(), received - planner.heldKnots()});
    collect();
  }
  planner.finish();  // validates n against the method (also for no knots at all)
  collect();
}

LookaheadState LookaheadTimeline::at(double t) const {
  // The piece under execution: the last that starts at or before t (the first before the motion).
  const auto after =
      std::upper_bound(pieces_.begin(), pieces_.end(), t,
                       [](double time, const TimelinePiece& p) { return time < p.t0; });
  const int index = after == pieces_.begin() ? 0 : static_cast<int>(after - pieces_.begin()) - 1;
  const TimelinePiece& piece = pieces_[index];
  LookaheadState s;
  s.knotsReceived = piece.knotsReceived;
  s.piece = index;
  s.segment = piece.segment;
  s.block = piece.block;
  // Pieces come out in time order, so those fixed by then are a prefix.
  const auto fixedEnd = std::upper_bound(
      pieces_.begin(), pieces_.end(), piece.knotsReceived,
      [](int received, const TimelinePiece& p) { return received < p.knotsReceived; });
  s.piecesFixed = static_cast<int>(fixedEnd - pieces_.begin());
  const int last = piece.knotsReceived - 1;  // the knot whose push gave the piece
  s.windowKnots = (last > 0 ? holds_[last - 1].knots : 0) + 1;
  s.windowFirstKnot = piece.knotsReceived - s.windowKnots;
  const PlannerHold& hold = holds_[last];
  s.heldKnots = hold.knots;
  s.heldFirstKnot = hold.firstKnot;
  for (int i = index; i < s.piecesFixed; ++i) s.keptCoefficients += pieces_[i].coefficients;
  s.bytes = static_cast<long>(hold.knots) * static_cast<long>(sizeof(HeldKnot<double>)) +
            static_cast<long>(s.keptCoefficients) * static_cast<long>(sizeof(double));
  return s;
}

}  // namespace trajlab
