#include "io/text_table.h"

#include <algorithm>
#include <cstdio>

namespace trajlab {

namespace {

// The text of a Markdown cell: blanks around it dropped, '|' escaped.
std::string markdownCell(const std::string& text) {
  const size_t first = text.find_first_not_of(' ');
  const size_t last = text.find_last_not_of(' ');
  std::string cell;
  if (first == std::string::npos) return cell;
  for (char c : text.substr(first, last - first + 1))
    cell += c == '|' ? std::string("\\|") : std::string(1, c);
  return cell;
}

}  // namespace

size_t displayWidth(std::string_view text) {
  return static_cast<size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

void TextTable::print(std::ostream& out) const {
  std::vector<size_t> widths(header_.size(), 0);
  const auto measure = [&](const std::vector<std::string>& row) {
    for (size_t c = 0; c < row.size() && c < widths.size(); ++c)
      widths[c] = std::max(widths[c], displayWidth(row[c]));
  };
  measure(header_);
  for (const auto& row : rows_) measure(row);

  const auto line = [&](const std::vector<std::string>& row) {
    for (size_t c = 0; c < row.size() && c < widths.size(); ++c) {
      const std::string pad(widths[c] - displayWidth(row[c]), ' ');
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

void TextTable::printMarkdown(std::ostream& out) const {
  // The cells as Markdown, every row as wide as the header, and the widths they need.
  const auto cells = [&](const std::vector<std::string>& row) {
    std::vector<std::string> out(header_.size());
    for (size_t c = 0; c < row.size() && c < out.size(); ++c) out[c] = markdownCell(row[c]);
    return out;
  };
  std::vector<std::vector<std::string>> rows{cells(header_)};
  for (const auto& row : rows_) rows.push_back(cells(row));
  std::vector<size_t> widths(header_.size(), 3);  // "--:" at least
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], displayWidth(row[c]));

  // Header, alignment row, rows.
  const auto line = [&](const std::vector<std::string>& row) {
    for (size_t c = 0; c < row.size(); ++c) {
      const std::string pad(widths[c] - displayWidth(row[c]), ' ');
      out << "| " << (c ? pad + row[c] : row[c] + pad) << " ";
    }
    out << "|\n";
  };
  line(rows[0]);
  for (size_t c = 0; c < widths.size(); ++c)
    out << "|"
        << (c ? std::string(widths[c] + 1, '-') + ":" : ":" + std::string(widths[c] + 1, '-'));
  out << "|\n";
  for (size_t r = 1; r < rows.size(); ++r) line(rows[r]);
}

std::string fixedDecimals(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace trajlab
