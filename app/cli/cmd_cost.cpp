// trajlab-cli cost: the paper's Table 1 (operation counts) from TrajLab's own code, the MC68000
// time estimate and a real-time verdict.

#include <limits>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "common/limits.h"
#include "cost/cost_table.h"
#include "io/text_table.h"
#include "pipeline/knots_for_accuracy.h"
#include "plan/method_info.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab::cli {

namespace {

nlohmann::ordered_json countsJson(const OpCounts& c) {
  return {{"add", c.add}, {"mul", c.mul}, {"div", c.div}, {"sqrt", c.sqrt}, {"cmp", c.cmp}};
}

nlohmann::ordered_json linearJson(const LinearCount& c) {
  return {{"per_segment", c.perSegment},
          {"per_segment_per_eval", c.perSegmentPerEval},
          {"constant", c.constant},
          {"constant_per_eval", c.constantPerEval}};
}

nlohmann::ordered_json formulaJson(const CostFormula& f) {
  return {{"text", f.text()},         {"add", linearJson(f.add)},   {"mul", linearJson(f.mul)},
          {"div", linearJson(f.div)}, {"sqrt", linearJson(f.sqrt)}, {"cmp", linearJson(f.cmp)}};
}

int runCost(const Args& args, std::ostream& out, std::ostream&) {
  // The knots come from a scenario (default: the paper's example) with n segments.
  Scenario scenario = args.positional.empty() ? paperExample() : scenarioArgument(args);
  if (args.positional.empty() && !args.sets.empty())
    scenario = parseScenario(scenarioToJson(scenario), "paper example", args.sets);
  // A deviation spec: its n is the default segment count.
  if (scenario.knots.mode == KnotSpec::Mode::Deviation && !args.has("--segments")) {
    const auto resolve = [&] { return resolveKnots(scenario).scenario; };
    scenario = args.positional.empty() ? resolve() : onScenario(args, resolve);
  }
  const int n = args.intValue("--segments", scenario.knots.segments, 1, limits::kMaxCostSegments);
  if (n > limits::kMaxCostSegments)
    throw UsageError("the scenario's knots.segments = " + std::to_string(n) +
                     " is more than a cost count takes (" +
                     std::to_string(limits::kMaxCostSegments) + "): give --segments");
  const int h = args.intValue("--h", 10, 1, std::numeric_limits<int>::max());
  if (args.has("--all") && args.has("--method"))
    throw UsageError("--method and --all exclude each other");
  std::vector<Method> methods;
  if (args.has("--method"))
    methods.push_back(methodFromId(args.value("--method")));
  else
    for (const MethodInfo& info : allMethods()) methods.push_back(info.method);

  nlohmann::ordered_json json = nlohmann::ordered_json::array();
  TextTable formulas({"method", "TrajLab (both joints, counted)", "paper Table 1 (one joint)"});
  TextTable times({"method", "TrajLab", "paper ×2", "MC68000 [ms]", "paper ×2 [ms]",
                   "plan/seg [ms]", "servo step [µs]", "CPU load", "real-time"});
  const CostTable cost = costTable(scenario, n, h, methods);
  const double shortest = cost.shortestSegment_s;
  for (const CostRow& row : cost.rows) {
    const MethodInfo& info = methodInfo(row.cost.method);
    const RealTimeVerdict& verdict = row.verdict;
    const std::string name = std::string(info.name);
    formulas.add({name, row.cost.formula.text() + (row.cost.linearInN ? "" : " (not linear in n!)"),
                  row.paper ? row.paper->text() : "—"});
    char load[32];
    std::snprintf(load, sizeof load, "%.1f %%", 100 * verdict.load());
    times.add({name, countsText(row.total), row.paperTotal ? countsText(*row.paperTotal) : "—",
               fixedDecimals(1e3 * mc68000Seconds(row.total), 3),
               row.paperTotal ? fixedDecimals(1e3 * mc68000Seconds(*row.paperTotal), 3) : "—",
               fixedDecimals(1e3 * verdict.planPerSegment_s, 3),
               fixedDecimals(1e6 * verdict.evalStep_s, 1), load,
               verdict.affordable() ? "yes" : "NO"});

    json.push_back(
        {{"id", std::string(info.id)},
         {"name", name},
         {"segments", n},
         {"evaluations_per_segment", h},
         {"both_joints",
          {{"planning", countsJson(row.cost.planning)},
           {"evaluation", countsJson(row.cost.evaluation)}}},
         {"formula", formulaJson(row.cost.formula)},
         {"linear_in_n", row.cost.linearInN},
         {"paper_formula", row.paper ? formulaJson(*row.paper) : nlohmann::ordered_json()},
         {"mc68000_s", mc68000Seconds(row.total)},
         {"paper_two_joints_mc68000_s",
          row.paperTotal ? nlohmann::ordered_json(mc68000Seconds(*row.paperTotal))
                         : nlohmann::ordered_json()},
         {"realtime",
          {{"plan_per_segment_both_joints_s", verdict.planPerSegment_s},
           {"servo_step_both_joints_s", verdict.evalStep_s},
           {"shortest_segment_s", shortest},
           {"servo_period_s", scenario.servoPeriod},
           {"cpu_load", verdict.load()},
           {"affordable", verdict.affordable()},
           {"fastest_servo_period_s", verdict.fastestServo()}}}});
  }
  if (args.has("--json")) {
    out << nlohmann::ordered_json{{"methods", json}}.dump(2) << "\n";
    return kOk;
  }

  out << "Computation cost of both joints, counted by running TrajLab's own planner and evaluator\n"
         "on a counting number type (a: add/sub, m: mul, d: div, t: sqrt; comparisons not shown).\n"
         "n segments, h evaluations of the joint positions per segment (the dearest piece of "
         "each).\n"
         "The paper's Table 1 counts one joint; the time comparison uses twice its counts.\n\n";
  formulas.print(out);
  out << "\nAt n = " << n << ", h = " << h
      << " on the 8 MHz MC68000 (ADD 4, MUL 70, DIV 158 clocks of "
      << "125 ns;\nsqrt taken as " << kSqrtClocks
      << " clocks). Real-time: CPU load of planning (both joints, "
      << "per shortest\nsegment of " << fixedDecimals(1e3 * shortest, 1)
      << " ms) plus one servo step (both joints) "
      << "every " << fixedDecimals(1e3 * scenario.servoPeriod, 3) << " ms.\n\n";
  times.print(out);
  out << "\nWhere TrajLab counts less than the paper:\n"
         "- evaluation by Horner's rule: a cubic costs 3m + 3a per joint and step, the paper's\n"
         "  power form 6m + 3a;\n"
         "- divisions: each segment's 1/T is computed once when its knot arrives and shared by\n"
         "  both joints and every later use; the velocity system is factorised once for both\n"
         "  joints (one division per unknown). Only LSPB keeps 3 divisions per joint and segment,\n"
         "  so that it ends exactly at rest (core/plan/lspb.h): still fewer than the paper's 5.\n"
         "Where TrajLab counts more, and why:\n"
         "- additions in planning (e.g. 3-3…3 35/2 per segment for both joints against the\n"
         "  paper's 2 × 6): TrajLab starts from absolute knot times and joint values, so every\n"
         "  segment first costs T = t_k − t_k−1 and Δ per joint, which the paper's counts seem to\n"
         "  leave out; and it writes every piece in local time τ in seconds (coefficient k = "
         "C_k/T^k),\n"
         "  which costs the slope Δ/T and a few subtractions more than the normalised form;\n"
         "- one addition per evaluation step, τ = t − t0, shared by the joints: the paper\n"
         "  evaluates at a given normalised u;\n"
         "- linear interpolation: the paper prints 1a per segment and no evaluation term at all;\n"
         "  TrajLab computes T, 1/T and the slope (the joint velocity) per segment, then 1m + 1a\n"
         "  per joint and step.\n"
         "All counts are of the code TrajLab runs; `trajlab-cli cost --json` gives them exactly.\n";
  return kOk;
}

}  // namespace

Command costCommand() {
  return {
      "cost",
      "operation counts (the paper's Table 1), MC68000 time, real-time verdict",
      "usage: trajlab-cli cost [SCENARIO] [--method ID | --all] [--segments n] [--h h] [--json]\n"
      "                        [--set key.path=value]...\n\n"
      "Counts the additions, multiplications and divisions TrajLab's planner and evaluator do,\n"
      "by running the same code on a counting number type, fits the paper's formula in n and h,\n"
      "shows the paper's Table 1 formula beside it, and estimates the time on the paper's 8 MHz\n"
      "MC68000 with a real-time verdict (CPU load of planning + servo evaluation, both joints).\n"
      "SCENARIO (default: the paper's example) gives the knots and timing; --segments sets n\n"
      "(default: the scenario's; at most " +
          std::to_string(limits::kMaxCostSegments) +
          "), --h the evaluations per segment (default 10).\n",
      {{"--method", "--segments", "--h"}, {"--all", "--json"}},
      runCost};
}

}  // namespace trajlab::cli
