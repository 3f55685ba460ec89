// The double planner is compiled once, here.
#include "plan/batch.h"
#include "plan/planner_settings.h"

namespace trajlab {

template class OnlinePlanner<double>;
template std::vector<Piece<double>> planBatch(const PlannerSettings&,
                                              const std::vector<JointKnot<double>>&);

}  // namespace trajlab
