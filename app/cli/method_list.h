#pragma once
// The methods a command plans: --methods id,id,… (every method when it is not given).

#include <vector>

#include "cli/args.h"
#include "plan/method_id.h"

namespace trajlab::cli {

// The methods of --methods, in the order listed; every method (table order) without it. An empty
// id (",," or a trailing comma) or an id listed twice is a UsageError, an unknown id an Error
// "unknown planner method 'x' (known: linear, cubic, …)".
std::vector<Method> methodList(const Args& args);

}  // namespace trajlab::cli
