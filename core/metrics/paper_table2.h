#pragma once
// The paper's own Table 2 (joint θ2, the Fig. 6 example), to show beside TrajLab's values. The
// rows are the methods' descriptors' (plan/method.h, PaperRow).

#include <optional>

#include "plan/method_info.h"

namespace trajlab {

// The paper's row for a method, or empty for the methods it does not list.
std::optional<PaperRow> paperTable2(Method method);

}  // namespace trajlab
