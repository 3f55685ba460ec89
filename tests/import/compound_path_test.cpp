#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "common/error.h"
#include "path/path.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab {
namespace {

constexpr double kPi = std::numbers::pi;

PathPiece line(double x, double y) {
  return {PathPiece::Kind::Line, Vec2(x, y), Vec2::Zero(), true};
}
PathPiece arc(double x, double y, double cx, double cy, bool ccw) {
  return {PathPiece::Kind::Arc, Vec2(x, y), Vec2(cx, cy), ccw};
}

// From (0, 0): a line to (1, 0), a quarter circle ccw about (1, 1) to (2, 1), a line to (2, 3).
Path lineArcLine() {
  return Path::compound(Vec2(0, 0), {line(1, 0), arc(2, 1, 1, 1, true), line(2, 3)});
}

TEST(CompoundPath, LengthVerticesAndPointsAreTheHandValues) {
  const Path path = lineArcLine();
  EXPECT_EQ(path.kind(), Path::Kind::Compound);
  EXPECT_NEAR(path.length(), 3 + kPi / 2, 1e-12);
  ASSERT_EQ(path.vertices().size(), 4u);
  EXPECT_EQ(path.vertices()[2], Vec2(2, 1));
  EXPECT_NEAR(path.vertexArcLengths()[2], 1 + kPi / 2, 1e-12);
  const double r = std::sqrt(0.5);
  EXPECT_NEAR((path.pointAt(0.5) - Vec2(0.5, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((path.pointAt(1 + kPi / 4) - Vec2(1 + r, 1 - r)).norm(), 0, 1e-12);
  EXPECT_NEAR((path.pointAt(2 + kPi / 2) - Vec2(2, 2)).norm(), 0, 1e-12);
  EXPECT_EQ(path.pointAt(1e9), Vec2(2, 3));
  EXPECT_NEAR((path.tangentAt(1 + kPi / 4) - Vec2(r, r)).norm(), 0, 1e-12);
  EXPECT_NEAR((path.tangentAt(2.5 + kPi / 2) - Vec2(0, 1)).norm(), 0, 1e-12);
}

TEST(CompoundPath, AClockwiseArcGoesTheLongWayRound) {
  // The same quarter's ends clockwise: three quarters of the circle.
  const Path path = Path::compound(Vec2(1, 0), {arc(2, 1, 1, 1, false)});
  EXPECT_NEAR(path.length(), 3 * kPi / 2, 1e-12);
  EXPECT_NEAR((path.pointAt(kPi / 2) - Vec2(0, 1)).norm(), 0, 1e-12);
  // An arc back to its start is a full turn.
  EXPECT_NEAR(Path::compound(Vec2(1, 0), {arc(1, 0, 0, 0, true)}).length(), 2 * kPi, 1e-12);
}

TEST(CompoundPath, NearestIsTheHandValue) {
  const Path path = lineArcLine();
  // Beside the first line.
  Path::Nearest n = path.nearest(Vec2(0.5, -1));
  EXPECT_NEAR(n.s, 0.5, 1e-12);
  EXPECT_NEAR(n.distance, 1, 1e-12);
  EXPECT_EQ(n.segment, 0);
  // Outside the arc: on the ray from its centre, √4.25 − 1 away.
  n = path.nearest(Vec2(3, 0.5));
  EXPECT_EQ(n.segment, 1);
  EXPECT_NEAR(n.s, 1 + kPi / 2 - std::atan2(0.5, 2), 1e-12);
  EXPECT_NEAR(n.distance, std::sqrt(4.25) - 1, 1e-12);
  // Past the end.
  n = path.nearest(Vec2(2, 4), n);
  EXPECT_EQ(n.segment, 2);
  EXPECT_NEAR(n.s, path.length(), 1e-12);
  EXPECT_NEAR(n.distance, 1, 1e-12);
}

TEST(CompoundPath, AnArcWhoseEndIsOffItsCircleIsRefused) {
  try {
    Path::compound(Vec2(0, 0), {line(0.5, 0), arc(2.5, 0, 1, 0, true)});
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "path.pieces[1] (an arc): its end is 1.5 m from the centre, its start 0.5 m: an "
                 "arc's end must lie on the circle of its start (radii within 1e-06 m or 1e-06 "
                 "of the radius)");
  }
  // Within the tolerance: accepted.
  EXPECT_NO_THROW(Path::compound(Vec2(0, 0), {arc(2 + 5e-7, 0, 1, 0, true)}));
  EXPECT_THROW(Path::compound(Vec2(0, 0), {line(0, 0)}), Error);
  EXPECT_THROW(Path::compound(Vec2(0, 0), {}), Error);
  EXPECT_THROW(Path::compound(Vec2(0, 0), {line(NAN, 0)}), Error);
}

// Random lines and arcs end to end.
Path randomPath(std::mt19937& rng, int pieces) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<PathPiece> list;
  Vec2 at(u(rng), u(rng));
  const Vec2 start = at;
  for (int i = 0; i < pieces; ++i) {
    if (rng() % 2) {
      list.push_back(line(at.x() + u(rng), at.y() + u(rng)));
    } else {
      const Vec2 center = at + 0.5 * Vec2(u(rng), u(rng));
      const double r = (at - center).norm(), a = kPi * u(rng);
      list.push_back(arc(center.x() + r * std::cos(a), center.y() + r * std::sin(a), center.x(),
                         center.y(), rng() % 2 == 0));
    }
    at = list.back().end;
  }
  return Path::compound(start, list);
}

TEST(CompoundPath, NearestIsTheMinimumOverADenseSamplingOfRandomPaths) {
  std::mt19937 rng(20240523);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 40; ++trial) {
    const Path path = randomPath(rng, 1 + trial % 7);
    const std::vector<Vec2> dense = path.sampled(20000);
    Path::Nearest previous = path.nearest(Vec2::Zero());
    for (int q = 0; q < 25; ++q) {
      const Vec2 p(u(rng), u(rng));
      const Path::Nearest n = path.nearest(p);
      double best = INFINITY;
      for (const Vec2& d : dense) best = std::min(best, (d - p).norm());
      // Never farther than the sampling's best; the sampling within its spacing of it.
      EXPECT_LE(n.distance, best + 1e-12);
      EXPECT_GE(n.distance, best - path.length() / 20000);
      EXPECT_NEAR((path.pointAt(n.s) - n.point).norm(), 0, 1e-9);
      EXPECT_NEAR((n.point - p).norm(), n.distance, 1e-12);
      const Path::Nearest again = path.nearest(p, previous);
      EXPECT_EQ(again.s, n.s);
      previous = again;
    }
  }
}

TEST(CompoundPath, TheCursorLookupIsBitForBitThePlainOne) {
  std::mt19937 rng(7);
  const Path path = randomPath(rng, 30);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  std::size_t cursor = 0;
  for (int k = 0; k <= 5000; ++k) {
    const double s = path.length() * k / 5000;
    EXPECT_EQ(path.pointAt(s, cursor), path.pointAt(s)) << s;
  }
  for (int k = 0; k < 2000; ++k) {
    const double s = path.length() * u(rng);
    EXPECT_EQ(path.pointAt(s, cursor), path.pointAt(s)) << s;
  }
}

Scenario compoundScenario() {
  Scenario s = paperExample();
  s.path = PathSpec{};
  s.path.type = PathSpec::Type::Compound;
  s.path.start = Vec2(0.4, -0.1);
  s.path.pieces = {line(0.45, -0.1), arc(0.45, 0.1, 0.45, 0, true), line(0.4, 0.1)};
  return s;
}

TEST(CompoundPath, AScenarioRoundTripsExactlyAndValidates) {
  const Scenario s = compoundScenario();
  const std::string text = scenarioToJson(s);
  const Scenario back = parseScenario(text, "mem");
  EXPECT_TRUE(back == s);
  EXPECT_EQ(scenarioToJson(back), text);
  EXPECT_TRUE(checkScenario(s).empty());
  EXPECT_NE(text.find("\"arc\": ["), std::string::npos);
}

TEST(CompoundPath, ABadPieceInAFileIsNamed) {
  std::string text = scenarioToJson(compoundScenario());
  const std::string from = "\"center\": [\n          0.45,\n          0.0\n        ],";
  text.replace(text.find(from), from.size(), "");
  try {
    parseScenario(text, "f.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.problems().at(0), "f.json: path.pieces[1].center is missing");
  }
}

}  // namespace
}  // namespace trajlab
