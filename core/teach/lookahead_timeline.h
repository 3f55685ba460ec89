#pragma once
// The look-ahead window over time (issue 11, "Teach"): TrajLab's on-line planner (the one the
// streaming pipeline runs, with n known in advance) is fed a path's joint knots one by one, and
// every piece is recorded with the number of knots pushed when it came out, together with what the
// planner holds after each push. For any time t of the motion it then answers what an on-line
// controller executing the motion at t must have received and holds: the knots pushed just in
// time, the piece and block under execution, the pieces already fixed, and the memory kept.

#include <vector>

#include "plan/joint_knot.h"
#include "plan/planner_settings.h"

namespace trajlab {

// One piece as the planner emitted it.
struct TimelinePiece {
  double t0 = 0;          // start time [s]
  double duration = 0;    // length [s], > 0
  int degree = 0;         // polynomial degree (Piece::degree)
  int segment = 0;        // knot segment: 0 for P0→P1 (Piece::segment)
  int block = 0;          // planning block, 0-based (Piece::block)
  int knotsReceived = 0;  // knots P_0 … P_{knotsReceived−1} pushed when the piece came out
  int coefficients = 0;   // coefficients of both joints: (degree + 1) · joints
};

// What the planner holds after a push.
struct PlannerHold {
  int knots = 0;      // knots in its window (OnlinePlanner::heldKnots): P_{received−knots} …
  int firstKnot = 0;  // index of the first knot it holds
};

// The look-ahead state at one time.
struct LookaheadState {
  int knotsReceived = 0;  // the fewest knots, P_0 … P_{knotsReceived−1}, for the piece to exist
  int piece = 0;          // index of the piece under execution (TimelinePiece order)
  int segment = 0;        // its knot segment
  int block = 0;          // its planning block
  int piecesFixed = 0;    // pieces planned by then (indices < piecesFixed), executed or kept
  // The window the piece was planned from: the knots the planner held as the last of them came
  // in, P_windowFirstKnot … P_{knotsReceived−1}.
  int windowKnots = 0;
  int windowFirstKnot = 0;
  // What it keeps after planning: P_heldFirstKnot … P_{knotsReceived−1} (OnlinePlanner::heldKnots).
  int heldKnots = 0;
  int heldFirstKnot = 0;
  // Coefficients kept for execution: those of the fixed pieces from the executing one on (both
  // joints; Σ (degree + 1) · joints), the "current block's coefficients" of the paper.
  int keptCoefficients = 0;
  // Memory those hold [bytes]: the held knots' entries (time, joint values and the segment
  // into each, as the planner stores them) plus 8 bytes a kept coefficient.
  long bytes = 0;
};

class LookaheadTimeline {
 public:
  // Plans `knots` (P_0 … P_n, times increasing) with `settings` on-line, knot by knot. Throws
  // Error as OnlinePlanner does (too few knots for the method, bad settings, times not
  // increasing).
  LookaheadTimeline(const PlannerSettings& settings, const std::vector<JointKnot<double>>& knots);

  // The state at time t [s]; t before the first piece or after the last is clamped to the motion.
  LookaheadState at(double t) const;

  const std::vector<TimelinePiece>& pieces() const { return pieces_; }  // in time order
  int knotCount() const { return static_cast<int>(holds_.size()); }     // n + 1
  int lookahead() const { return lookahead_; }  // knots [OnlinePlanner::lookahead]
  int blockSize() const { return blockSize_; }  // segments [OnlinePlanner::blockSize]

 private:
  std::vector<TimelinePiece> pieces_;
  std::vector<PlannerHold> holds_;  // after pushing P_k: holds_[k]
  int lookahead_ = 0;
  int blockSize_ = 0;
};

}  // namespace trajlab
