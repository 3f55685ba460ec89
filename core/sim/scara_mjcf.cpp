#include "sim/scara_mjcf.h"

#include <cstdio>
#include <map>

#include "common/error.h"
#include "robot/scara.h"
#include "scara_template.h"
#include "scenario/sim_checks.h"
#include "scenario/scenario.h"

namespace trajlab {

namespace {

// A number as MJCF text, exactly (17 significant digits).
std::string exact(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

// Replaces every {{name}} of `text` by its value; a name without a value is a bug of the template.
std::string filled(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t open = text.find("{{", at);
    if (open == std::string::npos) break;
    const size_t close = text.find("}}", open);
    if (close == std::string::npos) throw Error("SCARA template: '{{' without '}}'");
    const std::string name = text.substr(open + 2, close - open - 2);
    const auto value = values.find(name);
    if (value == values.end()) throw Error("SCARA template: unknown placeholder {{" + name + "}}");
    out += text.substr(at, open - at) + value->second;
    at = close + 2;
  }
  return out + text.substr(at);
}

// One link's inertial: a bar of mass m and inertia izz (about its own centre of mass, at mid-link
// of length l) plus an optional point mass at its far end. Returns {com, mass, izz} about the
// combined centre of mass on the link's axis.
struct LinkInertial {
  double com;   // distance from the joint [m]
  double mass;  // [kg]
  double izz;   // about the vertical axis through com [kg·m²]
};

LinkInertial inertial(double length, double mass, double izz, double tipMass) {
  const double total = mass + tipMass;
  const double com = (mass * length / 2 + tipMass * length) / total;
  const double shiftBar = length / 2 - com;
  const double shiftTip = length - com;
  return {com, total, izz + mass * shiftBar * shiftBar + tipMass * shiftTip * shiftTip};
}

// Fills one link's placeholders (suffix "1" or "2"). The inertia about the link's own long axis
// (ixx) is not seen by a vertical hinge; it is a tenth of izz, which keeps the diagonal a valid
// inertia (each element at most the sum of the other two).
void linkValues(std::map<std::string, std::string>& v, const std::string& n, double length,
                const LinkInertial& in) {
  v["l" + n] = exact(length);
  v["half_l" + n] = exact(length / 2);
  v["com" + n] = exact(in.com);
  v["mass" + n] = exact(in.mass);
  v["izz" + n] = exact(in.izz);
  v["ixx" + n] = exact(in.izz / 10);
}

}  // namespace

std::string scaraMjcf(const Scenario& scenario) {
  const Scara robot(scenario.robot.params());  // throws for a bad length or limit
  const RobotDynamics& d = scenario.robot.dynamics;
  for (const auto& problems : {dynamicsProblems(d), servoProblems(scenario.servo)})
    if (!problems.empty()) throw Error(problems.front());

  std::map<std::string, std::string> v;
  v["timestep"] = exact(scenario.servo.timestep);
  const ScaraParams& p = robot.params();
  linkValues(v, "1", p.l1, inertial(p.l1, d.linkMass[0], d.linkInertia[0], 0));
  linkValues(v, "2", p.l2, inertial(p.l2, d.linkMass[1], d.linkInertia[1], d.payload));
  for (int j = 0; j < 2; ++j) {
    const std::string n = std::to_string(j + 1);
    v["q" + n + "_lo"] = exact(p.limits[j].lo);
    v["q" + n + "_hi"] = exact(p.limits[j].hi);
    v["damping" + n] = exact(d.damping[j]);
    v["friction" + n] = exact(d.friction[j]);
    v["armature" + n] = exact(d.armature(j));
    v["torque" + n] = exact(d.torqueLimit[j]);
  }
  return filled(kScaraTemplate, v);
}

}  // namespace trajlab
