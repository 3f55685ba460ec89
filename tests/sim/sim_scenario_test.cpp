// The simulation's scenario keys: robot.dynamics and servo, their defaults, round trip and range
// checks with exact messages naming the key path.

#include <gtest/gtest.h>

#include "scenario/scenario_file.h"
#include "support/error_of.h"
#include "scenario/scenario.h"

namespace trajlab {
namespace {

const char* kMinimal =
    R"({"trajlab": 1, "path": {"type": "polyline", "points": [[0.4, 0.1], [0.4, -0.1]]}})";

// A minimal scenario with `extra` (JSON members) added at the top level.
std::string minimalWith(const std::string& extra) {
  std::string text = kMinimal;
  return text.substr(0, text.size() - 1) + ", " + extra + "}";
}

TEST(SimScenario, DefaultsDescribeTheSmallScara) {
  const Scenario s = parseScenario(kMinimal, "min");
  const RobotDynamics& d = s.robot.dynamics;
  EXPECT_EQ(d.linkMass, (JointPair{4.0, 2.5}));
  EXPECT_EQ(d.linkInertia, (JointPair{0.031, 0.028}));
  EXPECT_EQ(d.payload, 1.0);
  EXPECT_EQ(d.damping, (JointPair{0.5, 0.2}));
  EXPECT_EQ(d.friction, (JointPair{1.0, 0.5}));
  EXPECT_EQ(d.rotorInertia, (JointPair{3.4e-5, 1.4e-5}));
  EXPECT_EQ(d.gearRatio, (JointPair{80, 50}));
  EXPECT_EQ(d.torqueLimit, (JointPair{150, 60}));
  EXPECT_DOUBLE_EQ(d.armature(0), 0.2176);
  EXPECT_DOUBLE_EQ(d.armature(1), 0.035);
  EXPECT_EQ(s.servo.kp, (JointPair{3000, 1000}));
  EXPECT_EQ(s.servo.kd, (JointPair{100, 30}));
  EXPECT_TRUE(s.servo.velocityFeedForward);
  EXPECT_FALSE(s.servo.accelerationFeedForward);
  EXPECT_EQ(s.servo.pulsesPerRad, 0.0);
  EXPECT_EQ(s.servo.timestep, 0.0005);
}

TEST(SimScenario, KeysAreReadAndRoundTripExactly) {
  const Scenario s = parseScenario(
      minimalWith(R"("robot": {"dynamics": {"link_mass": [3, 2], "link_inertia": [0.02, 0.01],
        "payload": 0, "damping": [0, 0.1], "friction": [0, 0], "rotor_inertia": [1e-5, 0],
        "gear_ratio": [100, 1], "torque_limit": [200, 40.5]}},
        "servo": {"kp": [5000, 2000.5], "kd": [0, 10], "velocity_feedforward": false,
        "acceleration_feedforward": true, "pulses_per_rad": 104300, "timestep": 0.00025})"),
      "mem");
  EXPECT_EQ(s.robot.dynamics.linkMass, (JointPair{3, 2}));
  EXPECT_EQ(s.robot.dynamics.gearRatio, (JointPair{100, 1}));
  EXPECT_EQ(s.robot.dynamics.torqueLimit, (JointPair{200, 40.5}));
  EXPECT_EQ(s.servo.kp, (JointPair{5000, 2000.5}));
  EXPECT_FALSE(s.servo.velocityFeedForward);
  EXPECT_TRUE(s.servo.accelerationFeedForward);
  EXPECT_EQ(s.servo.pulsesPerRad, 104300);
  EXPECT_EQ(s.servo.timestep, 0.00025);
  const std::string text = scenarioToJson(s);
  const Scenario back = parseScenario(text, "again");
  EXPECT_EQ(back, s);
  EXPECT_EQ(scenarioToJson(back), text);
  Scenario other = back;
  other.servo.kd[1] = 11;
  EXPECT_FALSE(other == s);
  other = back;
  other.robot.dynamics.payload = 0.5;
  EXPECT_FALSE(other == s);
}

