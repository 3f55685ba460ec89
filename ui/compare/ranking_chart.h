#pragma once
// Table 2 as a ranking: the values of one of its columns as horizontal bars, best (smallest) at
// the top, the current method's bar darker, so that a ranking is seen, not read. It reads the
// numbers the table itself sorts by, so the chart and the table never disagree; a method that
// cannot run, or whose value is an impulse (δ(t)), has no bar and is named under the chart.

#include <QString>
#include <QWidget>
#include <utility>
#include <vector>

class QComboBox;
class QCustomPlot;
class QLabel;
class QTableWidget;

namespace trajlab {

class RankingChart : public QWidget {
  Q_OBJECT
 public:
  // One column a ranking can show: the table's column index and its title with the unit.
  struct Choice {
    int column;
    QString title;
  };

  // `choices`: the columns offered, the first shown at the start.
  RankingChart(std::vector<Choice> choices, QWidget* parent = nullptr);

  // Draws the chosen column of `table`: each row's text in `nameColumn`, the number under
  // `sortRole` in the chosen column (rows without a finite number get no bar), and the row whose
  // `nameColumn` item is bold as the current method.
  void showTable(const QTableWidget* table, int nameColumn, int sortRole);

  // The bars drawn, best first: (method, value) — for tests.
  const std::vector<std::pair<QString, double>>& bars() const { return bars_; }
  QCustomPlot* plot() const { return plot_; }
  QComboBox* columnChoice() const { return choice_; }

 private:
  void redraw();

  std::vector<Choice> choices_;
  QComboBox* choice_;
  QCustomPlot* plot_;
  QLabel* missing_;
  const QTableWidget* table_ = nullptr;
  int nameColumn_ = 0;
  int sortRole_ = 0;
  std::vector<std::pair<QString, double>> bars_;
};

}  // namespace trajlab
