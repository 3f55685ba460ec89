#pragma once
// The MJCF text of the simulated SCARA: resources/models/scara.xml (compiled in) with every
// {{name}} filled from the scenario's robot (l1, l2, joint limits), robot.dynamics and
// servo.timestep. The template's comment describes the model's structure.

#include <string>

namespace trajlab {

struct Scenario;

// The model of `scenario` as MJCF text. Throws Error for a robot or dynamics setting out of range
// (the scenario checks' messages), so that no bad number reaches MuJoCo.
std::string scaraMjcf(const Scenario& scenario);

}  // namespace trajlab
