#include "scenario/sim_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "common/limits.h"
#include "scenario/scenario.h"

namespace trajlab {

namespace {

// Records the problem of one value against its range: zero or positive up to a bound, or
// positive from a least value up to one.
class RangeCheck {
 public:
  explicit RangeCheck(std::vector<std::string>& problems) : problems_(problems) {}

  void nonNegative(const std::string& key, double value, double most, const char* unit) {
    if (!(value >= 0) || !std::isfinite(value))
      return add(key, value, "must be zero or positive", unit);
    atMost(key, value, most, unit);
  }
  // One value per joint [j1, j2]: zero allowed, or positive and at least `least`.
  void pair(const std::string& key, const JointPair& values, double least, double most,
            const char* unit, bool zeroAllowed) {
    for (int j = 0; j < 2; ++j) {
      const std::string at = key + "[" + std::to_string(j) + "]";
      zeroAllowed ? nonNegative(at, values[j], most, unit)
                  : within(at, values[j], least, most, unit);
    }
  }
  void within(const std::string& key, double value, double least, double most, const char* unit) {
    if (!(value > 0) || !std::isfinite(value)) return add(key, value, "must be positive", unit);
    if (value < least)
      return add(key, fmtBeside(value, least), "must be at least " + fmtBeside(least, value), unit);
    atMost(key, value, most, unit);
  }

 private:
  void atMost(const std::string& key, double value, double most, const char* unit) {
    if (!(value <= most))
      add(key, fmtBeside(value, most), "must be at most " + fmtBeside(most, value), unit);
  }
  void add(const std::string& key, double value, const std::string& rule, const char* unit) {
    add(key, fmt(value), rule, unit);
  }
  void add(const std::string& key, const std::string& value, const std::string& rule,
           const char* unit) {
    problems_.push_back(key + " = " + value + " " + rule + " [" + unit + "]");
  }
  std::vector<std::string>& problems_;
};

}  // namespace

std::vector<std::string> rateLimitProblems(const RateLimits& limitsDeg) {
  std::vector<std::string> problems;
  RangeCheck check(problems);
  for (RateKind kind : kRateKindList) {
    const auto& limit = limitsDeg[static_cast<int>(kind)];
    if (limit)
      check.pair(std::string("robot.limits.") + rateLimitKey(kind), *limit, 0,
                 std::numeric_limits<double>::max(), rateUnitDeg(kind), false);
  }
  return problems;
}

std::vector<std::string> dynamicsProblems(const RobotDynamics& d) {
  std::vector<std::string> problems;
  RangeCheck check(problems);
  const std::string at = "robot.dynamics.";
  check.pair(at + "link_mass", d.linkMass, limits::kMinLinkMass, limits::kMaxMass, "kg", false);
  check.pair(at + "link_inertia", d.linkInertia, limits::kMinLinkInertia, limits::kMaxInertia,
             "kg m^2", false);
  check.nonNegative(at + "payload", d.payload, limits::kMaxMass, "kg");
  check.pair(at + "damping", d.damping, 0, limits::kMaxJointDamping, "N m s/rad", true);
  check.pair(at + "friction", d.friction, 0, limits::kMaxJointFriction, "N m", true);
  check.pair(at + "rotor_inertia", d.rotorInertia, 0, limits::kMaxRotorInertia, "kg m^2", true);
  check.pair(at + "gear_ratio", d.gearRatio, 0, limits::kMaxGearRatio, "motor turns per joint turn",
             false);
  check.pair(at + "torque_limit", d.torqueLimit, 0, limits::kMaxTorque, "N m", false);
  return problems;
}

std::vector<std::string> servoProblems(const ServoSettings& s) {
  std::vector<std::string> problems;
  RangeCheck check(problems);
  check.pair("servo.kp", s.kp, 0, limits::kMaxPositionGain, "N m/rad", true);
  check.pair("servo.kd", s.kd, 0, limits::kMaxVelocityGain, "N m s/rad", true);
  check.nonNegative("servo.pulses_per_rad", s.pulsesPerRad, limits::kMaxPulsesPerRad, "1/rad");
  check.within("servo.timestep", s.timestep, limits::kMinTimestep, limits::kMaxTimestep, "s");
  return problems;
}

double simulationTimestep(const Scenario& scenario) {
  const double period = scenario.servoPeriod;
  const double perPeriod = std::max(1.0, std::round(period / scenario.servo.timestep));
  return period / perPeriod;
}

void checkSimulationSteps(double duration, const Scenario& scenario) {
  const double h = simulationTimestep(scenario);
  if (!(duration / h <= limits::kMaxSimulationSteps))
    throw Error("simulating " + fmt(duration) + " s at a " + fmt(h) + " s timestep takes " +
                countText(std::ceil(duration / h)) + " MuJoCo steps; TrajLab simulates at most " +
                countText(limits::kMaxSimulationSteps) + " (raise servo.timestep)");
}

}  // namespace trajlab
