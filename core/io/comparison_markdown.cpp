#include "io/comparison_markdown.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "common/error.h"
#include "metrics/paper_table2.h"

namespace trajlab {

namespace {

// "δ(t)" when the joint has velocity jumps, else the number.
std::string accCell(const JointMetrics& jm, double value) {
  return jm.impulseCount == 0 ? fixedDecimals(radToDeg(value), 2) : "δ(t)";
}

std::string deviation(double ours, double paper) {
  const double pct = 100.0 * (ours - paper) / paper;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.0f%%", pct);
  return buf;
}

}  // namespace

int shownJoint(int joint, const Metrics& m) {
  if (joint != 0) return joint - 1;
  return m.joints[0].pathError.max > m.joints[1].pathError.max ? 0 : 1;
}

ComparisonText comparisonText(const std::vector<MethodOutcome>& outcomes,
                              const ComparisonTableOptions& options) {
  const int joint = options.joint;
  if (joint < 0 || joint > 2)
    throw Error("comparison table: joint = " + std::to_string(joint) +
                " must be 0 (the worse), 1 or 2");
  ComparisonText text{
      TextTable({"method", "max err [deg]", "max err [cm]", "mean err [deg]", "mean err [cm]",
                 "max vel [deg/s]", "mean vel [deg/s]", "max acc [deg/s²]", "mean acc [deg/s²]"})};
  TextTable& table = text.table;
  // Counts a paper cell: TrajLab's value against the paper's.
  const auto compared = [&](double ours, double theirs) {
    const double rel = std::abs(ours - theirs) / theirs;
    ++text.paperCells;
    text.within5 += rel <= 0.05;
    text.within15 += rel <= 0.15;
    return deviation(ours, theirs);
  };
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
    table.add({label, fixedDecimals(ours[0], 3), fixedDecimals(ours[1], 3),
               fixedDecimals(ours[2], 3), fixedDecimals(ours[3], 3), fixedDecimals(ours[4], 2),
               fixedDecimals(ours[5], 2), accCell(jm, jm.maxAcc),
               fixedDecimals(radToDeg(jm.meanAccInclImpulses), 2)});
    const std::optional<PaperRow> row = paperTable2(o.method);
    if (!options.paper || !row || joint != 2) continue;

    // The paper's row under ours, each cell with our deviation from it.
    const double theirs[] = {row->maxPathErrorDeg, row->maxPathErrorCm, row->meanPathErrorDeg,
                             row->meanPathErrorCm, row->maxVelDegS,     row->meanVelDegS};
    std::vector<std::string> cells{"  paper (ours vs paper)"};
    for (int c = 0; c < 6; ++c)
      cells.push_back(fixedDecimals(theirs[c], c < 4 ? 3 : 2) + " " + compared(ours[c], theirs[c]));
    const auto optCell = [&](const std::optional<double>& v, double mine) {
      if (!v) return std::string("δ(t)");
      return fixedDecimals(*v, 2) + " " + compared(mine, *v);
    };
    cells.push_back(optCell(row->maxAccDegS2, radToDeg(jm.maxAcc)));
    cells.push_back(optCell(row->meanAccDegS2, radToDeg(jm.meanAccInclImpulses)));
    table.add(cells);
  }
  return text;
}

std::string comparisonMarkdown(const std::vector<MethodOutcome>& outcomes,
                               const ComparisonTableOptions& options) {
  std::ostringstream out;
  comparisonText(outcomes, options).table.printMarkdown(out);
  bool first = true;
  for (const MethodOutcome& o : outcomes)
    if (!o.result)
      out << (std::exchange(first, false) ? "\n" : "") << "- " << methodInfo(o.method).name
          << " cannot run: " << o.error << "\n";
  return out.str();
}

}  // namespace trajlab
