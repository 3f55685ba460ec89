#include "import/csv_points_reader.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/resource_dir.h"
#include "import/scenario_from_drawing.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "support/error_of.h"

namespace trajlab {
namespace {

std::string refusal(const std::string& text) {
  return errorOf([&] { parseCsvPoints(text, "p.csv", {}); });
}

TEST(CsvPointsReader, AHeaderNamesTheUnitsAndTheTimes) {
  const Drawing drawing = readCsvPoints(resourceDir() + "/examples/taught-points.csv", {});
  ASSERT_EQ(drawing.paths.size(), 1u);
  const SubPath& path = drawing.paths[0];
  EXPECT_EQ(path.where, "line 3");
  EXPECT_EQ(path.start, Vec2(0.4, -0.05));
  ASSERT_EQ(path.pieces.size(), 3u);
  EXPECT_EQ(path.pieces[2].end, Vec2(0.4, 0.05));
  EXPECT_EQ(path.times, (std::vector<double>{0, 0.5, 1.5, 2}));
  EXPECT_NEAR(subPathLength(path), 0.2, 1e-15);
}

TEST(CsvPointsReader, WithoutAHeaderTheUnitsAreMetres) {
  const Drawing drawing = parseCsvPoints("0.4, 0\n0.45, 0.01\n", "p.csv", {});
  EXPECT_EQ(drawing.paths[0].pieces[0].end, Vec2(0.45, 0.01));
  EXPECT_TRUE(drawing.paths[0].times.empty());
}

TEST(CsvPointsReader, TaughtPointsPlanWithKnotsAtTheirTimes) {
  const Drawing drawing = readCsvPoints(resourceDir() + "/examples/taught-points.csv", {});
  const Scenario scenario = scenarioFromDrawing(drawing, {"taught-points.csv", 0, 0});
  EXPECT_EQ(scenario.path.type, PathSpec::Type::Polyline);
  EXPECT_EQ(scenario.knots.mode, KnotSpec::Mode::Vertices);
  EXPECT_EQ(scenario.timing.mode, TimingSpec::Mode::Taught);
  const PreparedScenario prepared = prepare(scenario);
  EXPECT_EQ(prepared.knots.time, (std::vector<double>{0, 0.5, 1.5, 2}));
  EXPECT_EQ(prepared.knots.point[2], Vec2(0.45, 0.05));
  const PlanResult plan = planMethod(prepared);
  EXPECT_FALSE(plan.samples.empty());
}

TEST(CsvPointsReader, EachMalformedRowIsRefusedWithItsLineValueAndRule) {
  EXPECT_EQ(refusal("x,y\n0.4,nan\n"), "p.csv:2: y = nan must be a finite number");
  EXPECT_EQ(refusal("0.4,1e400\n"), "p.csv:1: y = 1e400 must be a finite number");
  EXPECT_EQ(refusal("0.4,0,0\n0.5,0,0\n"),
            "p.csv:2: t = 0 s must be later than the row before's 0 s: taught times increase");
  EXPECT_EQ(refusal("0.4,0\n0.4,0\n"),
            "p.csv:2: (0.4, 0) repeats the point before it: each step must have length");
  EXPECT_EQ(refusal("x_ft,y\n"),
            "p.csv:1: header \"x_ft,y\": the columns are x, y and optionally t, each with an "
            "optional unit (x_m, x_cm, x_mm, x_in; y likewise; t_s, t_ms)");
  EXPECT_EQ(refusal("0.4\n"), "p.csv:1: 1 columns: a row is x,y or x,y,t");
  EXPECT_EQ(refusal("0.4,0\n"), "p.csv: 1 point(s): a path needs at least 2");
}

TEST(CsvPointsReader, TaughtTimesOfTheWrongCountAreRefusedByTheScenarioCheck) {
  Drawing drawing = parseCsvPoints("0.4,0,0\n0.45,0,1\n", "p.csv", {});
  drawing.paths[0].times.push_back(2);
  try {
    scenarioFromDrawing(drawing, {"p.csv", 0, 0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "p.csv, sub-path 1 (line 1): timing.times has 3 times and the path 2 vertices: a "
                 "taught trajectory gives each vertex one time");
  }
}

}  // namespace
}  // namespace trajlab
