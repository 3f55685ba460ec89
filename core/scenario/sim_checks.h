#pragma once
// The range checks of the simulated robot (robot.dynamics) and servo (servo): every value within
// the bounds of common/limits.h, one message per bad value naming its key, the value and the rule,
// e.g. "servo.timestep = 0 must be positive [s]",
//      "robot.dynamics.link_mass[1] = -2 must be positive [kg]".

#include <string>
#include <vector>

#include "sim/dynamics.h"

namespace trajlab {

// Every problem of robot.dynamics (empty: ok).
std::vector<std::string> dynamicsProblems(const RobotDynamics& dynamics);
// Every problem of servo (empty: ok).
std::vector<std::string> servoProblems(const ServoSettings& servo);

}  // namespace trajlab
