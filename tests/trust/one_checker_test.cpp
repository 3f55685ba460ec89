// validate ≡ plan ≡ simulate (issue 19): validate said ok, then plan, simulate or the window
// refused. Each class: validate's problem is the message plan and simulate exit with, word for
// word, and `--set` means the same whether the file holds the block it reaches into or not (as
// the window and a sweep, which load the scenario as saved, see it). Tests are named after what
// broke.

#include <gtest/gtest.h>

#include <filesystem>

#include "pipeline/plan_result.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "support/test_folder.h"
#include "tune/swept_key.h"
#include "joint_path/joint_path.h"
#include "scenario/scenario.h"

namespace trajlab {
namespace {

// What validate, plan and simulate say on the paper example with `sets`: each refuses with the
// one message `expected` (validate adds its count).
void everyProgramRefuses(const std::vector<std::string>& sets, const std::string& expected) {
  const TestFolder dir;
  const auto run = [&](std::vector<std::string> argv) {
    for (const std::string& set : sets) argv.insert(argv.end(), {"--set", set});
    return runCli(argv);
  };
  const CliResult validate = run({"validate", kPaper});
  EXPECT_EQ(validate.code, 1);
  EXPECT_EQ(validate.err, expected + "\n1 problem found\n");
  for (const CliResult& r :
       {run({"plan", kPaper, "--out", dir.file("plan.csv")}), run({"simulate", kPaper})}) {
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, expected + "\n");
  }
}

TEST(OneChecker, TinyAlphaPassedValidateAndFailedPlan) {
  everyProgramRefuses({"planner.method=lspb+cubic", "planner.alpha=1e-9"},
                      kPaper + ": planner.alpha = 1e-09 is too small for the first segment: "
                               "blends of at most tf/2 = 0.0800018 s need at least 10.8503 "
                               "[rad/s^2]");
}

TEST(OneChecker, BlendRatioNear5e324FailedPlanNamingNoKey) {
  everyProgramRefuses({"planner.method=lspb", "planner.blend_ratio=5e-324"},
                      kPaper + ": planner.blend_ratio = 5e-324 makes the blends of knot "
                               "segment 1 (P0 to P1) last 0 s, less than the 1e-06 s TrajLab "
                               "plans (a larger blend ratio or longer segments)");
}

TEST(OneChecker, LinkMassBelowMujocosMinimumGaveItsRawMessage) {
  everyProgramRefuses({"robot.dynamics.link_mass.0=1e-16"},
                      kPaper + ": robot.dynamics.link_mass[0] = 1e-16 must be at least 1e-09 [kg]");
  everyProgramRefuses({"robot.dynamics.link_inertia.1=1e-15"},
                      kPaper + ": robot.dynamics.link_inertia[1] = 1e-15 must be at least 1e-09 "
                               "[kg m^2]");
}

TEST(OneChecker, ViewValuesOnlyTheWindowRefused) {
  everyProgramRefuses({"view.error_gain=0"},
                      kPaper + ": view.error_gain = 0 must be a number in [1, 100]");
}

TEST(OneChecker, KeysOfAnInactiveModeWereNotRangeChecked) {
  everyProgramRefuses({"knots.tolerance_cm=-5"},
                      kPaper + ": knots.tolerance_cm = -5 must be positive [cm]");
  everyProgramRefuses({"timing.segment_time=1e300"},
                      kPaper + ": timing.segment_time = 1e+300 must be at most 10000 [s]");
}

TEST(OneChecker, ASimulationTooLongToRunPassedValidate) {
  everyProgramRefuses({"timing.speed=0.002", "servo.timestep=1e-5"},
                      kPaper + ": simulating 287 s at a 1e-05 s timestep takes 28700001 MuJoCo "
                               "steps; TrajLab simulates at most 20000000 (raise servo.timestep)");
}

TEST(OneChecker, SetIntoAMissingDynamicsBlockWasRefusedByTheCliAlone) {
  // The paper example's file has no dynamics block; the window and a sweep load the scenario as
  // saved, with every block: the same --set means the same in both.
  const Scenario fromFile = loadScenario(kPaper, {"robot.dynamics.link_mass.0=1"});
  const Scenario fromSaved = parseScenario(scenarioToJson(loadScenario(kPaper)), "saved",
                                           {"robot.dynamics.link_mass.0=1"});
  EXPECT_EQ(fromFile.robot.dynamics.linkMass, (JointPair{1, RobotDynamics{}.linkMass[1]}));
  EXPECT_TRUE(fromFile == fromSaved);
  EXPECT_EQ(runCli({"validate", kPaper, "--set", "robot.joint_limits_deg.1.0=-90"}).code, 0);
  EXPECT_EQ(loadScenario(kPaper, {"servo.kp.1=5"}).servo.kp, (JointPair{3000, 5}));
  // A sweep of the key takes it as --set does.
  const SweptKey key(loadScenario(kPaper), kPaper, "robot.dynamics.link_mass.0", 1);
  EXPECT_TRUE(key.scenarioAt(1) == fromFile);
}

TEST(OneChecker, ValidateOkMeansEveryProgramPlansIt) {
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{}, {"planner.method=lspb+cubic", "planner.alpha=500"},
        {"planner.method=lspb", "planner.blend_ratio=0.001"},
        {"robot.dynamics.link_mass.0=1e-9", "robot.dynamics.link_inertia.0=1e-9"}}) {
    std::vector<std::string> argv = {"validate", kPaper};
    for (const std::string& set : sets) argv.insert(argv.end(), {"--set", set});
    ASSERT_EQ(runCli(argv).code, 0) << runCli(argv).err;
    argv[0] = "simulate";
    const CliResult simulate = runCli(argv);
    EXPECT_EQ(simulate.code, 0) << simulate.err;
  }
}

}  // namespace
}  // namespace trajlab
