#include "cost/cost_formula.h"
#include "plan/method_info.h"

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
  // The descriptor's transcription of Table 1: per operation {A, B, C, D}.
  const std::optional<PaperCostRow>& row = methodInfo(method).paperTable1;
  if (!row) return std::nullopt;
  const auto count = [](const std::array<double, 4>& c) {
    return LinearCount{c[0], c[1], c[2], c[3]};
  };
  CostFormula f;
  f.add = count(row->add), f.mul = count(row->mul), f.div = count(row->div);
  return f;
}

std::int64_t mc68000Clocks(const OpCounts& c) {
  return (c.add + c.cmp) * kAddClocks + c.mul * kMulClocks + c.div * kDivClocks +
         c.sqrt * kSqrtClocks;
}

double mc68000Seconds(const OpCounts& counts) {
  return static_cast<double>(mc68000Clocks(counts)) * kClockSeconds;
}

}  // namespace trajlab
