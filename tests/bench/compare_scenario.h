#pragma once
// The scenarios trajlab-bench compares the methods on: the paper example, or a taught path.

#include "scenario/scenario.h"

namespace trajlab {

// The paper example (knots = 0), or a taught wave of `knots` vertices (knots at the vertices,
// 20 ms a segment): 20 periods of 2 cm amplitude over 0.5 m, whatever the knot count, so that more
// knots make the same path denser and the motion longer (20 ms a knot).
Scenario compareScenario(int knots);

}  // namespace trajlab
