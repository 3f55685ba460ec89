#pragma once
// The core's messages in the window's display units. The core speaks SI, as the files and the
// command line do ("path at s = 0.7 m", "planner.alpha = 2 is too small … at least 12 [rad/s^2]");
// the window shows lengths in cm and accelerations in °/s², as its controls do. One rewrite of the
// core's message grammar, applied wherever a core message reaches the window; it also names the
// methods as the window does (withMethodNames, shared/method_text.h: "method 'block-434'" →
// "4-3-4…").

#include <QString>
#include <string>

namespace trajlab {

// `message` with every length "0.7 m" and point "(0.4, 0.1) m" in cm, and with a setting's unit
// in brackets ("timing.speed = 0.001 … [m/s]", "[m]", "[rad/s^2]") applied to its value and the
// bound before the bracket: "timing.speed = 0.1 cm/s must be at most 1e+06 cm/s", and every
// "method 'ID'" by the method's name. Everything else is left as it is.
QString inDisplayUnits(const std::string& message);

}  // namespace trajlab
