// Evaluation: Horner with derivatives, right-continuity and left limits, times, the servo grid.

#include <gtest/gtest.h>

#include "common/error.h"
#include "eval/evaluate_piece.h"
#include "eval/servo_sampler.h"
#include "eval/trajectory.h"

namespace trajlab {
namespace {

// Two pieces: q = 1 + 2τ + 3τ² − τ³ + 0.5τ⁴ + 0.25τ⁵ on [0, 1], then a line.
std::vector<Piece<double>> twoPieces() {
  Piece<double> a;
  a.t0 = 2.0;
  a.duration = 1.0;
  a.degree = 5;
  a.c[0] = {1, 2, 3, -1, 0.5, 0.25};
  a.c[1] = {0, 1, 0, 0, 0, 0};
  Piece<double> b;
  b.t0 = 3.0;
  b.duration = 0.5;
  b.degree = 1;
  b.c[0] = {5.75, -1, 0, 0, 0, 0};
  b.c[1] = {1, 0, 0, 0, 0, 0};
  b.segment = 1;
  return {a, b};
}

TEST(EvaluatePiece, DerivativesByHorner) {
  const Piece<double> p = twoPieces()[0];
  const double t = 0.3;
  const PieceValue<double> v = evaluatePiece(p, t);
  EXPECT_DOUBLE_EQ(
      v.q[0], 1 + 2 * t + 3 * t * t - t * t * t + 0.5 * std::pow(t, 4) + 0.25 * std::pow(t, 5));
  EXPECT_DOUBLE_EQ(v.dq[0], 2 + 6 * t - 3 * t * t + 2 * t * t * t + 1.25 * std::pow(t, 4));
  EXPECT_DOUBLE_EQ(v.ddq[0], 6 - 6 * t + 6 * t * t + 5 * t * t * t);
  EXPECT_DOUBLE_EQ(v.dddq[0], -6 + 12 * t + 15 * t * t);
  EXPECT_DOUBLE_EQ(v.q[1], 0.3);
  EXPECT_DOUBLE_EQ(v.dq[1], 1);
  EXPECT_DOUBLE_EQ(v.ddq[1], 0);
  // Positions only: the same position, no derivatives.
  const PieceValue<double> q = evaluatePiece<double, 0>(p, t);
  EXPECT_EQ(q.q, v.q);
  EXPECT_EQ(q.dq[0], 0);
  EXPECT_EQ((evaluatePiece<double, 1>(p, t).dq), v.dq);
}

TEST(Trajectory, RightContinuousWithLeftLimits) {
  const Trajectory tr(twoPieces());
  EXPECT_DOUBLE_EQ(tr.startTime(), 2);
  EXPECT_DOUBLE_EQ(tr.endTime(), 3.5);
  EXPECT_DOUBLE_EQ(tr.duration(), 1.5);
  // At the break: right value from the line, left limit from the quintic.
  EXPECT_DOUBLE_EQ(tr.at(3.0).dq[0], -1);
  EXPECT_DOUBLE_EQ(tr.leftLimit(3.0).dq[0], 2 + 6 - 3 + 2 + 1.25);
  EXPECT_DOUBLE_EQ(tr.leftLimit(3.0).q[0], 5.75);
  EXPECT_DOUBLE_EQ(tr.at(3.5).q[0], 5.25);  // the end state
  EXPECT_DOUBLE_EQ(tr.at(2.0).q[0], 1);
  EXPECT_EQ(tr.knotTimes(), (std::vector<double>{2, 3, 3.5}));
  EXPECT_EQ(tr.breakTimes(), (std::vector<double>{2, 3, 3.5}));
}

TEST(Trajectory, OutOfRangeIsAnError) {
  const Trajectory tr(twoPieces());
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message([&] { tr.at(1.9); }), "time 1.9 s is outside the trajectory [2, 3.5] s");
  EXPECT_EQ(message([&] { tr.at(3.6); }), "time 3.6 s is outside the trajectory [2, 3.5] s");
  EXPECT_EQ(message([&] { tr.leftLimit(2.0); }), "left limit at 2 s is outside (2, 3.5] s");
  EXPECT_EQ(message([&] { servoTimes(2, 3.5, 0); }), "servo_period = 0 s must be positive");
  EXPECT_EQ(message([] { Trajectory bad(std::vector<Piece<double>>{}); }),
            "a trajectory needs at least one piece");
  auto gap = twoPieces();
  gap[1].t0 = 3.1;
  EXPECT_EQ(message([&] { Trajectory bad(gap); }),
            "piece 1 starts at 3.1 s, not where the previous one ends (3 s)");
  EXPECT_EQ(message([] { Trajectory().startTime(); }), "the trajectory is empty");
}

TEST(Trajectory, ServoGridEndsAtTheEnd) {
  const auto times = servoTimes(2, 3.5, 0.4);
  EXPECT_EQ(times, (std::vector<double>{2, 2.4, 2.8, 2.0 + 3 * 0.4, 3.5}));
  // On the grid: t_n is not repeated.
  EXPECT_EQ(servoTimes(2, 3.5, 0.5), (std::vector<double>{2, 2.5, 3, 3.5}));
  const auto fine = servoTimes(2, 3.5, 0.001);
  EXPECT_EQ(fine.size(), 1501u);
  EXPECT_EQ(fine.back(), 3.5);
}

TEST(Trajectory, ServoSamplerEvaluatesTheRightPieceAtEveryGridTime) {
  // Fed piece by piece, the sampler visits servoTimes and picks the piece at() picks.
  const Trajectory tr(twoPieces());
  const auto fine = servoTimes(2, 3.5, 0.001);
  ServoSampler sampler(2, 0.001);
  size_t k = 0;
  const auto check = [&](double t, const Piece<double>& piece) {
    ASSERT_LT(k, fine.size());
    EXPECT_EQ(t, fine[k]);
    const PieceValue<double> v = evaluatePiece(piece, t - piece.t0);
    EXPECT_EQ(v.q[0], tr.at(t).q[0]) << t;
    EXPECT_EQ(v.ddq[1], tr.at(t).ddq[1]) << t;
    ++k;
  };
  for (const Piece<double>& p : tr.pieces()) sampler.add(p, check);
  sampler.finish(3.5, check);
  EXPECT_EQ(k, fine.size());
}

}  // namespace
}  // namespace trajlab
