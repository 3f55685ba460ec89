#include "cost/cost_formula.h"

#include <cmath>

namespace trajlab {

std::int64_t LinearCount::at(std::int64_t n, std::int64_t h) const {
  const double v =
      (perSegment + perSegmentPerEval * static_cast<double>(h)) * static_cast<double>(n) +
      constant + constantPerEval * static_cast<double>(h);
  return std::llround(v);
}

namespace {

// "7", "101/3": the smallest denominator up to 12 that makes the value an integer.
std::string rational(double value) {
  for (int den = 1; den <= 12; ++den) {
    const double num = value * den;
    if (std::abs(num - std::round(num)) < 1e-9) {
      const std::string n = std::to_string(std::llround(num));
      return den == 1 ? n : n + "/" + std::to_string(den);
    }
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", value);
  return buf;
}

std::string term(double value, const char* unit, bool first) {
  if (value == 0) return "";
  std::string s = value < 0 ? "-" : (first ? "" : "+");
  const double mag = std::abs(value);
  if (!*unit) return s + rational(mag);
  if (mag == 1) return s + unit;
  // A fraction carries its unit in the numerator: "25h/3".
  const std::string r = rational(mag);
  const size_t slash = r.find('/');
  return slash == std::string::npos ? s + r + unit
                                    : s + r.substr(0, slash) + unit + r.substr(slash);
}

// "A+Bh" (or "A", "Bh", "0").
std::string sum(double a, double b) {
  std::string s = term(a, "", true);
  s += term(b, "h", s.empty());
  return s.empty() ? "0" : s;
}

bool hasConstants(const LinearCount& c) {
  return c.constant != 0 || c.constantPerEval != 0;
}

}  // namespace

OpCounts CostFormula::at(std::int64_t n, std::int64_t h) const {
  OpCounts c;
  c.add = add.at(n, h);
  c.mul = mul.at(n, h);
  c.div = div.at(n, h);
  c.sqrt = sqrt.at(n, h);
  c.cmp = cmp.at(n, h);
  return c;
}

std::string CostFormula::text() const {
  const std::pair<const LinearCount*, const char*> ops[] = {
      {&add, "a"}, {&mul, "m"}, {&div, "d"}, {&sqrt, "t"}};
  const bool constants =
      hasConstants(add) || hasConstants(mul) || hasConstants(div) || hasConstants(sqrt);
  std::string s;
  for (const auto& [count, unit] : ops) {
    if (count->perSegment == 0 && count->perSegmentPerEval == 0 && !hasConstants(*count)) continue;
    if (!s.empty()) s += " + ";
    if (!constants) {
      const bool bare = count->perSegmentPerEval == 0 || count->perSegment == 0;
      const std::string coefficient = sum(count->perSegment, count->perSegmentPerEval);
      s += (bare ? coefficient : "(" + coefficient + ")") + unit;
      continue;
    }
    // [(A+Bh)n + C + Dh]u
    std::string inner;
    if (count->perSegment && count->perSegmentPerEval)
      inner = "(" + sum(count->perSegment, count->perSegmentPerEval) + ")n";
    else if (count->perSegment)
      inner = term(count->perSegment, "n", true);
    else if (count->perSegmentPerEval)
      inner = term(count->perSegmentPerEval, "hn", true);
    if (count->constant) inner += term(count->constant, "", inner.empty());
    if (count->constantPerEval) inner += term(count->constantPerEval, "h", inner.empty());
    s += "[" + inner + "]" + unit;
  }
  if (s.empty()) return "0";
  return constants ? s : "[" + s + "]n";
}

std::optional<CostFormula> paperTable1(Method method) {
  // Table 1 of the paper, transcribed: per operation {A, B, C, D} of [(A + B·h)n + C + D·h].
  const auto f = [](LinearCount a, LinearCount m, LinearCount d) {
    CostFormula c;
    c.add = a, c.mul = m, c.div = d;
    return c;
  };
  switch (method) {
    case Method::Linear:
      return f({1, 0, 0, 0}, {}, {});
    case Method::Cubic:
      return f({6, 3, 0, 0}, {10, 6, 0, 0}, {1, 0, 0, 0});
    case Method::CubicQuarticEnds:
      return f({6, 3, 12, 5}, {10, 6, 32, 14}, {1, 0, 6, 0});
    case Method::Overlapped:
      return f({7, 3, 0, 0}, {14, 6, 0, 0}, {4, 0, 0, 0});
    case Method::OverlappedQuarticEnds:
      return f({7, 3, 14, 2}, {14, 6, 37, 8}, {4, 0, 1, 0});
    case Method::Block434:
      return f({14, 4, 0, 0}, {23, 9, 0, 0}, {9, 0, 0, 0});
    case Method::Block353:
      return f({9, 4, 0, 0}, {20, 9, 0, 0}, {2, 0, 0, 0});
    case Method::Lspb:
      return f({9, 2, 0, 0}, {9, 3, 0, 0}, {5, 0, 0, 0});
    default:
      return std::nullopt;
  }
}

std::int64_t mc68000Clocks(const OpCounts& c) {
  return (c.add + c.cmp) * kAddClocks + c.mul * kMulClocks + c.div * kDivClocks +
         c.sqrt * kSqrtClocks;
}

double mc68000Seconds(const OpCounts& counts) {
  return static_cast<double>(mc68000Clocks(counts)) * kClockSeconds;
}

}  // namespace trajlab
