#include <gtest/gtest.h>

#include "knots/knot_set.h"
#include "knots/knot_stream.h"
#include "metrics/limit_fit.h"
#include "path/path.h"
#include "robot/scara.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab {
namespace {

// The paper's line as three taught points at 0.2, 1 and 1.5 s.
Scenario taught() {
  Scenario s = paperExample();
  s.path.points = {Vec2(0.496, 0.276), Vec2(0.496, 0), Vec2(0.496, -0.298)};
  s.knots.mode = KnotSpec::Mode::Vertices;
  s.timing.mode = TimingSpec::Mode::Taught;
  s.timing.times = {0.2, 1, 1.5};
  return s;
}

TEST(TaughtTimes, KnotTimesAreTheTimesFromTheFirstAndRoundTrip) {
  const Scenario s = taught();
  const KnotSet knots = buildKnots(s.path.build(), s.knots, s.timing, Scara(s.robot.params()));
  ASSERT_EQ(knots.time.size(), 3u);
  EXPECT_EQ(knots.time[0], 0);
  EXPECT_NEAR(knots.time[1], 0.8, 1e-15);
  EXPECT_NEAR(knots.time[2], 1.3, 1e-15);
  EXPECT_TRUE(parseScenario(scenarioToJson(s), "mem") == s);
  EXPECT_TRUE(checkScenario(s).empty());
}

TEST(TaughtTimes, EachBadTimeIsNamedWithItsIndexValueAndRule) {
  Scenario s = taught();
  s.timing.times = {0, 0.5, 0.4};
  EXPECT_EQ(checkScenario(s), (std::vector<std::string>{
                                  "timing.times[2] = 0.4 must be greater than timing.times[1] = "
                                  "0.5: taught times increase [s]"}));
  s.timing.times = {-1, 0.5, 1};
  EXPECT_EQ(checkScenario(s).at(0), "timing.times[0] = -1 must be from 0 to 100000 [s]");
  s.timing.times = {};
  EXPECT_EQ(checkScenario(s).at(0),
            "timing.times is empty: timing.mode = \"taught\" needs one time per path vertex [s]");
  s = taught();
  s.knots.mode = KnotSpec::Mode::Segments;
  EXPECT_EQ(checkScenario(s).at(0),
            "timing.mode = \"taught\" times the path's vertices: it needs knots.mode = "
            "\"vertices\", not \"segments\"");
}

// Time-scale to fit on a taught trajectory: every taught time k times later, so every knot's time
// from the first is k times longer (what slows the motion k times).
TEST(TaughtTimes, TimeScalingATaughtTrajectoryScalesEveryKnotTime) {
  const Scenario s = taught();
  Scenario slower = s;
  slower.timing = timeScaledTiming(s.timing, 1.5);
  const Scara robot(s.robot.params());
  const KnotSet knots = buildKnots(s.path.build(), s.knots, s.timing, robot);
  const KnotSet scaled = buildKnots(slower.path.build(), slower.knots, slower.timing, robot);
  ASSERT_EQ(scaled.time.size(), knots.time.size());
  for (size_t k = 0; k < knots.time.size(); ++k)
    EXPECT_NEAR(scaled.time[k], 1.5 * knots.time[k], 1e-15) << k;
}

}  // namespace
}  // namespace trajlab
