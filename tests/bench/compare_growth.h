#pragma once
// trajlab-bench's CompareGrowth benchmarks: how the per-knot time of measuring the methods on-line
// grows from 100 to 10 000 knots, per method and per stage (see bench_main.cpp's list).

namespace trajlab {

// Registers CompareGrowth/<method> for every method and CompareGrowth/stage:<stage> for each stage.
void registerCompareGrowth();

}  // namespace trajlab
