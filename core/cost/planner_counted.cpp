// The planner on the operation-counting number type, compiled once, here.
#include "cost/counted.h"
#include "plan/batch.h"
#include "plan/planner_settings.h"

namespace trajlab {

template class OnlinePlanner<Counted>;
template std::vector<Piece<Counted>> planBatch(const PlannerSettings&,
                                               const std::vector<JointKnot<Counted>>&);

}  // namespace trajlab
