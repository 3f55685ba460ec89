#pragma once
// The whole path at once: a thin loop over OnlinePlanner (one implementation, not two).

#include <vector>

#include "plan/online_planner.h"
#include "plan/planner_settings.h"

namespace trajlab {

// Plans knots P_0 … P_n (times strictly increasing); throws Error as OnlinePlanner does.
template <class T>
std::vector<Piece<T>> planBatch(const PlannerSettings& settings,
                                const std::vector<JointKnot<T>>& knots) {
  const int segments = knots.empty() ? 0 : static_cast<int>(knots.size()) - 1;
  OnlinePlanner<T> planner(settings, segments);
  std::vector<Piece<T>> pieces;
  for (const JointKnot<T>& knot : knots) {
    planner.push(knot);
    while (planner.hasPiece()) pieces.push_back(planner.popPiece());
  }
  planner.finish();
  while (planner.hasPiece()) pieces.push_back(planner.popPiece());
  return pieces;
}

extern template std::vector<Piece<double>> planBatch(const PlannerSettings&,
                                                     const std::vector<JointKnot<double>>&);

}  // namespace trajlab
