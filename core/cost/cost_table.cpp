#include "cost/cost_table.h"

#include <algorithm>

#include "common/error.h"
#include "common/limits.h"
#include "knots/knot_set.h"
#include "path/path.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/planner_settings.h"

namespace trajlab {

CostTable costTable(const Scenario& scenario, int segments, int evaluations,
                    const std::vector<Method>& methods) {
  if (segments < 1 || segments > limits::kMaxCostSegments)
    throw Error("cost table: segments = " + std::to_string(segments) + " must be from 1 to " +
                std::to_string(limits::kMaxCostSegments));
  if (evaluations < 1)
    throw Error("cost table: evaluations per segment h = " + std::to_string(evaluations) +
                " must be at least 1");
  const Scara robot(scenario.robot.params());
  const Path path = scenario.path.build();
  // The scenario's path cut into any number of segments (its s and timing kept).
  const auto knotSetOf = [&](int n) {
    KnotSpec spec = scenario.knots;
    spec.mode = KnotSpec::Mode::Segments;
    spec.segments = n;
    return buildKnots(path, spec, scenario.timing, robot);
  };
  const KnotSource knots = [&](int n) { return jointKnotsOf(knotSetOf(n)); };
  const KnotSet actual = knotSetOf(segments);
  CostTable table{segments, evaluations, actual.segmentDuration(0), scenario.servoPeriod, {}};
  for (int i = 1; i < segments; ++i)
    table.shortestSegment_s = std::min(table.shortestSegment_s, actual.segmentDuration(i));

  for (Method method : methods) {
    PlannerSettings settings = scenario.planner;
    settings.method = method;
    CostRow row{
        measureCost(settings, segments, evaluations, knots), paperTable1(method), {}, {}, {}};
    row.total = row.cost.planning;
    row.total += row.cost.evaluation;
    // One servo step: the formula at h = 1 minus h = 0, per segment.
    const OpCounts perStep = row.cost.formula.at(segments, 1) - row.cost.formula.at(segments, 0);
    row.verdict = {mc68000Seconds(row.cost.planning) / segments, mc68000Seconds(perStep) / segments,
                   table.shortestSegment_s, scenario.servoPeriod};
    // The paper counts one joint: the SCARA needs twice that.
    if (row.paper) row.paperTotal = row.paper->at(segments, evaluations) * 2;
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string countsText(const OpCounts& c) {
  std::string s =
      std::to_string(c.add) + "a " + std::to_string(c.mul) + "m " + std::to_string(c.div) + "d";
  if (c.sqrt) s += " " + std::to_string(c.sqrt) + "t";
  return s;
}

}  // namespace trajlab
