// trajlab-cli compare: every method side by side, as the paper's Table 2 (and more).

#include <algorithm>

#include "cli/command.h"
#include "cli/method_list.h"
#include "common/message_text.h"
#include "io/comparison_file.h"
#include "io/comparison_markdown.h"
#include "io/text_table.h"
#include "metrics/metric_columns.h"
#include "pipeline/compare.h"
#include "pipeline/online_scenario.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "scenario/scenario.h"

namespace trajlab::cli {

namespace {

int runCompare(const Args& args, std::ostream& out, std::ostream&) {
  const Scenario scenario = scenarioArgument(args);
  // 1, 2, or 0 for "worse".
  const std::string jointText = args.value("--joint", "2");
  const int joint = jointText == "worse" ? 0 : jointText == "1" ? 1 : jointText == "2" ? 2 : -1;
  if (joint < 0) throw UsageError("--joint " + jointText + ": must be 1, 2 or worse");
  const std::vector<Method> methods = methodList(args);
  if (args.has("--json") && args.has("--markdown"))
    throw UsageError("--json and --markdown exclude each other");
  const OnlineScenario online = onScenario(args, [&] { return prepareMeasuring(scenario); });
  const std::vector<MethodOutcome> outcomes = measureMethods(online, methods);

  if (args.has("--json")) {
    out << comparisonJson(outcomes);
    return kOk;
  }
  const ComparisonTableOptions options{joint, args.has("--paper")};
  const bool paper = options.paper;
  // --markdown: the table alone, as Markdown, and a list of the methods that cannot run.
  if (args.has("--markdown")) {
    out << comparisonMarkdown(outcomes, options);
    return kOk;
  }

  // Table 2: the paper's time-synchronous path error, velocity and acceleration.
  out << printable(scenario.name, 200) << ": " << online.size.segments
      << " segments, s = " << scenario.knots.s << ", " << fixedDecimals(online.size.duration, 4)
      << " s, "
      << (joint == 0 ? std::string("per method the joint with the larger path error")
                     : "joint θ" + std::to_string(joint))
      << "\nPath error: time-synchronous (the paper's definition). Accelerations: δ(t) marks\n"
         "velocity jumps (impulses); the mean includes them as Σ|Δv|/duration.\n\n";
  const ComparisonText text = comparisonText(outcomes, options);
  text.table.print(out);
  for (const MethodOutcome& o : outcomes)
    if (!o.result) out << methodInfo(o.method).name << " cannot run: " << o.error << "\n";
  // The joint not shown may be the one that strays: say so.
  if (joint != 0) {
    const int shown = joint - 1, other = 1 - shown;
    int larger = 0, planned = 0;
    double worst = 0;
    for (const MethodOutcome& o : outcomes) {
      if (!o.result) continue;
      ++planned;
      const Metrics& m = o.result->metrics;
      if (m.joints[other].pathError.max <= m.joints[shown].pathError.max) continue;
      ++larger;
      worst = std::max(worst, m.joints[other].pathError.max);
    }
    if (larger > 0)
      out << "\nNote: θ" << other + 1 << ", not shown, has the larger path error for " << larger
          << " of " << planned << " methods (up to " << fixedDecimals(radToDeg(worst), 3)
          << " deg): --joint " << other + 1 << " or --joint worse shows it.\n";
  }
  if (paper && joint == 2 && text.paperCells > 0)
    out << "\nAgreement with the paper's Table 2: " << text.within5 << " of " << text.paperCells
        << " numeric cells within 5 %, " << text.within15 << " within 15 %.\n"
        << "(paper-notes explains the cells no reading reproduces: the 3-3…3 and 3-2(3)…3 maximum\n"
           "accelerations, the mean-velocity column, and the 4-3-4 Cartesian entries.)\n";
  if (paper && joint != 2) out << "\n(The paper's Table 2 reports joint θ2 only.)\n";

  // Beyond Table 2: geometric error, jerk, impulses, continuity at the knots.
  out << "\nGeometric path error (distance to the nearest path point), jerk, impulses and the\n"
         "continuity class reached at each knot P0…Pn (against rest outside the path):\n\n";
  std::vector<std::string> header{"method"};
  for (MetricId id : kBeyondTable2Columns) header.push_back(columnHeader(metricColumn(id)));
  header.push_back("continuity P0…Pn");
  TextTable extra(std::move(header));
  for (const MethodOutcome& o : outcomes) {
    if (!o.result) continue;
    const Metrics& m = o.result->metrics;
    const int j = shownJoint(joint, m);
    std::vector<std::string> cells{methodLabel(o.result->settings) +
                                   (joint == 0 ? " (θ" + std::to_string(j + 1) + ")" : "")};
    for (MetricId id : kBeyondTable2Columns) {
      const MetricColumn& column = metricColumn(id);
      cells.push_back(fixedDecimals(columnValue(column, m, j), column.decimals));
    }
    std::string continuity;
    for (Continuity c : m.continuity)
      continuity += std::string(continuity.empty() ? "" : " ") + continuityName(c);
    if (!m.listed)
      for (Continuity c : {Continuity::C0, Continuity::C1, Continuity::C2})
        continuity += std::string(continuity.empty() ? "" : ", ") + continuityName(c) + " ×" +
                      std::to_string(m.continuityCount[static_cast<int>(c)]);
    cells.push_back(continuity);
    extra.add(cells);
  }
  extra.print(out);

  // The rate limits, where the scenario sets them: every limit exceeded, and the time-scale fit.
  if (!anyLimitChecks(outcomes)) return kOk;
  out << "\nRate limits (robot.limits): each joint and kind above its limit (an impulse exceeds\n"
         "any acceleration or jerk limit), and the uniform time scale k that meets the tightest\n"
         "limit exactly (velocity / k, acceleration / k², jerk / k³) with the cycle time it "
         "costs:\n\n";
  for (const MethodOutcome& o : outcomes) {
    if (!o.result) continue;
    const Metrics& m = o.result->metrics;
    out << methodLabel(o.result->settings) << ": " << limitsExceededCount(m)
        << " exceeded; time-scale to fit " << limitFitText(m) << "\n";
    for (const LimitCheck& c : m.limitChecks)
      if (c.exceeded()) out << "  " << limitCheckText(c) << "\n";
  }
  return kOk;
}

}  // namespace

Command compareCommand() {
  std::string ids;
  for (const MethodInfo& info : allMethods())
    ids += "  " + std::string(info.id) + std::string(26 - info.id.size(), ' ') +
           std::string(info.name) + "\n";
  return {
      "compare",
      "compare planning methods side by side (the paper's Table 2)",
      "usage: trajlab-cli compare SCENARIO [--json | --markdown] [--joint 1|2|worse]\n"
      "                           [--methods a,b,…] [--paper]\n"
      "                           [--set key.path=value]...\n\n"
      "Plans SCENARIO with every method (or those listed) and prints a Table-2-like table for\n"
      "one joint (default θ2, as the paper; worse: per method the joint with the larger\n"
      "path error, named beside the method; a note says when the joint not shown has the larger\n"
      "error): path error (time-synchronous, the paper's), max and\n"
      "mean velocity and acceleration; then geometric path error, jerk, impulses, continuity.\n"
      "--paper puts the paper's own Table 2 values under TrajLab's (joint θ2).\n"
      "--json prints every joint and both error definitions (deg, cm, s).\n"
      "Where the scenario sets robot.limits (velocity_deg_s, acceleration_deg_s2, jerk_deg_s3),\n"
      "each row also has limits_exceeded (joint, kind, largest, limit, first_exceeded_s; largest\n"
      "\"impulse\" for a velocity jump under an acceleration or jerk limit, or an acceleration\n"
      "jump under a jerk limit), limits_exceeded_count and fit_limits (time_scale k: every time\n"
      "times k meets the tightest limit exactly; cycle_time_change_s = T·k − T; null where an\n"
      "impulse leaves no scale that fits); the tables get a \"limits\" column and a last table.\n"
      "--markdown prints the Table-2-like table alone as a Markdown table (with --paper, the\n"
      "paper's rows under TrajLab's as in the text), then the methods that cannot run.\n\n"
      "methods:\n" +
          ids,
      {{"--joint", "--methods"}, {"--json", "--paper", "--markdown"}},
      runCompare};
}

}  // namespace trajlab::cli
