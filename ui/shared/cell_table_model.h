#pragma once
// A table model of cells computed when the table is filled: a row per method, each cell its
// text, the number (or text) it sorts by and how it looks, and per row why its method cannot run
// (empty when it ran). The comparison's tables (Table 2, Table 1, knots for an accuracy) are such
// models, shown through a SortLastProxy in a QTableView with a ReasonDelegate.

#include <QAbstractTableModel>
#include <QColor>
#include <QString>
#include <vector>

#include "plan/method_id.h"

namespace trajlab {

class CellTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Role : int {
    MethodRole = Qt::UserRole,  // the row's Method (as an int), on every column
    SortRole,                   // what the cell sorts by: a double, or a text; none sorts last
    ReasonRole,                 // why the row's method cannot run, on every column; empty: it ran
  };
  // One cell.
  struct Cell {
    QString text{};
    QVariant sortKey{};  // a double (or a QString); invalid: none
    QString toolTip{};
    QColor foreground{};  // invalid: the view's
    QColor background{};  // invalid: the view's
    Qt::Alignment alignment = Qt::AlignLeft | Qt::AlignVCenter;
    bool bold = false;
  };
  // One method's row: a cell per column.
  struct Row {
    Method method{};
    QString reason;  // non-empty: the method cannot run here
    std::vector<Cell> cells;
  };

  explicit CellTableModel(int columns, QObject* parent = nullptr);

  // A right-aligned number cell: `text` shown, sorted by `sortKey`.
  static Cell numberCell(const QString& text, double sortKey);
  // A cell that sorts as its text.
  static Cell textCell(const QString& text);
  // Marks `row` as a method's that cannot run: `reason` as its ReasonRole, in red in column
  // `first` (a ReasonDelegate writes it across the columns after) and as the tooltip of the
  // columns `first` … `last`, which keep no value.
  static void setReason(Row& row, const QString& reason, int first, int last);

  // The header of `column`: its label and tooltip.
  void setHeader(int column, const QString& label, const QString& toolTip = {});
  // Shows `rows`: in place (dataChanged) when they are the same methods in the same order, so
  // that a view keeps its selection and scroll position; otherwise a reset.
  void setRows(std::vector<Row> rows);
  const Row& row(int row) const { return rows_.at(static_cast<std::size_t>(row)); }
  // The row of `method`, -1 for none.
  int rowOf(Method method) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  int columns_;
  std::vector<QString> labels_, toolTips_;
  std::vector<Row> rows_;
};

}  // namespace trajlab
