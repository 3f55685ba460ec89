// trajlab-cli compare: every method side by side, as the paper's Table 2 (and more).

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "cli/command.h"
#include "cli/method_list.h"
#include "cli/table.h"
#include "common/message_text.h"
#include "io/comparison_file.h"
#include "metrics/paper_table2.h"
#include "pipeline/compare.h"

namespace trajlab::cli {

namespace {

// "δ(t)" when the joint has velocity jumps, else the number.
std::string accCell(const JointMetrics& jm, double value) {
  return jm.impulseCount == 0 ? num(radToDeg(value), 2) : "δ(t)";
}

std::string deviation(double ours, double paper) {
  const double pct = 100.0 * (ours - paper) / paper;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.0f%%", pct);
  return buf;
}

// The joint a row shows: 0 or 1, or for --joint worse the one with the larger maximum
// time-synchronous path error.
int shownJoint(int joint, const Metrics& m) {
  if (joint != 0) return joint - 1;
  return m.joints[0].pathError.max > m.joints[1].pathError.max ? 0 : 1;
}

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
  const bool paper = args.has("--paper");
  const bool markdown = args.has("--markdown");

  // Table 2: the paper's time-synchronous path error, velocity and acceleration.
  if (!markdown)
    out << printable(scenario.name, 200) << ": " << online.size.segments
        << " segments, s = " << scenario.knots.s << ", " << num(online.size.duration, 4) << " s, "
        << (joint == 0 ? std::string("per method the joint with the larger path error")
                       : "joint θ" + std::to_string(joint))
        << "\nPath error: time-synchronous (the paper's definition). Accelerations: δ(t) marks\n"
           "velocity jumps (impulses); the mean includes them as Σ|Δv|/duration.\n\n";
  Table table({"method", "max err [deg]", "max err [cm]", "mean err [deg]", "mean err [cm]",
               "max vel [deg/s]", "mean vel [deg/s]", "max acc [deg/s²]", "mean acc [deg/s²]"});
  int agree5 = 0, agree15 = 0, cells = 0;
  for (const MethodOutcome& o : outcomes) {
    const MethodInfo& info = methodInfo(o.method);
    if (!o.result) {
      table.add({std::string(info.name), "cannot run (below)"});
      continue;
    }
    const Metrics& m = o.result->metrics;
    const int j = shownJoint(joint, m);
    const JointMetrics& jm = m.joints[j];
    const double ours[] = {radToDeg(jm.pathError.max),  100 * m.cartesianError.max,
                           radToDeg(jm.pathError.mean), 100 * m.cartesianError.mean,
                           radToDeg(jm.maxVel),         radToDeg(jm.meanVel)};
    const std::string label =
        methodLabel(o.result->settings) + (joint == 0 ? " (θ" + std::to_string(j + 1) + ")" : "");
    table.add({label, num(ours[0], 3), num(ours[1], 3), num(ours[2], 3), num(ours[3], 3),
               num(ours[4], 2), num(ours[5], 2), accCell(jm, jm.maxAcc),
               num(radToDeg(jm.meanAccInclImpulses), 2)});
    const std::optional<PaperRow> row = paperTable2(o.method);
    if (!paper || !row || joint != 2) continue;

    // The paper's row under ours, each cell with our deviation from it.
    const double theirs[] = {row->maxPathErrorDeg, row->maxPathErrorCm, row->meanPathErrorDeg,
                             row->meanPathErrorCm, row->maxVelDegS,     row->meanVelDegS};
    std::vector<std::string> cellsText{"  paper (ours vs paper)"};
    for (int c = 0; c < 6; ++c) {
      cellsText.push_back(num(theirs[c], c < 4 ? 3 : 2) + " " + deviation(ours[c], theirs[c]));
      const double rel = std::abs(ours[c] - theirs[c]) / theirs[c];
      ++cells;
      agree5 += rel <= 0.05;
      agree15 += rel <= 0.15;
    }
    const auto optCell = [&](const std::optional<double>& v, double mine) {
      if (!v) return std::string("δ(t)");
      const double rel = std::abs(mine - *v) / *v;
      ++cells;
      agree5 += rel <= 0.05;
      agree15 += rel <= 0.15;
      return num(*v, 2) + " " + deviation(mine, *v);
    };
    cellsText.push_back(optCell(row->maxAccDegS2, radToDeg(jm.maxAcc)));
    cellsText.push_back(optCell(row->meanAccDegS2, radToDeg(jm.meanAccInclImpulses)));
    table.add(cellsText);
  }
  // --markdown: that table alone, as Markdown, and a list of the methods that cannot run.
  if (markdown) {
    table.printMarkdown(out);
    bool first = true;
    for (const MethodOutcome& o : outcomes)
      if (!o.result)
        out << (std::exchange(first, false) ? "\n" : "") << "- " << methodInfo(o.method).name
            << " cannot run: " << o.error << "\n";
    return kOk;
  }
  table.print(out);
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
          << " of " << planned << " methods (up to " << num(radToDeg(worst), 3) << " deg): --joint "
          << other + 1 << " or --joint worse shows it.\n";
  }
  if (paper && joint == 2 && cells > 0)
    out << "\nAgreement with the paper's Table 2: " << agree5 << " of " << cells
        << " numeric cells within 5 %, " << agree15 << " within 15 %.\n"
        << "(paper-notes explains the cells no reading reproduces: the 3-3…3 and 3-2(3)…3 maximum\n"
           "accelerations, the mean-velocity column, and the 4-3-4 Cartesian entries.)\n";
  if (paper && joint != 2) out << "\n(The paper's Table 2 reports joint θ2 only.)\n";

  // Beyond Table 2: geometric error, jerk, impulses, continuity at the knots.
  out << "\nGeometric path error (distance to the nearest path point), jerk, impulses and the\n"
         "continuity class reached at each knot P0…Pn (against rest outside the path):\n\n";
  Table extra({"method", "geo max [deg]", "geo max [cm]", "geo mean [deg]", "geo mean [cm]",
               "max jerk [deg/s³]", "impulses", "continuity P0…Pn"});
  for (const MethodOutcome& o : outcomes) {
    if (!o.result) continue;
    const Metrics& m = o.result->metrics;
    const int j = shownJoint(joint, m);
    const JointMetrics& jm = m.joints[j];
    std::string continuity;
    for (Continuity c : m.continuity)
      continuity += std::string(continuity.empty() ? "" : " ") + continuityName(c);
    if (!m.listed)
      for (Continuity c : {Continuity::C0, Continuity::C1, Continuity::C2})
        continuity += std::string(continuity.empty() ? "" : ", ") + continuityName(c) + " ×" +
                      std::to_string(m.continuityCount[static_cast<int>(c)]);
    extra.add(
        {methodLabel(o.result->settings) + (joint == 0 ? " (θ" + std::to_string(j + 1) + ")" : ""),
         num(radToDeg(jm.geometricPathError.max), 3), num(100 * m.geometricCartesianError.max, 3),
         num(radToDeg(jm.geometricPathError.mean), 3), num(100 * m.geometricCartesianError.mean, 3),
         num(radToDeg(jm.maxJerk), 0), std::to_string(jm.impulseCount), continuity});
  }
  extra.print(out);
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
      "--markdown prints the Table-2-like table alone as a Markdown table (with --paper, the\n"
      "paper's rows under TrajLab's as in the text), then the methods that cannot run.\n\n"
      "methods:\n" +
          ids,
      {{"--joint", "--methods"}, {"--json", "--paper", "--markdown"}},
      runCompare};
}

}  // namespace trajlab::cli
