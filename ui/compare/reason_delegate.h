#pragma once
// Draws why a row's method cannot run across a range of the row's columns (the value columns of a
// table), instead of merging its cells: each cell of the range draws its own background and the
// part of the text that falls on it, so that the text reads as one line whatever the columns'
// widths, and sorting or scrolling moves it with its row. Other cells are drawn as usual.

#include <QStyledItemDelegate>

class QTableView;

namespace trajlab {

class ReasonDelegate : public QStyledItemDelegate {
  Q_OBJECT
 public:
  // `reasonRole`: the text, on every column of a row whose method cannot run (empty otherwise);
  // written across the columns `first` … `last` of `view` (which the delegate is set on), in the
  // colour column `first` has (Qt::ForegroundRole).
  ReasonDelegate(QTableView* view, int reasonRole, int first, int last);

  void paint(QPainter* painter, const QStyleOptionViewItem& option,
             const QModelIndex& index) const override;

 protected:
  // A cell of the range shows no text of its own (nor asks for the width of one).
  void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override;

 private:
  bool inReason(const QModelIndex& index) const;

  QTableView* view_;
  int reasonRole_;
  int first_, last_;
};

}  // namespace trajlab
