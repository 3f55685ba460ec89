#include "metrics/paper_table2.h"

#include <cmath>
#include <limits>

#include "metrics/metric_columns.h"
#include "plan/method_info.h"

namespace trajlab {

std::optional<PaperRow> paperTable2(Method method) {
  return methodInfo(method).paperTable2;
}

std::optional<PaperDeviation> paperDeviation(const MetricColumn& column, const Metrics& metrics,
                                             int joint, Method method) {
  const std::optional<PaperRow> row = paperTable2(method);
  if (!row || !column.paperColumn) return std::nullopt;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  // Ours: the cell's value (its finite part where it is δ(t)); the paper's as printed.
  PaperDeviation d;
  d.oursImpulse = isImpulse(column, metrics, joint);
  d.ours = columnValue(column, metrics, joint);
  const std::optional<double> paper = paperValue(column, *row);
  d.paperImpulse = !paper;
  d.paper = paper.value_or(kNaN);

  // The difference, and relative to the paper's (a paper's 0 met only by 0).
  d.difference = d.ours - d.paper;
  d.relative = d.paper != 0        ? d.difference / d.paper
               : d.difference == 0 ? 0.0
                                   : std::numeric_limits<double>::infinity();
  return d;
}

}  // namespace trajlab
