#pragma once
// The knots of the shown plan as a read-only table, in the window's display units: a row per knot
// P0 … Pn with its time [s], point x, y [cm] and joint angles θ1, θ2 [°], from the plan set the
// other views show (project/planning.h); replaced when planning delivers a new one.

#include <QAbstractTableModel>
#include <memory>

namespace trajlab {

struct PlanSet;

class KnotTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column : int { Time, X, Y, Theta1, Theta2, ColumnCount };
  // The role of a cell's value as a number in its column's unit (display units).
  static constexpr int ValueRole = Qt::UserRole;

  explicit KnotTableModel(QObject* parent = nullptr);

  // Shows the knots of `plans` (null: none); in place when there are as many.
  void setPlans(std::shared_ptr<const PlanSet> plans);
  const std::shared_ptr<const PlanSet>& plans() const { return plans_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  double value(int row, int column) const;

  std::shared_ptr<const PlanSet> plans_;
};

}  // namespace trajlab
