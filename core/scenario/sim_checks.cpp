#include "scenario/sim_checks.h"

#include <cmath>

#include "common/error.h"
#include "common/limits.h"

namespace trajlab {

namespace {

// Records the problem of one value against [lo, hi] (lo = 0: zero allowed; positive: lo excluded).
class RangeCheck {
 public:
  explicit RangeCheck(std::vector<std::string>& problems) : problems_(problems) {}

  void positive(const std::string& key, double value, double most, const char* unit) {
    if (!(value > 0) || !std::isfinite(value)) return add(key, value, "must be positive", unit);
    atMost(key, value, most, unit);
  }
  void nonNegative(const std::string& key, double value, double most, const char* unit) {
    if (!(value >= 0) || !std::isfinite(value))
      return add(key, value, "must be zero or positive", unit);
    atMost(key, value, most, unit);
  }
  void pair(const std::string& key, const JointPair& values, double most, const char* unit,
            bool zeroAllowed) {
    for (int j = 0; j < 2; ++j) {
      const std::string at = key + "[" + std::to_string(j) + "]";
      zeroAllowed ? nonNegative(at, values[j], most, unit) : positive(at, values[j], most, unit);
    }
  }
  void within(const std::string& key, double value, double least, double most, const char* unit) {
    if (!(value > 0) || !std::isfinite(value)) return add(key, value, "must be positive", unit);
    if (value < least) return add(key, value, "must be at least " + fmt(least), unit);
    atMost(key, value, most, unit);
  }

 private:
  void atMost(const std::string& key, double value, double most, const char* unit) {
    if (!(value <= most)) add(key, value, "must be at most " + fmt(most), unit);
  }
  void add(const std::string& key, double value, const std::string& rule, const char* unit) {
    problems_.push_back(key + " = " + fmt(value) + " " + rule + " [" + unit + "]");
  }
  std::vector<std::string>& problems_;
};

}  // namespace

std::vector<std::string> dynamicsProblems(const RobotDynamics& d) {
  std::vector<std::string> problems;
  RangeCheck check(problems);
  const std::string at = "robot.dynamics.";
  check.pair(at + "link_mass", d.linkMass, limits::kMaxMass, "kg", false);
  check.pair(at + "link_inertia", d.linkInertia, limits::kMaxInertia, "kg m^2", false);
  check.nonNegative(at + "payload", d.payload, limits::kMaxMass, "kg");
  check.pair(at + "damping", d.damping, limits::kMaxJointDamping, "N m s/rad", true);
  check.pair(at + "friction", d.friction, limits::kMaxJointFriction, "N m", true);
  check.pair(at + "rotor_inertia", d.rotorInertia, limits::kMaxRotorInertia, "kg m^2", true);
  check.pair(at + "gear_ratio", d.gearRatio, limits::kMaxGearRatio, "motor turns per joint turn",
             false);
  check.pair(at + "torque_limit", d.torqueLimit, limits::kMaxTorque, "N m", false);
  return problems;
}

std::vector<std::string> servoProblems(const ServoSettings& s) {
  std::vector<std::string> problems;
  RangeCheck check(problems);
  check.pair("servo.kp", s.kp, limits::kMaxPositionGain, "N m/rad", true);
  check.pair("servo.kd", s.kd, limits::kMaxVelocityGain, "N m s/rad", true);
  check.nonNegative("servo.pulses_per_rad", s.pulsesPerRad, limits::kMaxPulsesPerRad, "1/rad");
  check.within("servo.timestep", s.timestep, limits::kMinTimestep, limits::kMaxTimestep, "s");
  return problems;
}

}  // namespace trajlab
