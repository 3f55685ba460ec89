#include "cli/table.h"

#include <algorithm>
#include <cstdio>

namespace trajlab::cli {

namespace {

// Display width in code points (the table holds UTF-8 such as "θ1" and "…").
size_t width(const std::string& s) {
  return static_cast<size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

void Table::print(std::ostream& out) const {
  std::vector<size_t> widths(header_.size(), 0);
  const auto measure = [&](const std::vector<std::string>& row) {
    for (size_t c = 0; c < row.size() && c < widths.size(); ++c)
      widths[c] = std::max(widths[c], width(row[c]));
  };
  measure(header_);
  for (const auto& row : rows_) measure(row);

  const auto line = [&](const std::vector<std::string>& row) {
    for (size_t c = 0; c < row.size() && c < widths.size(); ++c) {
      const std::string pad(widths[c] - width(row[c]), ' ');
      out << (c ? "  " : "") << (c ? pad + row[c] : row[c] + pad);
    }
    out << "\n";
  };
  line(header_);
  size_t total = 0;
  for (size_t w : widths) total += w;
  out << std::string(total + 2 * (widths.size() - 1), '-') << "\n";
  for (const auto& row : rows_) line(row);
}

std::string num(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace trajlab::cli
