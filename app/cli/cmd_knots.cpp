// trajlab-cli knots: the knots of a scenario, as a table or as JSON.

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/table.h"
#include "knots/knot_set.h"
#include "path/path.h"
#include "robot/scara.h"

namespace trajlab::cli {

namespace {

int runKnots(const Args& args, std::ostream& out, std::ostream&) {
  const Scenario scenario = scenarioArgument(args);
  const Scara robot(scenario.robot.params());
  const KnotSet knots = buildKnots(scenario.path.build(), scenario.knots, scenario.timing, robot);
  const int n = knots.segments();

  // JSON: SI units throughout.
  if (args.has("--json")) {
    nlohmann::ordered_json j;
    j["knots"] = nlohmann::ordered_json::array();
    for (int k = 0; k <= n; ++k)
      j["knots"].push_back({{"t", knots.time[k]},
                            {"x", knots.point[k].x()},
                            {"y", knots.point[k].y()},
                            {"q", {knots.q[k][0], knots.q[k][1]}}});
    j["segments"] = nlohmann::ordered_json::array();
    for (int i = 0; i < n; ++i)
      j["segments"].push_back(
          {{"length", knots.segmentLength(i)}, {"duration", knots.segmentDuration(i)}});
    out << j.dump(2) << "\n";
    return kOk;
  }

  // Table: knots, then segments with their length relative to the interior ones.
  out << scenario.name << ": " << n + 1 << " knots, " << n << " segments, path "
      << num(knots.arcLength.back(), 6) << " m in " << num(knots.duration(), 6) << " s\n\n";
  Table table({"knot", "t [s]", "x [m]", "y [m]", "θ1 [deg]", "θ2 [deg]"});
  for (int k = 0; k <= n; ++k)
    table.add({std::to_string(k), num(knots.time[k], 6), num(knots.point[k].x(), 6),
               num(knots.point[k].y(), 6), num(radToDeg(knots.q[k][0]), 6),
               num(radToDeg(knots.q[k][1]), 6)});
  table.print(out);
  out << "\n";
  const double interior = n >= 3 ? knots.segmentLength(1) : knots.segmentLength(0);
  Table segments({"segment", "length [m]", "duration [s]", "interior/length"});
  for (int i = 0; i < n; ++i)
    segments.add(
        {std::to_string(i + 1) + " (P" + std::to_string(i) + "→P" + std::to_string(i + 1) + ")",
         num(knots.segmentLength(i), 6), num(knots.segmentDuration(i), 6),
         num(interior / knots.segmentLength(i), 4)});
  segments.print(out);
  return kOk;
}

}  // namespace

Command knotsCommand() {
  return {"knots",
          "print the knots of a scenario (time, x, y, θ1, θ2)",
          "usage: trajlab-cli knots SCENARIO [--json] [--set key.path=value]...\n\n"
          "Prints the knots P0…Pn of SCENARIO: index, time [s], x, y [m], θ1, θ2 [deg],\n"
          "then every segment's length and duration. With --json, SI units:\n"
          "{\"knots\": [{\"t\", \"x\", \"y\", \"q\": [q1, q2]}, …], \"segments\": [{\"length\", "
          "\"duration\"}, …]}\n"
          "--set knots.s=3 (for example) overrides a scenario value.\n",
          {{}, {"--json"}},
          runKnots};
}

}  // namespace trajlab::cli
