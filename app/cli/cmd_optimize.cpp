// trajlab-cli optimize: which value of a scenario key minimises a metric for one method, subject
// to limits (core/tune/optimize.h).

#include "cli/command.h"

#include <nlohmann/json.hpp>
#include "plan/method_info.h"
#include "scenario/scenario.h"
#include "tune/metric_path.h"
#include "tune/optimize.h"
#include "tune/swept_key.h"

namespace trajlab::cli {

namespace {

// One --limit METRIC<=VALUE.
MetricLimit limitOption(const std::string& text) {
  const std::string shown = "--limit " + printable(text);
  const size_t at = text.find("<=");
  if (at == std::string::npos || at == 0) throw UsageError(shown + ": expected METRIC<=VALUE");
  return {text.substr(0, at), parseReal(text.substr(at + 2), shown)};
}

int runOptimize(const Args& args, std::ostream& out, std::ostream&) {
  // The options, then the scenario.
  if (!args.has("--param")) throw UsageError("missing --param KEY");
  OptimizeSpec spec;
  spec.key = args.value("--param");
  spec.from = args.realValue("--from");
  spec.to = args.realValue("--to");
  if (!(spec.from < spec.to))
    throw UsageError("--from " + printable(args.value("--from")) + " must be below --to " +
                     printable(args.value("--to")));
  for (const std::string& text : args.all("--limit")) spec.limits.push_back(limitOption(text));
  spec.objective = args.value("--minimize", spec.objective);
  const Scenario scenario = scenarioArgument(args);
  spec.method =
      args.has("--method") ? methodFromId(args.value("--method")) : scenario.planner.method;
  const OptimizeResult r = optimize(scenario, args.positional[0], spec);

  if (args.has("--json")) {
    out << optimizeJson(r).dump(2) << "\n";
    return kOk;
  }
  const MethodInfo& info = methodInfo(spec.method);
  out << r.key << " = " << keyValueText(r.bestValue, r.integer) << " minimises " << spec.objective
      << " for " << info.name << " (" << info.id << ") with " << r.key << " from " << fmt(spec.from)
      << " to " << fmt(spec.to) << ":\n  " << spec.objective << " = " << fmt(r.objective) << "\n";
  for (const LimitValue& l : r.limits)
    out << "  " << l.limit.metric << " = " << fmt(l.value) << " (limit " << fmt(l.limit.limit)
        << ")\n";
  out << r.evaluations << " values planned: ";
  if (r.evaluations == r.scanned)
    out << "every integer from " << fmt(r.bracketLo) << " to " << fmt(r.bracketHi) << "\n";
  else
    out << r.scanned << " scanned, then " << r.evaluations - r.scanned
        << " in a golden-section search ending in [" << fmt(r.bracketLo) << ", " << fmt(r.bracketHi)
        << "]\n";
  return kOk;
}

}  // namespace

Command optimizeCommand() {
  return {
      "optimize",
      "find the value of a scenario key that minimises a metric, subject to limits",
      "usage: trajlab-cli optimize SCENARIO --param KEY --from A --to B [--method ID]\n"
      "                            [--minimize METRIC] [--limit METRIC<=VALUE]... [--json]\n"
      "                            [--set key.path=value]...\n\n"
      "Finds the value of KEY in [A, B] (A below B; a numeric key --set takes) at which the\n"
      "method ID (default: the scenario's own) has the smallest METRIC (default\n"
      "max_path_error_cm), with every --limit met. Metrics are key paths of a compare --json\n"
      "row: max_path_error_cm, geometric.max_path_error_cm, joints.1.max_acc_deg_s2, … (deg, cm,\n"
      "s). Where the scenario sets robot.limits, --limit limits_exceeded_count<=0 asks for a\n"
      "plan within every joint velocity, acceleration and jerk limit, and fit_limits.time_scale\n"
      "(the slow-down that would fit them, ∞ for an impulse) is a metric too.\n"
      "Each value is planned as --set KEY=value. The search scans 21 evenly spaced values,\n"
      "then refines around the best one that meets the limits by golden-section search, to\n"
      "1e-6·(B − A) or at most 60 more values. An integer key is searched on integers: every\n"
      "one when [A, B] holds at most 200, else the scan, then golden steps on integers.\n"
      "When no scanned value meets the limits the answer is an error naming the least\n"
      "violating value.\n"
      "--json: {param, best_value, objective, constraints: [{metric, limit, value}],\n"
      "evaluations}.\n",
      {{"--param", "--from", "--to", "--method", "--minimize", "--limit"},
       {"--json"},
       false,
       {"--limit"}},
      runOptimize};
}

}  // namespace trajlab::cli
