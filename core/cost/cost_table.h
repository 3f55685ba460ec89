#pragma once
// The paper's Table 1 for a scenario: per method TrajLab's operation counts (planning and
// evaluation, both joints, counted on the scenario's own knots), the formula fitted to them, the
// paper's formula, the time on the paper's 8 MHz MC68000 and whether the 1989 controller could
// run it in real time at the scenario's servo period. `trajlab-cli cost` prints it; the window's
// Table 1 shows it.

#include <optional>
#include <string>
#include <vector>

#include "cost/method_cost.h"

namespace trajlab {

struct Scenario;

// What the 1989 controller could afford: the CPU load of planning and servo evaluation, both
// joints, on the MC68000.
struct RealTimeVerdict {
  double planPerSegment_s = 0;   // planning one segment, both joints [s]
  double evalStep_s = 0;         // one servo evaluation, both joints [s]
  double shortestSegment_s = 0;  // the scenario's shortest segment [s]
  double servoPeriod_s = 0;      // the scenario's servo period [s]

  // Planning each segment within the shortest one plus one evaluation every servo period, as a
  // fraction of the CPU (1 = 100 %).
  double load() const { return planPerSegment_s / shortestSegment_s + evalStep_s / servoPeriod_s; }
  bool affordable() const { return load() <= 1.0; }
  // The shortest servo period at which the load stays at 100 % [s].
  double fastestServo() const { return evalStep_s / (1.0 - planPerSegment_s / shortestSegment_s); }
};

// One method's row.
struct CostRow {
  MethodCost cost;                     // TrajLab's counts at n and h and the fitted formula
  std::optional<CostFormula> paper;    // the paper's Table 1 formula (one joint), if it lists it
  OpCounts total;                      // planning + evaluation, both joints
  std::optional<OpCounts> paperTotal;  // twice the paper's counts at n and h (the SCARA's 2 joints)
  RealTimeVerdict verdict;
};

struct CostTable {
  int segments = 0;              // n: the scenario's knot count
  int evaluations = 0;           // h: evaluations per segment
  double shortestSegment_s = 0;  // of the scenario's knots at n [s]
  double servoPeriod_s = 0;      // the scenario's [s]
  std::vector<CostRow> rows;     // one per method asked for, in that order
};

// Table 1 of `scenario` (knots.mode Segments or Vertices: its path cut into n = `segments`
// segments with its s and timing, whatever the mode; resolve a Deviation spec first) for
// `methods`, each with the scenario's planner settings, h = `evaluations` per segment. Throws
// Error for segments outside 1 … limits::kMaxCostSegments or evaluations below 1 (naming the
// value and the range), and what the path, knots or planner refuse.
CostTable costTable(const Scenario& scenario, int segments, int evaluations,
                    const std::vector<Method>& methods);

// "123a 45m 6d", with " 2t" when there are square roots (comparisons not shown).
std::string countsText(const OpCounts& counts);

}  // namespace trajlab
