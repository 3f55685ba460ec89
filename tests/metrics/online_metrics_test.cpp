// Metrics measured while sampling: the on-line measuring of every method (measureMethods, nothing
// stored) gives the stored pipeline's metrics (prepare + planMethod) bit for bit, keeps per-knot
// lists only up to limits::kMaxListedSegments, and refuses what would hold the whole path.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "common/error.h"
#include "common/limits.h"
#include "io/comparison_file.h"
#include "knots/desired_cursor.h"
#include "pipeline/compare.h"
#include "pipeline/online_scenario.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "support/error_of.h"

namespace trajlab {
namespace {

using json = nlohmann::ordered_json;

// Each method's compare row (or its error) from both pipelines, compared as exact JSON text.
void expectSameRows(const Scenario& scenario, const std::string& what) {
  const std::vector<MethodOutcome> stored = compareMethods(prepare(scenario), everyMethod());
  const std::vector<MethodOutcome> online =
      measureMethods(prepareMeasuring(scenario), everyMethod());
  ASSERT_EQ(stored.size(), online.size());
  for (size_t i = 0; i < stored.size(); ++i) {
    const std::string id(methodInfo(stored[i].method).id);
    EXPECT_EQ(online[i].method, stored[i].method);
    ASSERT_EQ(online[i].result.has_value(), stored[i].result.has_value()) << what << " " << id;
    if (!stored[i].result) {
      EXPECT_EQ(online[i].error, stored[i].error) << what << " " << id;
      continue;
    }
    EXPECT_TRUE(online[i].result->samples.empty());
    EXPECT_TRUE(online[i].result->trajectory.empty());
    EXPECT_EQ(metricsJson(online[i].result->metrics).dump(),
              metricsJson(stored[i].result->metrics).dump())
        << what << " " << id;
  }
}

TEST(OnlineMetrics, EqualTheStoredPipelineOnThePaperExample) {
  expectSameRows(paperExample(), "paper example");
}

TEST(OnlineMetrics, EqualTheStoredPipelineOnATaughtWaveAndAnArc) {
  Scenario wave = paperExample();
  wave.path.type = PathSpec::Type::Polyline;
  wave.path.points.clear();
  for (int k = 0; k < 60; ++k) {
    const double u = k / 59.0;
    wave.path.points.push_back({0.45 + 0.02 * std::sin(40 * kPi * u), 0.25 - 0.5 * u});
  }
  wave.knots.mode = KnotSpec::Mode::Vertices;
  wave.timing.mode = TimingSpec::Mode::Equal;
  wave.timing.segmentTime = 0.02;
  expectSameRows(wave, "wave");

  Scenario arc = paperExample();
  arc.path.type = PathSpec::Type::Arc;
  arc.path.center = {0.3, 0.1};
  arc.path.radius = 0.15;
  arc.path.startDeg = -60;
  arc.path.endDeg = 200;
  arc.knots.segments = 13;
  expectSameRows(arc, "arc");
}

// Seeded random scenarios: knot count, end factor s, servo period, blend ratio, block size.
TEST(OnlineMetrics, EqualTheStoredPipelineOnRandomScenarios) {
  std::mt19937 random(20261216);
  const auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(random);
  };
  for (int trial = 0; trial < 12; ++trial) {
    Scenario s = paperExample();
    s.knots.segments = std::uniform_int_distribution<int>(1, 40)(random);
    s.knots.s = uniform(1, 4);
    s.servoPeriod = uniform(2e-4, 0.03);
    s.planner.blendRatio = uniform(0.05, 0.5);
    s.planner.blockSize = std::uniform_int_distribution<int>(1, 5)(random);
    s.timing.speed = uniform(0.05, 0.5);
    expectSameRows(
        s, "trial " + std::to_string(trial) + " (n = " + std::to_string(s.knots.segments) + ")");
  }
}

TEST(OnlineMetrics, BeyondTheListedSegmentsOnlyTheCountsAreKept) {
  Scenario s = paperExample();
  s.knots.segments = limits::kMaxListedSegments + 1;
  s.servoPeriod = 0.01;
  const std::vector<Method> methods = {Method::Linear, Method::LspbCubic};
  const std::vector<MethodOutcome> stored = compareMethods(prepare(s), methods);
  const std::vector<MethodOutcome> online = measureMethods(prepareMeasuring(s), methods);
  for (size_t i = 0; i < methods.size(); ++i) {
    const Metrics& full = stored[i].result->metrics;
    const Metrics& counted = online[i].result->metrics;
    EXPECT_TRUE(full.listed);
    EXPECT_FALSE(counted.listed);
    EXPECT_TRUE(counted.continuity.empty());
    ASSERT_EQ(full.continuity.size(), static_cast<size_t>(limits::kMaxListedSegments + 2));
    for (Continuity c : {Continuity::C0, Continuity::C1, Continuity::C2}) {
      const long listed = std::count(full.continuity.begin(), full.continuity.end(), c);
      EXPECT_EQ(full.continuityCount[static_cast<int>(c)], listed);
      EXPECT_EQ(counted.continuityCount[static_cast<int>(c)], listed);
    }
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_TRUE(counted.joints[j].impulses.empty());
      EXPECT_EQ(counted.joints[j].impulseCount, static_cast<long>(full.joints[j].impulses.size()));
      EXPECT_EQ(counted.joints[j].meanAccInclImpulses, full.joints[j].meanAccInclImpulses);
    }
    EXPECT_EQ(counted.cartesianError.max, full.cartesianError.max);
    // The file says the lists are not kept: null, beside the counts.
    const json row = metricsJson(counted);
    EXPECT_TRUE(row["continuity"].is_null());
    EXPECT_TRUE(row["joints"][0]["impulses"].is_null());
    EXPECT_EQ(row["continuity_counts"]["C0"], counted.continuityCount[0]);
  }
  // Linear interpolation jumps in velocity at every knot: all C0, n + 1 impulses per joint.
  EXPECT_EQ(online[0].result->metrics.continuityCount[0], limits::kMaxListedSegments + 2);
  EXPECT_EQ(online[0].result->metrics.joints[1].impulseCount, limits::kMaxListedSegments + 2);
}

