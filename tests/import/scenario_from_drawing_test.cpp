#include "import/scenario_from_drawing.h"

#include <gtest/gtest.h>

#include <numbers>

#include "common/error.h"
#include "common/resource_dir.h"
#include "import/gcode_reader.h"
#include "path/path.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab {
namespace {

TEST(ScenarioFromDrawing, AGcodePartWithAnArcIsACompoundPathThatValidatesAndPlans) {
  const std::string file = resourceDir() + "/examples/slot.ngc";
  const Scenario s = scenarioFromDrawing(readGcode(file, {}), {file, 0, 0});
  EXPECT_EQ(s.path.type, PathSpec::Type::Compound);
  EXPECT_EQ(s.timing.mode, TimingSpec::Mode::Speed);
  EXPECT_NEAR(s.timing.speed, 0.01, 1e-15);  // F600 mm/min
  const Path path = s.path.build();
  EXPECT_NEAR(path.length(), 0.1 + 0.05 * std::numbers::pi, 1e-12);
  EXPECT_TRUE(checkScenario(s).empty());
  EXPECT_TRUE(planningProblems(s).empty());
  EXPECT_TRUE(parseScenario(scenarioToJson(s), "mem") == s);
}

TEST(ScenarioFromDrawing, ASpeedAskedForWinsOverTheFeed) {
  const std::string file = resourceDir() + "/examples/slot.ngc";
  const Scenario s = scenarioFromDrawing(readGcode(file, {}), {file, 0, 0.05});
  EXPECT_EQ(s.timing.speed, 0.05);
}

TEST(ScenarioFromDrawing, ASubPathBeyondThoseHeldListsThem) {
  const Drawing drawing = parseGcode("G0 X400\nG1 X450\nG0 Y20\nG1 X400\n", "two.ngc", {});
  try {
    scenarioFromDrawing(drawing, {"two.ngc", 3, 0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "--path 3: two.ngc holds 2 sub-paths (choose 1 to 2):\n"
                 "1: line 2, from (0.4, 0) m, 0.05 m long, 1 piece (0 arcs)\n"
                 "2: line 4, from (0.45, 0.02) m, 0.05 m long, 1 piece (0 arcs)");
  }
  const Scenario second = scenarioFromDrawing(drawing, {"two.ngc", 2, 0});
  EXPECT_EQ(second.path.points.front(), Vec2(0.45, 0.02));
  EXPECT_EQ(second.name, "Imported from two.ngc (sub-path 2 of 2)");
}

TEST(ScenarioFromDrawing, APathBeyondTheRobotsReachIsRefusedSayingSo) {
  const Drawing drawing = parseGcode("G0 X400\nG1 X900\n", "far.ngc", {});
  try {
    scenarioFromDrawing(drawing, {"far.ngc", 0, 0});
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(e.problems().at(0).find("far.ngc, sub-path 1 (line 2): "), std::string::npos);
    EXPECT_NE(e.problems().at(0).find("leaves the reachable annulus"), std::string::npos)
        << e.problems().at(0);
  }
}

}  // namespace
}  // namespace trajlab
