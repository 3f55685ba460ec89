#include "shared/cell_table_model.h"

#include <QBrush>
#include <QFont>
#include <algorithm>

namespace trajlab {

CellTableModel::CellTableModel(int columns, QObject* parent)
    : QAbstractTableModel(parent),
      columns_(columns),
      labels_(static_cast<std::size_t>(columns)),
      toolTips_(static_cast<std::size_t>(columns)) {}

CellTableModel::Cell CellTableModel::numberCell(const QString& text, double sortKey) {
  return {.text = text, .sortKey = sortKey, .alignment = Qt::AlignRight | Qt::AlignVCenter};
}

CellTableModel::Cell CellTableModel::textCell(const QString& text) {
  return {.text = text, .sortKey = text};
}

void CellTableModel::setReason(Row& row, const QString& reason, int first, int last) {
  row.reason = reason;
  row.cells.resize(std::max(row.cells.size(), static_cast<std::size_t>(last) + 1));
  for (int c = first; c <= last; ++c) row.cells[static_cast<std::size_t>(c)] = {.toolTip = reason};
  Cell& shown = row.cells[static_cast<std::size_t>(first)];
  shown.text = reason;
  shown.foreground = QColor(150, 0, 30);
}

void CellTableModel::setHeader(int column, const QString& label, const QString& toolTip) {
  labels_.at(static_cast<std::size_t>(column)) = label;
  toolTips_.at(static_cast<std::size_t>(column)) = toolTip;
  emit headerDataChanged(Qt::Horizontal, column, column);
}

void CellTableModel::setRows(std::vector<Row> rows) {
  for (Row& row : rows) row.cells.resize(static_cast<std::size_t>(columns_));
  const bool sameRows = std::equal(rows.begin(), rows.end(), rows_.begin(), rows_.end(),
                                   [](const Row& a, const Row& b) { return a.method == b.method; });
  if (!sameRows) beginResetModel();
  rows_ = std::move(rows);
  if (!sameRows) return endResetModel();
  if (!rows_.empty()) emit dataChanged(index(0, 0), index(rowCount() - 1, columns_ - 1));
}

int CellTableModel::rowOf(Method method) const {
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r].method == method) return static_cast<int>(r);
  return -1;
}

int CellTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int CellTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : columns_;
}

QVariant CellTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount() || index.column() >= columns_) return {};
  const Row& r = row(index.row());
  const Cell& cell = r.cells[static_cast<std::size_t>(index.column())];
  switch (role) {
    case MethodRole:
      return static_cast<int>(r.method);
    case ReasonRole:
      return r.reason;
    case Qt::DisplayRole:
      return cell.text;
    case SortRole:
      return cell.sortKey;
    case Qt::ToolTipRole:
      return cell.toolTip.isEmpty() ? QVariant() : cell.toolTip;
    case Qt::TextAlignmentRole:
      return cell.alignment.toInt();
    case Qt::ForegroundRole:
      return cell.foreground.isValid() ? QBrush(cell.foreground) : QVariant();
    case Qt::BackgroundRole:
      return cell.background.isValid() ? QBrush(cell.background) : QVariant();
    case Qt::FontRole: {
      if (!cell.bold) return {};
      QFont font;
      font.setBold(true);
      return font;
    }
    default:
      return {};
  }
}

Qt::ItemFlags CellTableModel::flags(const QModelIndex& index) const {
  return index.isValid() ? Qt::ItemIsSelectable | Qt::ItemIsEnabled : Qt::NoItemFlags;
}

QVariant CellTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || section < 0 || section >= columns_) return {};
  const auto at = static_cast<std::size_t>(section);
  if (role == Qt::DisplayRole) return labels_[at];
  if (role == Qt::ToolTipRole && !toolTips_[at].isEmpty()) return toolTips_[at];
  return {};
}

}  // namespace trajlab