TEST(OnlineMetrics, AMethodThatHoldsTheWholePathIsRefusedBeyondTheStoredSegments) {
  Scenario s = paperExample();
  s.knots.segments = limits::kMaxStoredSegments + 1;
  s.knots.s = 1;
  const std::vector<MethodOutcome> online =
      measureMethods(prepareMeasuring(s), {Method::GlobalSpline, Method::Linear});
  EXPECT_FALSE(online[0].result);
  EXPECT_EQ(
      online[0].error,
      "knots.segments = 100001: method 'global-spline' plans the whole path as one block and holds "
      "it, so it takes at most 100000 segments");
  ASSERT_TRUE(online[1].result) << online[1].error;
  EXPECT_FALSE(online[1].result->metrics.listed);
  EXPECT_EQ(errorOf([&] { prepare(s); }),
            "knots.segments = 100001: the stored pipeline (the window, plan --out, simulate) keeps "
            "every knot and piece of every method, at most 100000 segments (compare, sweep, "
            "optimize and plan --stream plan on-line up to 1000000)");
}

TEST(OnlineMetrics, TooManySamplesAreRefusedNamingTheLimitPerMethod) {
  Scenario s = paperExample();
  s.servoPeriod = 1e-7;
  EXPECT_EQ(errorOf([&] { prepareMeasuring(s); }),
            "cannot measure the methods: servo_period = 1e-07 s over a 3.17127 s motion gives "
            "31712709 samples, more than the limit of 10000000 samples per method (raise the "
            "servo period, or shorten the motion)");
}

TEST(DesiredCursor, WalksTheKnotSetsDesiredMotion) {
  const PreparedScenario prepared = prepare(paperExample());
  const KnotSet& knots = prepared.knots;
  DesiredCursor cursor(prepared.jointPath);
  cursor.addKnot(knots.time[0], knots.arcLength[0]);
  cursor.addKnot(knots.time[1], knots.arcLength[1]);
  EXPECT_THROW(cursor.at(knots.time[1] + 1e-9), std::logic_error);  // knot 2 not known yet
  EXPECT_EQ(cursor.at(-1).arcLength, knots.arcLength[0]);
  for (int k = 2; k <= knots.segments(); ++k) cursor.addKnot(knots.time[k], knots.arcLength[k]);
  cursor.finish();
  std::vector<double> times;
  for (int k = 0; k <= knots.segments(); ++k) {
    times.push_back(knots.time[k]);
    if (k < knots.segments()) times.push_back(0.3 * knots.time[k] + 0.7 * knots.time[k + 1]);
  }
  times.push_back(knots.time.back() + 1);
  for (double t : times) {
    const DesiredState d = cursor.at(t);
    EXPECT_EQ(d.arcLength, knots.desiredArcLength(t)) << "t = " << t;
    EXPECT_EQ(d.point, prepared.path.pointAt(knots.desiredArcLength(t)));
    EXPECT_EQ(d.q, prepared.jointPath.at(knots.desiredArcLength(t)));
  }
  EXPECT_THROW(cursor.at(0.5), std::logic_error);  // earlier than before
}

}  // namespace
}  // namespace trajlab
