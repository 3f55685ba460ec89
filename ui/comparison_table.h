#pragma once
// The paper's Table 2 for the current scenario, live: every method's path errors, velocities,
// accelerations, impulses and continuity, for a chosen joint and error definition. The first
// column picks the methods overlaid on the canvas and the plots; double-click makes a row current.

#include <QWidget>
#include <set>
#include <vector>

#include "pipeline/compare.h"

class QComboBox;
class QTableWidget;

namespace trajlab {

class ComparisonTable : public QWidget {
  Q_OBJECT
 public:
  explicit ComparisonTable(QWidget* parent = nullptr);

  void setOutcomes(const std::vector<MethodOutcome>& outcomes, Method current);
  std::vector<Method> overlay() const;  // in table order
  void setOverlay(const std::vector<Method>& methods);
  QTableWidget* table() const { return table_; }

 signals:
  void overlayChanged();
  void methodActivated(trajlab::Method method);

 private:
  void refill();

  std::vector<MethodOutcome> outcomes_;
  Method current_ = Method::Linear;
  std::set<Method> overlay_;
  QComboBox* joint_;
  QComboBox* definition_;
  QTableWidget* table_;
};

}  // namespace trajlab
