#pragma once
// The points dock's tables as text: a number as a cell shows it, a selection copied as
// tab-separated text with its header row, and text pasted from a spreadsheet read back into
// rows of fields (tab- or comma-separated, with or without a header line, a decimal point).

#include <QModelIndexList>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

class QAbstractItemModel;

namespace trajlab {

// The tables' lengths are in cm, as the window's controls show them (shared/display_units.h).
constexpr double kCmPerM = 100.0;

// A cell's number as shown: six significant digits ("20.6155").
QString shownNumber(double value);
// A cell's number as edited and copied: ten significant digits, enough to paste a copied table
// back unchanged to well below a micrometre, without the last bits of a unit conversion ("30",
// not "30.000000000000004").
QString copiedNumber(double value);
// A cell's text as a number (a decimal point, no thousands separators); none when it is not one
// or not finite.
std::optional<double> cellValue(const QString& text);

// The selected cells of `model` (any order), their EditRole text, as tab-separated lines: first the
// header of every column that has a selected cell, then a line per row that has one (empty fields
// where a row's cell in a copied column is not selected). Empty for no selection.
QString selectionAsTsv(const QAbstractItemModel& model, const QModelIndexList& selected);

// Text pasted from a spreadsheet: its rows of fields, trimmed, and each row's line in the text
// (counted from 1, for messages). Fields are tab-separated when any line has a tab, else
// comma-separated; empty lines are skipped; a first line whose first field is not a number is a
// header and skipped too.
struct PastedRows {
  std::vector<QStringList> rows;
  std::vector<int> lines;
};
PastedRows parsePastedRows(const QString& text);

}  // namespace trajlab
