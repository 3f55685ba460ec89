#pragma once
// Shared checks of the planner tests: planning both ways, piece equality, knot hits, continuity.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "eval/trajectory.h"
#include "plan/batch.h"
#include "plan/planner_settings.h"

namespace trajlab::test {

// Plans on-line without telling the planner n, popping after every push.
inline std::vector<Piece<double>> planOnline(const PlannerSettings& settings,
                                             const std::vector<JointKnot<double>>& knots) {
  OnlinePlanner<double> planner(settings);
  std::vector<Piece<double>> pieces;
  for (const auto& k : knots) {
    planner.push(k);
    while (planner.hasPiece()) pieces.push_back(planner.popPiece());
  }
  planner.finish();
  while (planner.hasPiece()) pieces.push_back(planner.popPiece());
  return pieces;
}

// Bit-for-bit equality of two piece lists.
inline void expectIdentical(const std::vector<Piece<double>>& a,
                            const std::vector<Piece<double>>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("piece " + std::to_string(i));
    EXPECT_EQ(a[i].t0, b[i].t0);
    EXPECT_EQ(a[i].duration, b[i].duration);
    EXPECT_EQ(a[i].degree, b[i].degree);
    EXPECT_EQ(a[i].c, b[i].c);
    EXPECT_EQ(a[i].segment, b[i].segment);
    EXPECT_EQ(a[i].block, b[i].block);
    EXPECT_EQ(a[i].endsAtKnot, b[i].endsAtKnot);
  }
}

// Largest |value| of a joint quantity over the knots, for relative tolerances.
inline double scaleOf(const Trajectory& tr, const std::vector<JointKnot<double>>& knots,
                      Joints JointState::*member) {
  double scale = 1;
  for (const auto& k : knots) scale = std::max(scale, (tr.at(k.t).*member).cwiseAbs().maxCoeff());
  return scale;
}

// Every knot hit to 1e-12 from both sides; pieces tile [t_0, t_n]; position continuous at every
// break and velocity continuous at breaks inside a segment (LSPB blends).
inline void expectWellFormed(const Trajectory& tr, const std::vector<JointKnot<double>>& knots) {
  EXPECT_EQ(tr.startTime(), knots.front().t);
  EXPECT_NEAR(tr.endTime(), knots.back().t, 1e-12);
  for (size_t k = 0; k < knots.size(); ++k) {
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_NEAR(tr.at(knots[k].t).q[j], knots[k].q[j], 1e-12) << "knot " << k;
      if (k > 0) {
        EXPECT_NEAR(tr.leftLimit(knots[k].t).q[j], knots[k].q[j], 1e-12) << "knot " << k;
      }
    }
  }
  const double vScale = scaleOf(tr, knots, &JointState::dq);
  const auto& pieces = tr.pieces();
  for (size_t i = 0; i + 1 < pieces.size(); ++i) {
    const double t = pieces[i + 1].t0;
    const JointState left = tr.leftLimit(t), right = tr.at(t);
    EXPECT_NEAR((left.q - right.q).cwiseAbs().maxCoeff(), 0, 1e-12) << "break " << t;
    if (!pieces[i].endsAtKnot) {
      EXPECT_NEAR((left.dq - right.dq).cwiseAbs().maxCoeff(), 0, 1e-9 * vScale) << "blend " << t;
    }
    EXPECT_EQ(pieces[i].segment + (pieces[i].endsAtKnot ? 1 : 0), pieces[i + 1].segment);
    EXPECT_LE(pieces[i].block, pieces[i + 1].block);
  }
}

}  // namespace trajlab::test
