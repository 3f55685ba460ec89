// Knot selection and timing: end/interior = 1/s, lengths sum to the path, times add up.

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "knots/knot_set.h"
#include "knots/knot_stream.h"
#include "path/path.h"
#include "robot/scara.h"
#include "scenario/scenario.h"

namespace trajlab {
namespace {

std::vector<double> lengthsOf(const std::vector<double>& s) {
  std::vector<double> l;
  for (size_t k = 1; k < s.size(); ++k) l.push_back(s[k] - s[k - 1]);
  return l;
}

void expectEndsShorterByS(const Path& path, int n, double s) {
  const std::vector<double> knots = knotArcLengths(path, {KnotSpec::Mode::Segments, n, s});
  ASSERT_EQ(knots.size(), static_cast<size_t>(n + 1));
  EXPECT_EQ(knots.front(), 0.0);
  EXPECT_EQ(knots.back(), path.length());
  const std::vector<double> l = lengthsOf(knots);
  double sum = 0;
  for (double x : l) sum += x;
  EXPECT_NEAR(sum, path.length(), 1e-15 * n);
  for (int i = 1; i + 1 < n; ++i) EXPECT_NEAR(l[i], l[1], 1e-14) << "interior segment " << i;
  if (n >= 3) {
    EXPECT_NEAR(l[1] / l.front(), s, 1e-12);
    EXPECT_NEAR(l[1] / l.back(), s, 1e-12);
  }
}

TEST(Knots, EndSegmentsAreSTimesShorterOnLinesArcsAndPolylines) {
  const Path line = Path::polyline({{0.496, 0.276}, {0.496, -0.298}});
  const Path arc = Path::arc({0.4, 0}, 0.15, -kPi / 2, kPi / 2, true);
  const Path poly = Path::polyline({{0.3, 0.3}, {0.5, 0.3}, {0.5, -0.2}, {0.3, -0.25}});
  for (const Path* p : {&line, &arc, &poly})
    for (int n : {3, 4, 7, 8, 40})
      for (double s : {1.0, 2.0, 2.97, 3.0}) expectEndsShorterByS(*p, n, s);
}

TEST(Knots, PaperExampleLengths) {
  // L = 0.574 m, n = 8, s = 2.97: d = L / (6 + 2/2.97).
  const Path line = Path::polyline({{0.496, 0.276}, {0.496, -0.298}});
  const std::vector<double> l =
      lengthsOf(knotArcLengths(line, {KnotSpec::Mode::Segments, 8, 2.97}));
  const double d = 0.574 / (6 + 2 / 2.97);
  EXPECT_NEAR(l[1], d, 1e-15);
  EXPECT_NEAR(l[0], d / 2.97, 1e-15);
  EXPECT_NEAR(l[0] / 0.181, 0.160, 5e-4);  // the end segments last 0.160 s at 0.181 m/s
}

TEST(Knots, OneAndTwoSegments) {
  const Path line = Path::polyline({{0, 0}, {1, 0}});
  EXPECT_EQ(knotArcLengths(line, {KnotSpec::Mode::Segments, 1, 3}), (std::vector<double>{0, 1}));
  EXPECT_EQ(knotArcLengths(line, {KnotSpec::Mode::Segments, 2, 3}),
            (std::vector<double>{0, 0.5, 1}));
}

TEST(Knots, VerticesModeUsesThePolylinesOwnPoints) {
  const Path poly = Path::polyline({{0, 0}, {3, 0}, {3, 4}});
  EXPECT_EQ(knotArcLengths(poly, {KnotSpec::Mode::Vertices, 0, 1}), (std::vector<double>{0, 3, 7}));
  try {
    knotArcLengths(Path::arc({0, 0}, 1, 0, 1, true), {KnotSpec::Mode::Vertices, 0, 1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "knots.mode = \"vertices\" needs a polyline or compound path, the path is an arc");
  }
}

TEST(Knots, BadKnotSpecsAreRejected) {
  const Path line = Path::polyline({{0, 0}, {1, 0}});
  try {
    knotArcLengths(line, {KnotSpec::Mode::Segments, 8, 0.5});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "knots.s = 0.5 must be at least 1");
  }
  try {
    knotArcLengths(line, {KnotSpec::Mode::Segments, 0, 1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "knots.segments = 0 must be an integer from 1 to 1000000");
  }
}

TEST(Timing, SpeedDurationAndEqualModes) {
  const TimingSpec speed{TimingSpec::Mode::Speed, 0.2, 0, 0};
  EXPECT_DOUBLE_EQ(segmentDuration(0.1, 0.5, speed), 0.5);
  EXPECT_DOUBLE_EQ(segmentDuration(0.3, 0.5, speed), 1.5);
  const TimingSpec duration{TimingSpec::Mode::Duration, 0, 2.0, 0};
  const double lengths[] = {0.1, 0.3, 0.1};
  double sum = 0;
  for (double l : lengths) sum += segmentDuration(l, 0.5, duration);
  EXPECT_NEAR(sum, 2.0, 1e-15);
  EXPECT_NEAR(segmentDuration(0.3, 0.5, duration) / segmentDuration(0.1, 0.5, duration), 3.0,
              1e-14);
  const TimingSpec equal{TimingSpec::Mode::Equal, 0, 0, 0.25};
  EXPECT_EQ(segmentDuration(0.3, 0.5, equal), 0.25);
  try {
    checkTiming({TimingSpec::Mode::Speed, -1, 0, 0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "timing.speed = -1 must be positive [m/s]");
  }
}

TEST(Knots, TimesAddTheSegmentDurationsFromZero) {
  const Path line = Path::polyline({{0.4, 0.2}, {0.4, -0.2}});
  const Scara robot(paperExample().robot.params());
  const KnotSet k = buildKnots(line, {KnotSpec::Mode::Segments, 5, 2},
                               {TimingSpec::Mode::Duration, 0, 3.0, 0}, robot);
  EXPECT_EQ(k.time.front(), 0.0);
  EXPECT_NEAR(k.time.back(), 3.0, 1e-15);
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(k.segmentDuration(i), 3.0 * k.segmentLength(i) / 0.4, 1e-15) << i;
}

TEST(Knots, StreamMakesTheKnotsOneByOneAsBuildKnotsCollectsThem) {
  const Scenario s = paperExample();
  const Path path = s.path.build();
  const Scara robot(s.robot.params());
  KnotStream stream(path, s.knots, s.timing, robot);
  const KnotSet all = buildKnots(path, s.knots, s.timing, robot);
  ASSERT_EQ(stream.segments(), 8);
  for (int k = 0; k <= 8; ++k) {
    ASSERT_FALSE(stream.done());
    const Knot knot = stream.next();
    EXPECT_EQ(knot.index, k);
    EXPECT_EQ(knot.time, all.time[k]);
    EXPECT_EQ(knot.q, all.q[k]);
  }
  EXPECT_TRUE(stream.done());
  EXPECT_THROW(stream.next(), Error);
}

TEST(Knots, PaperExampleKnotSetTimesPointsAndJoints) {
  const Scenario s = paperExample();
  const Scara robot(s.robot.params());
  const Path path = s.path.build();
  const KnotSet knots = buildKnots(path, s.knots, s.timing, robot);
  ASSERT_EQ(knots.segments(), 8);
  EXPECT_NEAR(knots.duration(), 0.574 / 0.181, 1e-14);
  for (int k = 0; k <= 8; ++k) {
    EXPECT_NEAR(knots.point[k].x(), 0.496, 1e-15);
    EXPECT_NEAR((robot.forward(knots.q[k]) - knots.point[k]).norm(), 0, 1e-12);
    EXPECT_GE(knots.q[k][1], 0.0);  // elbow branch 1
  }
  // The desired motion is at the knots at knot times, and moves linearly in between.
  EXPECT_NEAR(knots.desiredArcLength(knots.time[3]), knots.arcLength[3], 1e-15);
  const double mid = 0.5 * (knots.time[3] + knots.time[4]);
  EXPECT_NEAR(knots.desiredArcLength(mid), 0.5 * (knots.arcLength[3] + knots.arcLength[4]), 1e-15);
}

TEST(Knots, PathLeavingTheReachIsRefusedWhereItLeaves) {
  const Scara robot(paperExample().robot.params());
  const Path line = Path::polyline({{0.5, 0.0}, {0.7, 0.0}});
  try {
    buildKnots(line, {KnotSpec::Mode::Segments, 2, 1}, {}, robot);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "path at s = 0.156 m of 0.2 m: leaves the reachable annulus 0.068 m ≤ r ≤ "
                 "0.656 m at point (0.656, 0) m");
  }
}

}  // namespace
}  // namespace trajlab
