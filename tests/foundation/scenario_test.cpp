// Scenario files: exact round trip, defaults, --set overrides, and a table of bad inputs, each
// rejected with its exact message.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/file_io.h"
#include "common/resource_dir.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;

std::string resource(const std::string& name) {
  return resourceDir() + "/scenarios/" + name;
}

fs::path tempDir() {
  const fs::path dir =
      fs::temp_directory_path() /
      ("trajlab-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Scenario, PaperExampleFileEqualsTheBuiltInExample) {
  EXPECT_EQ(loadScenario(resource("paper-fig6.json")), paperExample());
}

TEST(Scenario, EveryShippedScenarioLoadsAndRoundTripsExactly) {
  for (const auto& entry : fs::directory_iterator(resourceDir() + "/scenarios")) {
    const Scenario a = loadScenario(entry.path().string());
    const std::string text = scenarioToJson(a);
    const Scenario b = parseScenario(text, "again");
    EXPECT_EQ(a, b) << entry.path();
    EXPECT_EQ(scenarioToJson(b), text) << entry.path();
  }
}

TEST(Scenario, RateLimitsRoundTripAndAbsentOnesStayAbsent) {
  const std::string plain = scenarioToJson(paperExample());
  EXPECT_EQ(plain.find("\"limits\""), std::string::npos);
  Scenario s = paperExample();
  s.robot.rateLimitsDeg[0] = std::array<double, 2>{1.0 / 3.0, 90};
  s.robot.rateLimitsDeg[2] = std::array<double, 2>{5000, 1e-300};
  const std::string text = scenarioToJson(s);
  EXPECT_NE(text.find("\"velocity_deg_s\""), std::string::npos);
  EXPECT_EQ(text.find("\"acceleration_deg_s2\""), std::string::npos);
  const Scenario back = parseScenario(text, "mem");
  EXPECT_EQ(back, s);
  EXPECT_FALSE(back.robot.rateLimitsDeg[1]);
  EXPECT_EQ(scenarioToJson(back), text);
  EXPECT_EQ(loadScenario(resource("paper-fig6.json"), {"robot.limits.jerk_deg_s3=[5000,1e-300]"})
                .robot.rateLimitsDeg[2],
            s.robot.rateLimitsDeg[2]);
}

TEST(Scenario, AwkwardDoublesAndViewStateRoundTripBitForBit) {
  Scenario s = paperExample();
  s.knots.s = 0.1 + 0.2 + 2.0;  // 2.3000000000000003
  s.timing.speed = 1.0 / 3.0;
  s.path.points[0] = {std::nextafter(0.496, 1.0), -0.0};
  s.planner.alpha = 12.345678901234567;
  s.viewJson = R"({"zoom":2.5,"methods":["lspb","cubic"]})";
  const Scenario back = parseScenario(scenarioToJson(s), "mem");
  EXPECT_EQ(back, s);
  EXPECT_EQ(back.knots.s, 0.1 + 0.2 + 2.0);
}

TEST(Scenario, MissingOptionalKeysTakeDefaults) {
  const Scenario s = parseScenario(
      R"({"trajlab": 1, "path": {"type": "polyline", "points": [[0.4, 0.1], [0.4, -0.1]]}})",
      "min");
  EXPECT_EQ(s.name, "untitled");
  EXPECT_EQ(s.robot.l1, 0.294);
  EXPECT_EQ(s.knots.segments, 8);
  EXPECT_EQ(s.knots.s, 1.0);
  EXPECT_EQ(s.timing.mode, TimingSpec::Mode::Speed);
  EXPECT_EQ(s.planner.method, Method::LinearOverlapped);
  EXPECT_EQ(s.planner.blendRatio, 0.25);
  EXPECT_FALSE(s.planner.alpha.has_value());
  EXPECT_EQ(s.servoPeriod, 0.001);
}

TEST(Scenario, SetOverridesAnyValue) {
  const Scenario s = loadScenario(resource("paper-fig6.json"),
                                  {"knots.s=3", "planner.method=\"cubic\"", "planner.alpha=5",
                                   "path.points.1.1=-0.2", "name=renamed"});
  EXPECT_EQ(s.knots.s, 3.0);
  EXPECT_EQ(s.planner.method, Method::Cubic);
  EXPECT_EQ(s.planner.alpha, 5.0);
  EXPECT_EQ(s.path.points[1].y(), -0.2);
  EXPECT_EQ(s.name, "renamed");
  try {
    loadScenario(resource("paper-fig6.json"), {"knots.s"});
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "--set knots.s: expected key.path=value");
  }
}

