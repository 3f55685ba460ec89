#pragma once
// Table 2 as a ranking: the values of one of its columns as horizontal bars, best (smallest) at
// the top, the current method's bar darker, so that a ranking is seen, not read. It observes the
// table's model and reads the numbers the table itself sorts by, so the chart and the table never
// disagree; a method that cannot run, or whose value is an impulse (δ(t)), has no bar and is named
// under the chart. Each bar carries its value at its end, with the column's decimals.

#include <QString>
#include <QStringList>
#include <QWidget>
#include <utility>
#include <vector>

class QComboBox;
class QCustomPlot;
class QAbstractItemModel;
class QLabel;

namespace trajlab {

class RankingChart : public QWidget {
  Q_OBJECT
 public:
  // One column a ranking can show: the model's column index, its title with the unit and the
  // decimals its values are written with (the metric column schema's window decimals).
  struct Choice {
    int column;
    QString title;
    int decimals;
  };

  // `choices`: the columns offered, the first shown at the start.
  RankingChart(std::vector<Choice> choices, QWidget* parent = nullptr);

  // Draws the chosen column of `model`, again whenever it changes (dataChanged, modelReset,
  // layoutChanged, rows inserted or removed): each row's text in `nameColumn`, the number under
  // `sortRole` in the chosen column (rows without a finite number get no bar), and the row whose
  // `nameColumn` cell is bold (Qt::FontRole) as the current method.
  void setModel(const QAbstractItemModel* model, int nameColumn, int sortRole);

  // The bars drawn, best first: (method, value) — for tests.
  const std::vector<std::pair<QString, double>>& bars() const { return bars_; }
  // The value written on each bar, in the order of bars().
  const QStringList& valueLabels() const { return valueLabels_; }
  QCustomPlot* plot() const { return plot_; }
  QComboBox* columnChoice() const { return choice_; }

 private:
  void redraw();

  std::vector<Choice> choices_;
  QComboBox* choice_;
  QCustomPlot* plot_;
  QLabel* missing_;
  const QAbstractItemModel* model_ = nullptr;
  int nameColumn_ = 0;
  int sortRole_ = 0;
  std::vector<std::pair<QString, double>> bars_;
  QStringList valueLabels_;
};

}  // namespace trajlab
