#pragma once
// An operation count as a formula in the number of segments n and the evaluations per segment h,
// in the paper's form: for each operation, [(A + B·h)·n + C + D·h].

#include <optional>
#include <string>

#include "cost/op_counts.h"
#include "plan/method_id.h"

namespace trajlab {

// Coefficients are rational: a block of three segments costs the same every three segments, so
// its cost per segment may be a third of an integer (kept as a double, printed as a fraction).
struct LinearCount {
  double perSegment = 0;         // A: planning work per segment
  double perSegmentPerEval = 0;  // B: evaluation work per segment and evaluation
  double constant = 0;           // C: planning work once per path (ends)
  double constantPerEval = 0;    // D: evaluation work once per path, per evaluation

  // The count at n segments and h evaluations per segment (rounded to the integer it is).
  std::int64_t at(std::int64_t n, std::int64_t h) const;
  friend bool operator==(const LinearCount&, const LinearCount&) = default;
};

struct CostFormula {
  LinearCount add, mul, div, sqrt;  // a, m, d, t of the paper
  LinearCount cmp;                  // comparisons (TrajLab only; the paper does not count them)

  OpCounts at(std::int64_t n, std::int64_t h) const;
  // "[(6+3h)a + (10+6h)m + 1d]n" when there are no per-path constants, else per operation
  // "[(6+3h)n + 12 + 5h]a + …", as the paper prints them. Comparisons are not shown.
  std::string text() const;
  friend bool operator==(const CostFormula&, const CostFormula&) = default;
};

// The paper's own Table 1 formula, for the methods it lists.
std::optional<CostFormula> paperTable1(Method method);

// The MC68000L8 of the paper at 8 MHz: ADD 4 clocks, MUL 70, DIV 158, 125 ns a clock. Comparisons
// are counted as ADD (CMP takes as long); a square root — not in the paper — is taken as
// kSqrtClocks, a software routine of about 20 divisions (an assumption, stated in the output).
constexpr double kClockSeconds = 125e-9;
constexpr std::int64_t kAddClocks = 4, kMulClocks = 70, kDivClocks = 158, kSqrtClocks = 3200;
std::int64_t mc68000Clocks(const OpCounts& counts);
double mc68000Seconds(const OpCounts& counts);

}  // namespace trajlab
