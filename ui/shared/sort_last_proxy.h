#pragma once
// A table's sorting: by the number each cell holds under a sort role (not by its text), the rows
// that hold a text under a "last" role (a method that cannot run: why) after every other row in
// either order, so that reversing a column never brings them to the top. The rows are the
// source's own: a cell's value stays under its header and on its method's row whatever the order.

#include <QSortFilterProxyModel>

namespace trajlab {

class SortLastProxy : public QSortFilterProxyModel {
  Q_OBJECT
 public:
  // `sortRole`: the number (a double) a cell sorts by; a cell without one sorts after the numbers.
  // `lastRole`: a non-empty text there puts the row last.
  SortLastProxy(int sortRole, int lastRole, QObject* parent = nullptr);

 protected:
  bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;

 private:
  int lastRole_;
};

}  // namespace trajlab
