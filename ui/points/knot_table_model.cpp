#include "points/knot_table_model.h"

#include "points/table_text.h"
#include "project/planning.h"

namespace trajlab {

KnotTableModel::KnotTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void KnotTableModel::setPlans(std::shared_ptr<const PlanSet> plans) {
  const auto count = [](const std::shared_ptr<const PlanSet>& p) {
    return p ? p->prepared.knots.time.size() : std::size_t{0};
  };
  const bool same = count(plans) == count(plans_);
  if (!same) beginResetModel();
  plans_ = std::move(plans);
  if (!same) return endResetModel();
  if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

int KnotTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !plans_ ? 0 : static_cast<int>(plans_->prepared.knots.time.size());
}

int KnotTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

double KnotTableModel::value(int row, int column) const {
  const KnotSet& knots = plans_->prepared.knots;
  const auto k = static_cast<std::size_t>(row);
  switch (column) {
    case Time:
      return knots.time[k];
    case X:
      return knots.point[k].x() * kCmPerM;
    case Y:
      return knots.point[k].y() * kCmPerM;
    case Theta1:
      return radToDeg(knots.q[k][0]);
    default:
      return radToDeg(knots.q[k][1]);
  }
}

QVariant KnotTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  switch (role) {
    case Qt::DisplayRole:
      return shownNumber(value(index.row(), index.column()));
    case Qt::EditRole:
      return copiedNumber(value(index.row(), index.column()));
    case ValueRole:
      return value(index.row(), index.column());
    case Qt::TextAlignmentRole:
      return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    default:
      return {};
  }
}

QVariant KnotTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return QString("P%1").arg(section);
  static const char* const labels[] = {"t [s]", "x [cm]", "y [cm]", "θ1 [°]", "θ2 [°]"};
  return tr(labels[section]);
}

}  // namespace trajlab
