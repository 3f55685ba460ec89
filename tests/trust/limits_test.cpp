// Limits that did not bound the work (issue 19): a --set key path deeper than a file may nest,
// many keys in one object, a sweep of a thousand values at a million knots, a blend ratio that
// makes blends of no length; and the messages and --set values around them. Tests are named
// after what broke.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/message_text.h"
#include "path/path.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "tune/optimize.h"
#include "tune/sweep.h"

namespace trajlab {
namespace {

// "view.a.a…" with `parts` parts in all.
std::string deepKey(int parts) {
  std::string key = "view";
  for (int i = 1; i < parts; ++i) key += ".a";
  return key;
}

// --- --set key paths obey the nesting limit ---

TEST(Limits, KeyPathOf40PartsWasAcceptedBeyondTheFilesNestingLimit) {
  const std::string setting = deepKey(40) + "=1";
  const CliResult r = runCli({"validate", kPaper, "--set", setting});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "--set " + printable(setting) +
                ": nested deeper than 32 levels (a key path of 40 parts)\n1 problem found\n");
  // The path and the value together: 30 parts and a value 3 deep are 33 levels.
  const std::string nested = deepKey(30) + "=[[[1]]]";
  EXPECT_EQ(runCli({"validate", kPaper, "--set", nested}).err,
            "--set " + printable(nested) +
                ": nested deeper than 32 levels (a key path of 30 parts and a value nested 3 "
                "deep)\n1 problem found\n");
  // 32 levels are what a file may hold: the window's view keeps unknown keys.
  EXPECT_EQ(runCli({"validate", kPaper, "--set", deepKey(31) + "=1"}).code, 0);
}

TEST(Limits, KeyPathOf60000PartsCrashedTheJsonWriter) {
  for (const char* command : {"validate", "compare", "plan"}) {
    const CliResult r = runCli({command, kPaper, "--set", deepKey(60000) + "=1"});
    EXPECT_EQ(r.code, 1) << command;
    EXPECT_NE(r.err.find(": nested deeper than 32 levels (a key path of 60000 parts)"),
              std::string::npos)
        << r.err;
    EXPECT_LT(r.err.size(), 200u);  // the key is never printed whole
  }
}

// --- many keys in one object ---

// 400 000 keys under the view: the window's view state skips unknown keys, so this scenario is
// fine; it only has to be read in time linear in its size (it took minutes: every key was looked
// up among the keys before it).
TEST(Limits, ManyKeysInOneObjectTookQuadraticTime) {
  std::string view;
  for (int i = 0; i < 400000; ++i) view += (i ? ",\"k" : "\"k") + std::to_string(i) + "\":0";
  std::string text = scenarioToJson(paperExample());
  text.insert(text.rfind('}'), ",\"view\":{" + view + "}");
  const Scenario s = parseScenario(text, "many.json");
  EXPECT_EQ(s.viewJson.size(), view.size() + 2);
  // The keys stay in file order, saving writes them back, and a key twice is still found.
  EXPECT_EQ(s.viewJson.substr(0, 15), R"({"k0":0,"k1":0,)");
  EXPECT_TRUE(parseScenario(scenarioToJson(s), "saved.json") == s);
  text.insert(text.rfind('}') - 1, ",\"k7\":1");
  try {
    parseScenario(text, "twice.json");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.problems(),
              std::vector<std::string>{"twice.json: view.k7: the key appears twice in one object"});
  }
}

