#pragma once
// A plain-text table with a header row and right-aligned columns, as the CLI prints them, and the
// same table as Markdown.

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace trajlab {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  // The first column is left-aligned (names), the others right-aligned (numbers).
  void print(std::ostream& out) const;
  // The same as a Markdown (GitHub) table: "| a | b |", then "|:--|--:|" with the same
  // alignment, cells padded as in print(), short rows filled with empty cells, '|' in a cell as
  // "\|" and blanks around a cell dropped.
  void printMarkdown(std::ostream& out) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Display width in code points (the tables hold UTF-8 such as "θ1" and "…").
size_t displayWidth(std::string_view text);

// A number with a fixed count of decimals, as printf "%.*f": fixedDecimals(3.14159, 3) == "3.142".
std::string fixedDecimals(double value, int decimals);

}  // namespace trajlab
