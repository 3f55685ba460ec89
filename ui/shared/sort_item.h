#pragma once
// Table cells that sort by a number (kSortRole), not by their text: the tables of the comparison
// sort so. A cell without a number (a method that cannot run) sorts after every numbered one.

#include <QColor>
#include <QTableWidgetItem>

namespace trajlab {

inline constexpr int kSortRole = Qt::UserRole + 1;

class SortItem : public QTableWidgetItem {
 public:
  using QTableWidgetItem::QTableWidgetItem;
  bool operator<(const QTableWidgetItem& other) const override {
    const QVariant a = data(kSortRole), b = other.data(kSortRole);
    if (a.isValid() && b.isValid()) return a.toDouble() < b.toDouble();
    if (a.isValid() != b.isValid()) return a.isValid();
    return text() < other.text();
  }
};

// A right-aligned number cell: `text` shown, sorted by `sortKey`.
inline SortItem* numberCell(const QString& text, double sortKey) {
  auto* item = new SortItem(text);
  item->setData(kSortRole, sortKey);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

// Why a method has no values here, in red (the whole text also as the tooltip); no sort key, so
// it sorts after every numbered row.
inline SortItem* reasonCell(const QString& text) {
  auto* item = new SortItem(text);
  item->setForeground(QColor(150, 0, 30));
  item->setToolTip(text);
  return item;
}

}  // namespace trajlab
