// Rate limits (robot.limits) on the paper example: exactly the methods above a limit are flagged,
// at the first times found here independently (a fine scan and bisection of each piece's
// derivative, and the velocity jumps between pieces); limits above every method's largest value
// flag none; the on-line pipeline reports the same; time-scale to fit meets the tightest limit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/vec2.h"
#include "io/comparison_file.h"
#include "metrics/limit_fit.h"
#include "pipeline/compare.h"
#include "pipeline/online_scenario.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method_info.h"
#include "scenario/scenario.h"

namespace trajlab {
namespace {

using json = nlohmann::ordered_json;

// The r-th derivative of joint j of a piece at local time τ, from the coefficients directly.
double derivativeAt(const Piece<double>& p, int j, int r, double tau) {
  double value = 0;
  for (int k = r; k <= p.degree; ++k) {
    double factor = 1;
    for (int m = 0; m < r; ++m) factor *= k - m;
    value += factor * p.c[j][k] * std::pow(tau, k - r);
  }
  return value;
}

// The first time |r-th derivative of joint j| rises above `limit` on the finite parts: a scan
// of 2000 steps per piece, then bisection to 1e-13 s.
std::optional<double> firstAboveByScan(const Trajectory& trajectory, int j, int r, double limit) {
  for (const Piece<double>& p : trajectory.pieces()) {
    const auto over = [&](double tau) { return std::abs(derivativeAt(p, j, r, tau)) > limit; };
    if (over(0)) return p.t0;
    const int steps = 2000;
    for (int i = 1; i <= steps; ++i) {
      double lo = p.duration * (i - 1) / steps, hi = p.duration * i / steps;
      if (!over(hi)) continue;
      while (hi - lo > 1e-13) (over(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
      return p.t0 + hi;
    }
  }
  return std::nullopt;
}

// The first break (from rest at the start, between pieces, to rest at the end) where joint j's
// derivative of order r jumps by more than `tolerance`.
std::optional<double> firstJump(const Trajectory& trajectory, int j, int r, double tolerance) {
  double before = 0;  // at rest before t_0
  for (const Piece<double>& p : trajectory.pieces()) {
    if (std::abs(derivativeAt(p, j, r, 0) - before) > tolerance) return p.t0;
    before = derivativeAt(p, j, r, p.duration);
  }
  if (std::abs(before) > tolerance) return trajectory.endTime();
  return std::nullopt;
}

// The earlier of two optional times.
std::optional<double> earlier(std::optional<double> a, std::optional<double> b) {
  if (!a) return b;
  if (!b) return a;
  return std::min(*a, *b);
}

// The check of joint j and `kind` in m (it must be there).
const LimitCheck& checkOf(const Metrics& m, int j, RateKind kind) {
  for (const LimitCheck& c : m.limitChecks)
    if (c.joint == j && c.kind == kind) return c;
  throw std::logic_error("no such check");
}

std::vector<MethodOutcome> storedOutcomes(const Scenario& s) {
  return compareMethods(prepare(s), everyMethod());
}

// θ2's largest |velocity| of every method that runs, ascending.
std::vector<double> largestVelocities(const std::vector<MethodOutcome>& outcomes) {
  std::vector<double> v;
  for (const MethodOutcome& o : outcomes)
    if (o.result) v.push_back(o.result->metrics.joints[1].maxVel);
  std::sort(v.begin(), v.end());
  return v;
}

TEST(RateLimits, NoLimitsNoChecksAndRowsWithoutTheLimitKeys) {
  for (const MethodOutcome& o : storedOutcomes(paperExample())) {
    if (!o.result) continue;
    EXPECT_TRUE(o.result->metrics.limitChecks.empty());
    const json row = metricsJson(o.result->metrics);
    EXPECT_FALSE(row.contains("limits_exceeded"));
    EXPECT_FALSE(row.contains("limits_exceeded_count"));
    EXPECT_FALSE(row.contains("fit_limits"));
  }
}

TEST(RateLimits, AVelocityLimitFlagsExactlyTheMethodsAboveItAtTheirFirstCrossing) {
  Scenario s = paperExample();
  const std::vector<double> largest = largestVelocities(storedOutcomes(s));
  ASSERT_GE(largest.size(), 4u);
  // Between the middle two: some methods above, some below. θ1 unlimited in effect.
  const double limitRad = 0.5 * (largest[largest.size() / 2 - 1] + largest[largest.size() / 2]);
  s.robot.rateLimitsDeg[0] = std::array<double, 2>{1e6, radToDeg(limitRad)};
  int above = 0, below = 0;
  for (const MethodOutcome& o : storedOutcomes(s)) {
    if (!o.result) continue;
    const Metrics& m = o.result->metrics;
    const std::string id(methodInfo(o.method).id);
    ASSERT_EQ(m.limitChecks.size(), 2u) << id;
    const LimitCheck& c = checkOf(m, 1, RateKind::Velocity);
    EXPECT_FALSE(checkOf(m, 0, RateKind::Velocity).exceeded()) << id;
    EXPECT_EQ(c.largest, m.joints[1].maxVel) << id;
    const std::optional<double> expected =
        firstAboveByScan(o.result->trajectory, 1, 1, c.limit * (1 + kLimitTolerance));
    ASSERT_EQ(c.exceeded(), expected.has_value()) << id;
    EXPECT_EQ(c.exceeded(), m.joints[1].maxVel > limitRad) << id;
    if (expected) {
      EXPECT_NEAR(*c.firstExceeded, *expected, 1e-9) << id;
      ++above;
    } else {
      ++below;
    }
    EXPECT_EQ(limitsExceededCount(m), c.exceeded() ? 1 : 0);
  }
  EXPECT_GT(above, 0);
  EXPECT_GT(below, 0);
}

TEST(RateLimits, AccelerationAndJerkLimitsCountImpulsesAndJumpsFirst) {
  Scenario s = paperExample();
  // Limits at half of the paper example's typical values: the finite parts of some methods cross
  // them, and every velocity jump (acceleration) or acceleration jump (jerk) exceeds them.
  s.robot.rateLimitsDeg[1] = std::array<double, 2>{200, 200};
  s.robot.rateLimitsDeg[2] = std::array<double, 2>{5000, 5000};
  int impulses = 0, finite = 0, within = 0;
  for (const MethodOutcome& o : storedOutcomes(s)) {
    if (!o.result) continue;
    const Metrics& m = o.result->metrics;
    const Trajectory& t = o.result->trajectory;
    const std::string id(methodInfo(o.method).id);
    for (int j = 0; j < 2; ++j) {
      const LimitCheck& acc = checkOf(m, j, RateKind::Acceleration);
      const std::optional<double> velocityJump = firstJump(t, j, 1, 1e-9);
      const std::optional<double> expectedAcc =
          earlier(velocityJump, firstAboveByScan(t, j, 2, acc.limit * (1 + kLimitTolerance)));
      EXPECT_EQ(acc.impulse, velocityJump.has_value()) << id << " θ" << j + 1;
      ASSERT_EQ(acc.exceeded(), expectedAcc.has_value()) << id << " θ" << j + 1;
      if (expectedAcc) {
        EXPECT_NEAR(*acc.firstExceeded, *expectedAcc, 1e-9) << id;
      }
      impulses += acc.impulse;
      finite += acc.exceeded() && !acc.impulse;
      within += !acc.exceeded();

      const LimitCheck& jerk = checkOf(m, j, RateKind::Jerk);
      const std::optional<double> jump = earlier(velocityJump, firstJump(t, j, 2, 1e-7));
      const std::optional<double> expectedJerk =
          earlier(jump, firstAboveByScan(t, j, 3, jerk.limit * (1 + kLimitTolerance)));
      EXPECT_EQ(jerk.impulse, jump.has_value()) << id << " θ" << j + 1;
      ASSERT_EQ(jerk.exceeded(), expectedJerk.has_value()) << id << " θ" << j + 1;
      if (expectedJerk) {
        EXPECT_NEAR(*jerk.firstExceeded, *expectedJerk, 1e-9) << id;
      }
    }
  }
  EXPECT_GT(impulses, 0);
  EXPECT_GT(finite + within, 0);
}

TEST(RateLimits, LimitsAboveEveryMethodsLargestValueFlagNone) {
  Scenario s = paperExample();
  double v = 0, a = 0, jerk = 0;
  for (const MethodOutcome& o : storedOutcomes(s))
    if (o.result)
      for (const JointMetrics& jm : o.result->metrics.joints) {
        v = std::max(v, jm.maxVel);
        a = std::max(a, jm.maxAcc);
        jerk = std::max(jerk, jm.maxJerk);
      }
  s.robot.rateLimitsDeg[0] = std::array<double, 2>{radToDeg(v) * 1.01, radToDeg(v) * 1.01};
  s.robot.rateLimitsDeg[1] = std::array<double, 2>{radToDeg(a) * 1.01, radToDeg(a) * 1.01};
  for (const MethodOutcome& o : storedOutcomes(s)) {
    if (!o.result) continue;
    const Metrics& m = o.result->metrics;
    for (const LimitCheck& c : m.limitChecks) {
      if (!c.impulse) {
        EXPECT_FALSE(c.exceeded()) << methodInfo(o.method).id;
      }
    }
    // Only velocity jumps exceed the acceleration limit.
    const bool jumps = m.joints[0].impulseCount + m.joints[1].impulseCount > 0;
    EXPECT_EQ(limitsExceededCount(m) > 0, jumps) << methodInfo(o.method).id;
  }
}

TEST(RateLimits, TheOnLinePipelineReportsTheSame) {
  Scenario s = paperExample();
  s.robot.rateLimitsDeg[0] = std::array<double, 2>{30, 40};
  s.robot.rateLimitsDeg[1] = std::array<double, 2>{200, 300};
  s.robot.rateLimitsDeg[2] = std::array<double, 2>{4000, 5000};
  const std::vector<MethodOutcome> stored = storedOutcomes(s);
  const std::vector<MethodOutcome> online = measureMethods(prepareMeasuring(s), everyMethod());
  ASSERT_EQ(stored.size(), online.size());
  for (size_t i = 0; i < stored.size(); ++i) {
    if (!stored[i].result) continue;
    EXPECT_EQ(metricsJson(online[i].result->metrics).dump(),
              metricsJson(stored[i].result->metrics).dump());
  }
  EXPECT_NE(comparisonJson(stored).find("\"limits_exceeded\": ["), std::string::npos);
}

TEST(RateLimits, TimeScaleToFitMeetsTheTightestLimitAndNoOther) {
  Scenario s = paperExample();
  s.robot.rateLimitsDeg[0] = std::array<double, 2>{30, 40};
  s.robot.rateLimitsDeg[1] = std::array<double, 2>{150, 300};
  int fitted = 0, impossible = 0;
  for (const MethodOutcome& o : storedOutcomes(s)) {
    if (!o.result) continue;
    const std::string id(methodInfo(o.method).id);
    const LimitFit fit = fitLimits(o.result->metrics);
    if (!fit.possible) {
      // Only a velocity jump (an acceleration impulse) leaves no scale.
      EXPECT_TRUE(o.result->metrics.limitChecks[fit.tightest].impulse) << id;
      EXPECT_NE(fit.why.find("impulse"), std::string::npos) << id;
      ++impossible;
      continue;
    }
    Scenario scaled = s;
    scaled.planner.method = o.method;
    scaled.timing = timeScaledTiming(s.timing, fit.scale);
    const PlanResult again = planMethod(prepare(scaled));
    const Metrics& m = again.metrics;
    EXPECT_NEAR(m.duration, o.result->metrics.duration * fit.scale, 1e-9) << id;
    EXPECT_NEAR(fit.cycleTimeChange, m.duration - o.result->metrics.duration, 1e-9) << id;
    const LimitCheck& tightest = m.limitChecks[fit.tightest];
    EXPECT_NEAR(tightest.largest / tightest.limit, 1.0, 1e-9) << id;
    for (const LimitCheck& c : m.limitChecks) EXPECT_FALSE(c.exceeded()) << id;
    ++fitted;
  }
  EXPECT_GT(fitted, 0);
  EXPECT_GT(impossible, 0);
}

TEST(RateLimits, TimeScaledTimingChangesOnlyTheModesKey) {
  TimingSpec t;
  t.mode = TimingSpec::Mode::Speed;
  EXPECT_EQ(timeScaledTiming(t, 2).speed, t.speed / 2);
  EXPECT_EQ(timeScaledTiming(t, 2).duration, t.duration);
  t.mode = TimingSpec::Mode::Duration;
  EXPECT_EQ(timeScaledTiming(t, 2).duration, t.duration * 2);
  t.mode = TimingSpec::Mode::Equal;
  EXPECT_EQ(timeScaledTiming(t, 2).segmentTime, t.segmentTime * 2);
  EXPECT_EQ(timeScaledTiming(t, 2).speed, t.speed);
}

}  // namespace
}  // namespace trajlab
