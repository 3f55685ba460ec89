#pragma once
// Arithmetic operation counts, in the paper's categories (Table 1): additions (a), multiplications
// (m), divisions (d), transcendental calls (t), plus comparisons, which the paper does not count.

#include <cstdint>

namespace trajlab {

struct OpCounts {
  std::int64_t add = 0;   // additions, subtractions and negations (a)
  std::int64_t mul = 0;   // multiplications (m)
  std::int64_t div = 0;   // divisions (d)
  std::int64_t sqrt = 0;  // square roots and other transcendental calls (t)
  std::int64_t cmp = 0;   // comparisons (not in the paper's table)

  OpCounts& operator+=(const OpCounts& o) {
    add += o.add, mul += o.mul, div += o.div, sqrt += o.sqrt, cmp += o.cmp;
    return *this;
  }
  friend OpCounts operator-(OpCounts a, const OpCounts& b) {
    a.add -= b.add, a.mul -= b.mul, a.div -= b.div, a.sqrt -= b.sqrt, a.cmp -= b.cmp;
    return a;
  }
  friend OpCounts operator*(OpCounts a, std::int64_t k) {
    a.add *= k, a.mul *= k, a.div *= k, a.sqrt *= k, a.cmp *= k;
    return a;
  }
  friend bool operator==(const OpCounts&, const OpCounts&) = default;
};

}  // namespace trajlab