TEST(Limits, NumbersBeyondRangeAreNamedInsideArraysAndNestedObjects) {
  const auto errorOf = [](const std::string& text) {
    try {
      parseScenario(text, "f.json");
    } catch (const ScenarioError& e) {
      return e.problems().front();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(errorOf(R"({"trajlab": 1, "path": {"points": [[0.4, 0.1], [0.5, 1e400]]}})"),
            "f.json: path.points[1][1] = 1e400: the number is beyond the range of a double "
            "(±1.8e308)");
  EXPECT_EQ(errorOf(R"({"trajlab": 1, "robot": {"dynamics": {"link_mass": [1, -1e999]}}})"),
            "f.json: robot.dynamics.link_mass[1] = -1e999: the number is beyond the range of a "
            "double (±1.8e308)");
}

// --- the work of a sweep and an optimisation ---

TEST(Limits, SweepOfAThousandValuesAtAMillionKnotsRanForFiftyMinutes) {
  const CliResult r = runCli({"sweep", kPaper, "--param", "knots.s", "--from", "1", "--to", "5",
                              "--steps", "1001", "--set", "knots.segments=1000000"});
  EXPECT_EQ(r.code, 1);
  // Every method (the sweep's default) × (1000001 knots + 3173 samples) per value.
  const long methods = static_cast<long>(allMethods().size());
  const long perValue = methods * (1000001 + 3173);
  char total[32];
  std::snprintf(total, sizeof total, "%g", 1001.0 * static_cast<double>(perValue));
  EXPECT_EQ(r.err, "sweep of knots.s from 1 to 5: 1001 values × " + std::to_string(perValue) +
                       " knots and samples at knots.s = 1 (" + std::to_string(methods) +
                       " methods × (1000001 knots + 3173 samples)) is about " + total +
                       ", more than the 1e+08 knots and servo samples TrajLab plans in one sweep "
                       "or optimisation (fewer values or methods, or a narrower range)\n");
}

TEST(Limits, OptimizeAtAMillionKnotsWasUnbounded) {
  const CliResult r =
      runCli({"optimize", kPaper, "--param", "knots.segments", "--from", "100", "--to", "1000000",
              "--method", "linear", "--set", "servo_period=1e-6"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "optimize knots.segments from 100 to 1e+06 for method 'linear': 81 values × 4171273 "
            "knots and "
            "samples at knots.segments = 1000000 (1 method × (1000001 knots + 3171272 samples)) "
            "is about 3.37873e+08, more than the 1e+08 knots and servo samples TrajLab plans in "
            "one sweep or optimisation (fewer values or methods, or a narrower range)\n");
}

// A key whose costliest values lie between its ends (an arc's end angle, taken modulo a turn):
// the estimate from the ends lets the sweep start, and the value that would take it past the
// limit is refused in its rows, not planned.
TEST(Limits, SweepCostlierBetweenItsEndsStopsAtTheLimit) {
  Scenario base = paperExample();
  base.path.type = PathSpec::Type::Arc;
  base.path.center = Vec2(0.4, 0);
  base.path.radius = 0.1;
  base.path.startDeg = 0;
  base.planner.method = Method::Linear;
  SweepSpec spec{"path.end_deg", 10, 370, 3, {Method::Linear}};
  spec.maxWork = 1000;  // the ends plan about 100 knots and samples each, the middle 1 843
  const SweepResult result = sweep(base, "arc.json", spec);
  const auto& rows = result.methods.front().rows;
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_FALSE(rows[0].contains("error")) << rows[0];
  EXPECT_EQ(rows[1]["error"],
            "path.end_deg = 190: sweep of path.end_deg from 10 to 370 would plan more than the "
            "1000 knots and servo samples TrajLab plans in one sweep or optimisation (107 planned "
            "before this value, 1843 at it)");
  EXPECT_FALSE(rows[2].contains("error")) << rows[2];
}

// --- LSPB blends of no length ---

TEST(Limits, DenormalBlendRatioReadUninitialisedMemory) {
  for (const char* ratio : {"1e-310", "5e-324"}) {
    const std::string set = std::string("planner.blend_ratio=") + ratio;
    const CliResult v = runCli({"validate", kPaper, "--set", "planner.method=lspb", "--set", set});
    EXPECT_EQ(v.code, 1) << ratio;
    EXPECT_EQ(v.err.substr(0, v.err.find(" last ")),
              kPaper + ": planner.blend_ratio = " + ratio +
                  " makes the blends of knot segment 1 (P0 to P1)")
        << v.err;
    // compare's row says the same, the same way every time.
    const CliResult c = runCli({"compare", kPaper, "--json", "--methods", "lspb", "--set", set});
    ASSERT_EQ(c.code, 0) << c.err;
    const std::string error = nlohmann::json::parse(c.out)["methods"][0]["error"];
    EXPECT_EQ(kPaper + ": " + error + "\n1 problem found\n", v.err);
  }
}

TEST(Limits, NearestPointOfANaNToolPointWasLeftUninitialised) {
  const Path path = Path::polyline({Vec2(0.4, 0.1), Vec2(0.5, 0.1), Vec2(0.5, 0.2)});
  Path::Nearest previous;
  previous.segment = 1;
  for (const Path::Nearest& near :
       {path.nearest(Vec2(NAN, NAN)), path.nearest(Vec2(NAN, NAN), previous)}) {
    EXPECT_TRUE(std::isnan(near.distance));
    EXPECT_TRUE(std::isnan(near.point.x()));
  }
}

// --- messages and --set values ---

TEST(Limits, MessagesRoundedTheValueUntilItSeemedToMeetTheRule) {
  EXPECT_EQ(fmtBeside(0.010000000000000002, 0.01), "0.010000000000000002");
  EXPECT_EQ(fmtBeside(0.01, 0.010000000000000002), "0.01");
  EXPECT_EQ(fmtBeside(0.30000000000000004, 0.3), "0.30000000000000004");
  EXPECT_EQ(fmtBeside(0.3, 0.30000000000000004), "0.3");
  EXPECT_EQ(fmtBeside(1.0000001, 1), "1.0000001");
  EXPECT_EQ(fmtBeside(0.5, 1e6), "0.5");  // six digits when they do
  const CliResult r = runCli({"validate", kPaper, "--set", "servo.timestep=0.010000000000000002"});
  EXPECT_EQ(r.err, kPaper +
                       ": servo.timestep = 0.010000000000000002 must be at most 0.01 [s]\n"
                       "1 problem found\n");
  EXPECT_EQ(runCli({"validate", kPaper, "--set", "knots.s=0.99999999"}).err,
            kPaper + ": knots.s = 0.99999999 must be at least 1\n1 problem found\n");
  EXPECT_EQ(
      runCli({"validate", kPaper, "--set", "planner.blend_ratio=0.5000000001"}).err,
      kPaper + ": planner.blend_ratio = 0.5000000001 is out of range (0, 0.5]\n1 problem found\n");
}

TEST(Limits, SetValueThatIsNotJsonSilentlyBecameAString) {
  const CliResult r = runCli({"validate", kPaper, "--set", "robot.l1=0.3.5"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "--set robot.l1=0.3.5: the value is not JSON (a number, true, false, null, [ … ], "
            "{ … } or \"text\" in quotes; bare text is a string only for knots.error, knots.mode, "
            "name, path.type, planner.method, timing.mode)\n1 problem found\n");
  EXPECT_EQ(runCli({"validate", kPaper, "--set", "view.note=hello"}).code, 1);
  // The keys that hold text take it bare, as before.
  const Scenario s = loadScenario(kPaper, {"planner.method=lspb+cubic", "name=my run",
                                           "knots.mode=vertices", "timing.mode=duration"});
  EXPECT_EQ(s.planner.method, Method::LspbCubic);
  EXPECT_EQ(s.name, "my run");
  EXPECT_EQ(s.knots.mode, KnotSpec::Mode::Vertices);
  EXPECT_EQ(s.timing.mode, TimingSpec::Mode::Duration);
  EXPECT_EQ(loadScenario(kPaper, {"name=\"quoted\""}).name, "quoted");
}

}  // namespace
}  // namespace trajlab
