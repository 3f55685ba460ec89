#pragma once
// The comparison of methods as the Table-2-like text table `trajlab-cli compare` prints (plain
// text) and as Markdown (`compare --markdown`, the window's Markdown export): one joint's
// time-synchronous path error, velocity and acceleration per method, optionally the paper's own
// Table 2 row under each of TrajLab's. Units as the paper's table: deg, cm, deg/s, deg/s².

#include <string>
#include <vector>

#include "io/text_table.h"
#include "pipeline/compare.h"

namespace trajlab {

struct ComparisonTableOptions {
  // The joint a row shows: 1 (θ1) or 2 (θ2, the paper's); 0: per method the joint with the larger
  // maximum time-synchronous path error, named beside the method ("lspb (θ1)").
  int joint = 2;
  // The paper's row under each of TrajLab's, each cell with TrajLab's deviation from it (only
  // with joint 2: the paper reports θ2).
  bool paper = false;
};

struct ComparisonText {
  TextTable table;  // a row per method; "cannot run (below)" for a method without a result
  // How many of the paper's numeric cells the table compared, and how many of them TrajLab's
  // values meet within 5 % and 15 % (all 0 without ComparisonTableOptions::paper).
  int paperCells = 0, within5 = 0, within15 = 0;
};

// One exceeded limit in words: "θ2 velocity: largest 41.23, limit 40.00 deg/s, first above at
// 1.2345 s", "θ1 jerk: impulse, limit 5000.00 deg/s^3, first at 0.0000 s".
std::string limitCheckText(const LimitCheck& check);
// The time-scale fit in words: "×1.2345 (slower, +0.4567 s of cycle time)", "×0.8000 (faster,
// -0.2000 s of cycle time)", or "none: " and why no scale fits (metrics/limit_fit.h).
std::string limitFitText(const Metrics& metrics);

// The joint (0 or 1) a row of `metrics` shows for ComparisonTableOptions::joint `joint`.
int shownJoint(int joint, const Metrics& metrics);

// The table of `outcomes`; where the scenario sets robot.limits, a last column "limits": how many
// joint and kind limits each method exceeds. Throws Error "comparison table: joint = 3 must be 0
// (the worse), 1 or 2" for another joint.
ComparisonText comparisonText(const std::vector<MethodOutcome>& outcomes,
                              const ComparisonTableOptions& options);

// The table as Markdown, then the methods that cannot run as a list ("- 4-3-4… cannot run: …"),
// exactly what `trajlab-cli compare SCENARIO --markdown [--joint J] [--paper]` prints.
std::string comparisonMarkdown(const std::vector<MethodOutcome>& outcomes,
                               const ComparisonTableOptions& options);

}  // namespace trajlab
