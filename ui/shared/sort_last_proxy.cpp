#include "shared/sort_last_proxy.h"

namespace trajlab {

SortLastProxy::SortLastProxy(int sortRole, int lastRole, QObject* parent)
    : QSortFilterProxyModel(parent), lastRole_(lastRole) {
  setSortRole(sortRole);
}

bool SortLastProxy::lessThan(const QModelIndex& left, const QModelIndex& right) const {
  const bool leftLast = !left.data(lastRole_).toString().isEmpty();
  const bool rightLast = !right.data(lastRole_).toString().isEmpty();
  // A descending sort asks lessThan(right, left): the rows to put last then answer "less".
  if (leftLast != rightLast) return sortOrder() == Qt::AscendingOrder ? rightLast : leftLast;
  if (leftLast) return false;  // among themselves: in the source's order (the sort is stable)
  return QSortFilterProxyModel::lessThan(left, right);
}

}  // namespace trajlab