TEST(SimScenario, SetReachesTheNewKeys) {
  const Scenario s = parseScenario(
      kMinimal, "min", {"robot.dynamics.payload=2.5", "servo.timestep=0.001", "servo.kp=[1,2]"});
  EXPECT_EQ(s.robot.dynamics.payload, 2.5);
  EXPECT_EQ(s.servo.timestep, 0.001);
  EXPECT_EQ(s.servo.kp, (JointPair{1, 2}));
}

struct BadCase {
  std::string json;     // top-level members added to the minimal scenario
  std::string message;  // the one problem, exactly
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.json;
}

class SimScenarioBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(SimScenarioBad, IsRefusedNamingTheKeyPath) {
  EXPECT_EQ(errorOf([] { parseScenario(minimalWith(GetParam().json), "f.json"); }),
            "f.json: " + GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    Keys, SimScenarioBad,
    ::testing::Values(
        BadCase{R"("servo": {"timestep": 0})", "servo.timestep = 0 must be positive [s]"},
        BadCase{R"("servo": {"timestep": 1e-6})",
                "servo.timestep = 1e-06 must be at least 1e-05 [s]"},
        BadCase{R"("servo": {"timestep": 0.5})", "servo.timestep = 0.5 must be at most 0.01 [s]"},
        BadCase{R"("servo": {"kp": [1, -2]})",
                "servo.kp[1] = -2 must be zero or positive [N m/rad]"},
        BadCase{R"("servo": {"kd": [1e9, 0]})",
                "servo.kd[0] = 1e+09 must be at most 1e+06 [N m s/rad]"},
        BadCase{R"("servo": {"kd": [1, 2, 3]})",
                "servo.kd = [1,2,3]: must be [j1, j2], two numbers [N m s/rad]"},
        BadCase{R"("servo": {"pulses_per_rad": -1})",
                "servo.pulses_per_rad = -1 must be zero or positive [1/rad]"},
        BadCase{R"("servo": {"velocity_feedforward": 1})",
                "servo.velocity_feedforward = 1: must be true or false"},
        BadCase{R"("servo": {"gain": 1})",
                "servo.gain: unknown key (known: acceleration_feedforward, kd, kp, pulses_per_rad, "
                "timestep, velocity_feedforward)"},
        BadCase{R"("servo": 3)", "servo = 3: must be an object"},
        BadCase{R"("robot": {"dynamics": {"link_mass": [0, 2]}})",
                "robot.dynamics.link_mass[0] = 0 must be positive [kg]"},
        BadCase{R"("robot": {"dynamics": {"link_inertia": [0.1, 2000]}})",
                "robot.dynamics.link_inertia[1] = 2000 must be at most 1000 [kg m^2]"},
        BadCase{R"("robot": {"dynamics": {"payload": -0.1}})",
                "robot.dynamics.payload = -0.1 must be zero or positive [kg]"},
        BadCase{R"("robot": {"dynamics": {"damping": [-1, 0]}})",
                "robot.dynamics.damping[0] = -1 must be zero or positive [N m s/rad]"},
        BadCase{R"("robot": {"dynamics": {"friction": [0, 1e5]}})",
                "robot.dynamics.friction[1] = 100000 must be at most 10000 [N m]"},
        BadCase{R"("robot": {"dynamics": {"rotor_inertia": [2, 0]}})",
                "robot.dynamics.rotor_inertia[0] = 2 must be at most 1 [kg m^2]"},
        BadCase{R"("robot": {"dynamics": {"gear_ratio": [0, 50]}})",
                "robot.dynamics.gear_ratio[0] = 0 must be positive [motor turns per joint turn]"},
        BadCase{R"("robot": {"dynamics": {"torque_limit": [150, 0]}})",
                "robot.dynamics.torque_limit[1] = 0 must be positive [N m]"},
        BadCase{R"("robot": {"dynamics": {"torque_limit": "big"}})",
                "robot.dynamics.torque_limit = \"big\": must be [j1, j2], two numbers [N m]"},
        BadCase{R"("robot": {"dynamics": {"mass": 1}})",
                "robot.dynamics.mass: unknown key (known: damping, friction, gear_ratio, "
                "link_inertia, link_mass, payload, rotor_inertia, torque_limit)"}));

}  // namespace
}  // namespace trajlab
