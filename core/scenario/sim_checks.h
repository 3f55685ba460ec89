#pragma once
// The range checks of the robot's rate limits (robot.limits), the simulated robot (robot.dynamics)
// and servo (servo): every value within
// the bounds of common/limits.h, one message per bad value naming its key, the value and the rule,
// e.g. "servo.timestep = 0 must be positive [s]",
//      "robot.dynamics.link_mass[1] = -2 must be positive [kg]".

#include <string>
#include <vector>

#include "metrics/rate_limits.h"
#include "sim/dynamics.h"

namespace trajlab {

struct Scenario;

// Every problem of robot.limits: each limit given positive and finite, e.g.
// "robot.limits.velocity_deg_s[1] = 0 must be positive [deg/s]" (empty: ok).
std::vector<std::string> rateLimitProblems(const RateLimits& limitsDeg);
// Every problem of robot.dynamics (empty: ok).
std::vector<std::string> dynamicsProblems(const RobotDynamics& dynamics);
// Every problem of servo (empty: ok).
std::vector<std::string> servoProblems(const ServoSettings& servo);

// The MuJoCo timestep the simulation uses: the servo period divided into
// max(1, round(servo_period / servo.timestep)) whole steps [s].
double simulationTimestep(const Scenario& scenario);
// Throws Error "simulating 300 s at a 1e-05 s timestep takes 30000000 MuJoCo steps; TrajLab
// simulates at most 20000000 (raise servo.timestep)" when a motion of `duration` [s] takes more
// than limits::kMaxSimulationSteps: the stored pipeline's check (prepare), so that a scenario
// that plans also simulates.
void checkSimulationSteps(double duration, const Scenario& scenario);

}  // namespace trajlab
