#pragma once
// Waiting until a deadline on the steady clock, in the milliseconds the blocking calls take.

#include <algorithm>
#include <chrono>

namespace trajlab {

using Clock = std::chrono::steady_clock;

// Milliseconds left until `deadline` [ms], at least 0.
inline int msLeft(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::max<long long>(0, left.count()));
}

}  // namespace trajlab
