// trajlab-cli knots: the knots of a scenario, as a table or as JSON.

#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "io/text_table.h"
#include "knots/knot_set.h"
#include "path/path.h"
#include "pipeline/knots_for_accuracy.h"
#include "plan/method_info.h"
#include "robot/scara.h"
#include "scenario/scenario.h"

namespace trajlab::cli {

namespace {

// [m] → [cm].
constexpr double kCm = 100.0;

// A deviation spec's search as JSON: the tolerance, the n chosen and the errors at n and n − 1
// [cm].
nlohmann::ordered_json searchJson(const KnotSearch& search) {
  nlohmann::ordered_json j;
  j["tolerance_cm"] = search.spec.toleranceCm;
  j["error"] = errorKindName(search.spec.error);
  j["method"] = std::string(methodInfo(search.method).id);
  j["n"] = search.n;
  j["error_at_n_cm"] = search.errorAtN * kCm;
  j["error_at_n_minus_1_cm"] =
      search.errorBelow ? nlohmann::ordered_json(*search.errorBelow * kCm) : nullptr;
  j["smallest"] = search.smallest();
  j["scanned_to"] = search.scannedTo;
  j["plans"] = search.plans;
  return j;
}

// The same as text: what was found, and what is guaranteed about it.
void printSearch(std::ostream& out, const KnotSearch& search) {
  const std::string n = std::to_string(search.n);
  out << "deviation: " << methodInfo(search.method).name << " keeps its "
      << errorKindName(search.spec.error) << " Cartesian error within "
      << fmt(search.spec.toleranceCm) << " cm at n = " << n << " segments ("
      << fmt(search.errorAtN * kCm) << " cm); ";
  if (search.errorBelow)
    out << "n − 1 = " << search.n - 1 << " gives " << fmt(*search.errorBelow * kCm) << " cm.\n";
  else
    out << "n − 1 = " << search.n - 1 << " is fewer than the method takes.\n";
  out << "Every n from " << search.smallestN << " to " << search.scannedTo << " was planned";
  if (search.smallest())
    out << ": " << n << " is the smallest n that meets the tolerance";
  else
    out << " and fails; above, doubling and bisection found n: it meets the tolerance and n − 1"
           " does not, but an n from "
        << search.scannedTo + 1 << " to " << search.n - 2 << " may meet it too";
  out << " (" << search.plans << " plans).\n";
}

int runKnots(const Args& args, std::ostream& out, std::ostream&) {
  const Scenario given = scenarioArgument(args);
  // A deviation spec: the search finds n first, then its knots are printed as any others.
  const ResolvedKnots resolved = onScenario(args, [&] { return resolveKnots(given); });
  const Scenario& scenario = resolved.scenario;
  const Scara robot(scenario.robot.params());
  const KnotSet knots = buildKnots(scenario.path.build(), scenario.knots, scenario.timing, robot);
  const int n = knots.segments();

  // JSON: SI units throughout (but the deviation's errors, in cm as its tolerance).
  if (args.has("--json")) {
    nlohmann::ordered_json j;
    if (resolved.search) j["deviation"] = searchJson(*resolved.search);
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

  // Table: what the deviation search found, the knots, then segments with their length relative
  // to the interior ones.
  out << scenario.name << ": " << n + 1 << " knots, " << n << " segments, path "
      << fixedDecimals(knots.arcLength.back(), 6) << " m in " << fixedDecimals(knots.duration(), 6)
      << " s\n";
  if (resolved.search) printSearch(out, *resolved.search);
  out << "\n";
  TextTable table({"knot", "t [s]", "x [m]", "y [m]", "θ1 [deg]", "θ2 [deg]"});
  for (int k = 0; k <= n; ++k)
    table.add({std::to_string(k), fixedDecimals(knots.time[k], 6),
               fixedDecimals(knots.point[k].x(), 6), fixedDecimals(knots.point[k].y(), 6),
               fixedDecimals(radToDeg(knots.q[k][0]), 6),
               fixedDecimals(radToDeg(knots.q[k][1]), 6)});
  table.print(out);
  out << "\n";
  const double interior = n >= 3 ? knots.segmentLength(1) : knots.segmentLength(0);
  TextTable segments({"segment", "length [m]", "duration [s]", "interior/length"});
  for (int i = 0; i < n; ++i)
    segments.add(
        {std::to_string(i + 1) + " (P" + std::to_string(i) + "→P" + std::to_string(i + 1) + ")",
         fixedDecimals(knots.segmentLength(i), 6), fixedDecimals(knots.segmentDuration(i), 6),
         fixedDecimals(interior / knots.segmentLength(i), 4)});
  segments.print(out);
  return kOk;
}

}  // namespace

Command knotsCommand() {
  return {
      "knots",
      "print the knots of a scenario (time, x, y, θ1, θ2)",
      "usage: trajlab-cli knots SCENARIO [--json] [--set key.path=value]...\n\n"
      "Prints the knots P0…Pn of SCENARIO: index, time [s], x, y [m], θ1, θ2 [deg],\n"
      "then every segment's length and duration. With --json, SI units:\n"
      "{\"knots\": [{\"t\", \"x\", \"y\", \"q\": [q1, q2]}, …], \"segments\": [{\"length\", "
      "\"duration\"}, …]}\n"
      "With knots.mode = \"deviation\" it first says which n the search chose for the\n"
      "tolerance, the error at n and at n − 1 [cm], and whether n is the smallest that meets\n"
      "it or only one whose n − 1 does not; --json adds \"deviation\": {\"tolerance_cm\",\n"
      "\"error\", \"method\", \"n\", \"error_at_n_cm\", \"error_at_n_minus_1_cm\" (null when n\n"
      "is the method's fewest), \"smallest\", \"scanned_to\" (every n up to it was planned),\n"
      "\"plans\"}.\n"
      "--set knots.s=3 (for example) overrides a scenario value.\n",
      {{}, {"--json"}},
      runKnots};
}

}  // namespace trajlab::cli