struct BadCase {
  const char* what;
  std::string override;  // applied to the paper example's file
  std::string message;   // the exact first problem, after "FILE: "
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.what;
}

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, IsRejectedWithItsMessageAndNothingIsWritten) {
  const fs::path dir = tempDir();
  const fs::path out = dir / "out.json";
  const std::string file = resource("paper-fig6.json");
  try {
    const Scenario s = loadScenario(file, {GetParam().override});
    saveScenario(out.string(), s);
    FAIL() << "accepted: " << GetParam().what;
  } catch (const ScenarioError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems().front(), file + ": " + GetParam().message);
  }
  EXPECT_FALSE(fs::exists(out));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadScenario,
    ::testing::Values(
        BadCase{"s below 1", "knots.s=0.5", "knots.s = 0.5 must be at least 1"},
        BadCase{"s not a number", "knots.s=\"big\"", "knots.s = \"big\": must be a number"},
        BadCase{"segments not an integer", "knots.segments=2.5",
                "knots.segments = 2.5: must be an integer"},
        BadCase{"zero segments", "knots.segments=0",
                "knots.segments = 0 must be an integer from 1 to 1000000"},
        BadCase{"typo key", "knots.ss=2",
                "knots.ss: unknown key (known: error, mode, s, segments, tolerance_cm)"},
        BadCase{"typo top key", "servo_periode=0.001",
                "servo_periode: unknown key (known: knots, name, path, planner, robot, servo, "
                "servo_period, timing, trajlab, view)"},
        BadCase{"bad mode", "knots.mode=\"every\"",
                "knots.mode = \"every\": must be one of \"segments\", \"vertices\", \"deviation\""},
        BadCase{"negative l1", "robot.l1=-0.3",
                "robot.l1 = -0.3 must be positive and at most 10 [m]"},
        BadCase{"elbow 0", "robot.elbow=0", "robot.elbow = 0 must be 1 or -1"},
        BadCase{"bad limits", "robot.joint_limits_deg=[1,2]",
                "robot.joint_limits_deg = [1,2]: must be [[lo, hi], [lo, hi]] in degrees for θ1 "
                "and θ2"},
        BadCase{"rate limit not a pair", "robot.limits.velocity_deg_s=[1]",
                "robot.limits.velocity_deg_s = [1]: must be [j1, j2], two numbers [deg/s]"},
        BadCase{"zero acceleration limit", "robot.limits.acceleration_deg_s2=[100,0]",
                "robot.limits.acceleration_deg_s2[1] = 0 must be positive [deg/s^2]"},
        BadCase{"negative jerk limit", "robot.limits.jerk_deg_s3=[-1,5]",
                "robot.limits.jerk_deg_s3[0] = -1 must be positive [deg/s^3]"},
        BadCase{"unknown rate limit", "robot.limits.speed=1",
                "robot.limits.speed: unknown key (known: acceleration_deg_s2, jerk_deg_s3, "
                "velocity_deg_s)"},
        BadCase{"rate limits not an object", "robot.limits=3",
                "robot.limits = 3: must be an object"},
        BadCase{
            "unreachable point", "path.points.1=[0.496,-0.44]",
            "path at s = 0.705325 m of 0.716 m: leaves the reachable annulus 0.068 m ≤ r ≤ 0.656 m "
            "at point (0.496, -0.429325) m"},
        BadCase{"one point", "path.points=[[0.4,0.1]]",
                "path.points has 1 point(s): a polyline needs at least 2"},
        BadCase{"bad point", "path.points.0=[0.4]",
                "path.points[0] = [0.4]: must be a point [x, y] of two numbers [m]"},
        BadCase{"bad path type", "path.type=\"spline\"",
                "path.type = \"spline\": must be one of \"polyline\", \"arc\", \"freehand\", "
                "\"compound\""},
        BadCase{"arc key on a polyline", "path.radius=0.1",
                "path.radius: unknown key (known: points, type)"},
        BadCase{"zero speed", "timing.speed=0", "timing.speed = 0 must be positive [m/s]"},
        BadCase{"bad servo period", "servo_period=-0.001",
                "servo_period = -0.001 must be positive [s]"},
        BadCase{"unknown method", "planner.method=\"spline\"",
                "planner.method: unknown planner method 'spline' (known: " + methodIdList() + ")"},
        BadCase{"format version", "trajlab=2", "trajlab = 2: this TrajLab reads format version 1"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name = info.param.what;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(Scenario, ValidateReportsEveryProblemNotJustTheFirst) {
  try {
    loadScenario(resource("paper-fig6.json"), {"knots.s=\"x\"", "robot.l2=\"y\"", "name=3"});
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.problems().size(), 3u);
  }
}

TEST(Scenario, InvalidJsonNamesTheFile) {
  try {
    parseScenario("{\"trajlab\": 1,", "broken.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("broken.json: not valid JSON: ", 0), 0u) << e.what();
  }
}

TEST(Scenario, SaveIsAtomicAndAFailedSaveKeepsTheOldFile) {
  const fs::path dir = tempDir();
  const fs::path file = dir / "s.json";
  saveScenario(file.string(), paperExample());
  const std::string before = readFile(file.string());
  EXPECT_EQ(loadScenario(file.string()), paperExample());
  // A folder that does not exist cannot be written: the error names the file, nothing is left.
  const std::string bad = (dir / "missing" / "s.json").string();
  try {
    saveScenario(bad, paperExample());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + bad + ": No such file or directory");
  }
  EXPECT_EQ(readFile(file.string()), before);
  int files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1) << "no temporary file may be left behind";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace trajlab
