// trajlab-cli simulate: run planned methods on the simulated SCARA (MuJoCo, joint PD servo) and
// print the planned beside the tracked values.

#include <chrono>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "io/comparison_file.h"
#include "io/export_meta.h"
#include "io/finite_values.h"
#include "io/text_table.h"
#include "pipeline/compare.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "scenario/scenario.h"
#include "sim/servo_simulation.h"
#include "sim/simulation_file.h"

namespace trajlab::cli {

namespace {

using json = nlohmann::ordered_json;

// One simulated method (or why it cannot run).
struct Simulated {
  MethodOutcome planned;
  std::optional<SimulationResult> sim;
};

json jointPairDeg(const Joints& v) {
  return json::array({radToDeg(v[0]), radToDeg(v[1])});
}

// The --json text: the keys of a compare --json row for planned and tracked, and the tracking.
std::string simulationJson(const std::vector<Simulated>& runs, double realTimeFactor,
                           double timestep, long long steps) {
  json methods = json::array();
  for (const Simulated& r : runs) {
    const MethodInfo& info = methodInfo(r.planned.method);
    json entry = {{"id", std::string(info.id)}, {"name", std::string(info.name)}};
    if (!r.sim) {
      entry["error"] = r.planned.error;
      methods.push_back(entry);
      continue;
    }
    const TrackingStats& t = r.sim->tracking;
    entry["planned"] = metricsJson(r.planned.result->metrics);
    entry["tracked"] = metricsJson(r.sim->tracked);
    entry["tracking"] = {{"max_error_deg", jointPairDeg(t.maxError)},
                         {"rms_error_deg", jointPairDeg(t.rmsError)},
                         {"max_torque_nm", json::array({t.maxTorque[0], t.maxTorque[1]})},
                         {"saturated", t.saturated}};
    requireFiniteJson(entry, info.id);
    methods.push_back(entry);
  }
  return json{{"real_time_factor", realTimeFactor},
              {"timestep_s", timestep},
              {"steps", steps},
              {"methods", methods}}
             .dump(2) +
         "\n";
}

int runSimulate(const Args& args, std::ostream& out, std::ostream&) {
  const Scenario scenario = scenarioArgument(args);
  if (args.has("--all") && args.has("--method"))
    throw UsageError("--all and --method exclude each other");
  if (args.has("--all") && args.has("--out"))
    throw UsageError("--out writes one method: give --method ID (or none: the scenario's own)");
  std::vector<Method> methods = {scenario.planner.method};
  if (args.has("--method")) methods = {methodFromId(args.value("--method"))};
  if (args.has("--all")) methods = everyMethod();

  const PreparedScenario prepared = onScenario(args, [&] { return prepare(scenario); });
  std::vector<Simulated> runs;
  for (MethodOutcome& o : compareMethods(prepared, methods)) runs.push_back({std::move(o), {}});
  if (!args.has("--all") && !runs.front().planned.result)
    throw Error(printable(args.positional.at(0), 200) + ": " + runs.front().planned.error);

  // Every method that plans, on one model (each run resets it), timed by the wall clock.
  SimModel model = onScenario(args, [&] { return SimModel(scenario); });
  long long steps = 0;
  double simulated = 0;
  const auto start = std::chrono::steady_clock::now();
  for (Simulated& r : runs) {
    if (!r.planned.result) continue;
    r.sim = onScenario(args, [&] { return simulateServo(model, prepared, *r.planned.result); });
    steps += r.sim->steps;
    simulated += r.sim->tracked.duration;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double realTimeFactor = simulated / std::max(wall, 1e-9);
  const double timestep = simulationTimestep(scenario);

  if (args.has("--out")) {
    const Simulated& r = runs.front();
    saveSimulation(
        args.value("--out"),
        exportMeta(prepared.scenario, args.positional[0], {r.planned.method}, "simulation"),
        *r.planned.result, *r.sim);
  }
  if (args.has("--json")) {
    out << simulationJson(runs, realTimeFactor, timestep, steps);
    return kOk;
  }

  out << printable(scenario.name, 200) << ": " << prepared.knots.segments() << " segments, "
      << fixedDecimals(prepared.knots.duration(), 4) << " s; MuJoCo timestep " << fmt(timestep)
      << " s, " << steps << " steps, " << fixedDecimals(realTimeFactor, 0) << "× real time\n"
      << "Path error: time-synchronous [cm], planned → tracked (the simulated arm); tracking\n"
         "error |q_actual − q_planned| per joint [deg]; max |torque| per joint [N m].\n\n";
  TextTable table({"method", "max err plan", "max err sim", "mean err plan", "mean err sim",
                   "geo max plan", "geo max sim", "track max θ1/θ2", "track rms θ1/θ2",
                   "max |τ| θ1/θ2", "saturated"});
  const auto pair = [](const Joints& v, double scale, int decimals) {
    return fixedDecimals(scale * v[0], decimals) + " / " + fixedDecimals(scale * v[1], decimals);
  };
  for (const Simulated& r : runs) {
    const MethodInfo& info = methodInfo(r.planned.method);
    if (!r.sim) {
      table.add({std::string(info.name), "cannot run (below)"});
      continue;
    }
    const Metrics& p = r.planned.result->metrics;
    const Metrics& t = r.sim->tracked;
    const TrackingStats& s = r.sim->tracking;
    table.add(
        {methodLabel(r.planned.result->settings), fixedDecimals(100 * p.cartesianError.max, 3),
         fixedDecimals(100 * t.cartesianError.max, 3),
         fixedDecimals(100 * p.cartesianError.mean, 3),
         fixedDecimals(100 * t.cartesianError.mean, 3),
         fixedDecimals(100 * p.geometricCartesianError.max, 3),
         fixedDecimals(100 * t.geometricCartesianError.max, 3), pair(s.maxError, radToDeg(1), 3),
         pair(s.rmsError, radToDeg(1), 3), pair(s.maxTorque, 1, 1), s.saturated ? "yes" : "no"});
  }
  table.print(out);
  for (const Simulated& r : runs)
    if (!r.sim)
      out << methodInfo(r.planned.method).name << " cannot run: " << r.planned.error << "\n";
  if (args.has("--out"))
    out << args.value("--out") << ": " << runs.front().sim->samples.size()
        << " samples, planned and simulated\n";
  return kOk;
}

}  // namespace

Command simulateCommand() {
  return {"simulate",
          "run planned methods on the simulated SCARA (MuJoCo) and compare tracked to planned",
          "usage: trajlab-cli simulate SCENARIO [--method ID | --all] [--json] [--out FILE.csv]\n"
          "                            [--set key.path=value]...\n\n"
          "Plans SCENARIO with its own method (or ID, or every method with --all) and runs each\n"
          "plan on a MuJoCo model of the SCARA built from robot and robot.dynamics: every servo\n"
          "period the set-point is updated (sample-and-hold, in whole encoder pulses when\n"
          "servo.pulses_per_rad > 0), a joint PD servo with velocity (and with\n"
          "servo.acceleration_feedforward, acceleration) feed-forward computes the motor torques\n"
          "in every MuJoCo step (servo.timestep), clamped to robot.dynamics.torque_limit.\n"
          "The table prints planned beside tracked path errors, the tracking error and torques.\n"
          "--json: {real_time_factor, timestep_s, steps, methods: [{id, name, planned, tracked,\n"
          "tracking}]} with planned and tracked as the rows of compare --json (deg, cm, s);\n"
          "tracked maxima come from the servo samples.\n"
          "--out FILE.csv (one method): the plan's columns t,q1,q2,dq1,dq2,ddq1,ddq2,x,y and\n"
          "q1_act,q2_act,dq1_act,dq2_act,tau1,tau2,x_act,y_act (SI), written atomically, after\n"
          "\"# key: value\" lines saying what made it (trajlab version, scenario, source file,\n"
          "its hash, method, knots, planner, servo_period; a CSV reader skips them as comments).\n",
          {{"--method", "--out"}, {"--all", "--json"}},
          runSimulate};
}

}  // namespace trajlab::cli
