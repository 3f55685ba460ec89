#include "io/comparison_markdown.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "common/error.h"
#include "io/comparison_file.h"
#include "metrics/limit_fit.h"
#include "metrics/metric_columns.h"
#include "metrics/paper_table2.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"

namespace trajlab {

namespace {

// A relative deviation as a whole percentage: "+3%".
std::string percent(double relative) {
  const double pct = 100.0 * relative;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.0f%%", pct);
  return buf;
}

}  // namespace

std::string limitCheckText(const LimitCheck& c) {
  const std::string unit = rateUnitDeg(c.kind);
  const std::string head = "θ" + std::to_string(c.joint + 1) + " " + rateKindName(c.kind) + ": ";
  const std::string largest =
      c.impulse ? std::string("impulse") : "largest " + fixedDecimals(radToDeg(c.largest), 2);
  const std::string when = !c.firstExceeded ? ""
                           : c.impulse
                               ? ", first at " + fixedDecimals(*c.firstExceeded, 4) + " s"
                               : ", first above at " + fixedDecimals(*c.firstExceeded, 4) + " s";
  return head + largest + ", limit " + fixedDecimals(radToDeg(c.limit), 2) + " " + unit + when;
}

std::string limitFitText(const Metrics& m) {
  const LimitFit fit = fitLimits(m);
  if (!fit.possible) return "none: " + fit.why;
  const std::string change = fixedDecimals(fit.cycleTimeChange, 4);
  return "×" + fixedDecimals(fit.scale, 4) + " (" + (fit.scale >= 1 ? "slower, +" : "faster, ") +
         change + " s of cycle time)";
}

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
  // The paper's columns, then the count of limits exceeded where limits are checked.
  std::vector<MetricId> columns(std::begin(kTable2Columns), std::end(kTable2Columns));
  if (anyLimitChecks(outcomes)) columns.push_back(MetricId::LimitsExceededCount);
  std::vector<std::string> header{"method"};
  for (MetricId id : columns) header.push_back(columnHeader(metricColumn(id)));
  ComparisonText text{TextTable(std::move(header))};
  TextTable& table = text.table;
  // Counts a paper cell: TrajLab's value against the paper's.
  const auto compared = [&](const PaperDeviation& d) {
    const double rel = std::abs(d.relative);
    ++text.paperCells;
    text.within5 += rel <= kPaperClose;
    text.within15 += rel <= kPaperNear;
    return percent(d.relative);
  };
  for (const MethodOutcome& o : outcomes) {
    const MethodInfo& info = methodInfo(o.method);
    if (!o.result) {
      table.add({std::string(info.name), "cannot run (below)"});
      continue;
    }
    const Metrics& m = o.result->metrics;
    const int j = shownJoint(joint, m);
    std::vector<std::string> cells{methodLabel(o.result->settings) +
                                   (joint == 0 ? " (θ" + std::to_string(j + 1) + ")" : "")};
    for (MetricId id : columns) {
      const MetricColumn& column = metricColumn(id);
      cells.push_back(isImpulse(column, m, j)
                          ? "δ(t)"
                          : fixedDecimals(columnValue(column, m, j), column.decimals));
    }
    table.add(cells);
    const std::optional<PaperRow> row = paperTable2(o.method);
    if (!options.paper || !row || joint != 2) continue;

    // The paper's row under ours, each cell with our deviation from it (ours: the finite part
    // where ours is δ(t)).
    const auto paperCell = [&](const MetricColumn& column) -> std::string {
      if (!column.paperColumn) return "";
      const PaperDeviation d = *paperDeviation(column, m, j, o.method);
      if (d.paperImpulse) return "δ(t)";
      return fixedDecimals(d.paper, column.decimals) + " " + compared(d);
    };
    std::vector<std::string> paperCells{"  paper (ours vs paper)"};
    for (MetricId id : columns) paperCells.push_back(paperCell(metricColumn(id)));
    table.add(paperCells);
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
