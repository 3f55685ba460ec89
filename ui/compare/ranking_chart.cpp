#include "compare/ranking_chart.h"

#include <qcustomplot.h>

#include <QAbstractItemModel>
#include <QComboBox>
#include <QFont>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace trajlab {

RankingChart::RankingChart(std::vector<Choice> choices, QWidget* parent)
    : QWidget(parent),
      choices_(std::move(choices)),
      choice_(new QComboBox(this)),
      plot_(new QCustomPlot(this)),
      missing_(new QLabel(this)) {
  for (const Choice& c : choices_) choice_->addItem(c.title);
  missing_->setWordWrap(true);
  missing_->setStyleSheet("color: rgb(110, 110, 120);");
  plot_->setMinimumSize(180, 120);
  plot_->yAxis->setTickLabelFont(font());
  plot_->xAxis->setTickLabelFont(font());
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(choice_);
  layout->addWidget(plot_, 1);
  layout->addWidget(missing_);
  connect(choice_, &QComboBox::currentIndexChanged, this, &RankingChart::redraw);
}

void RankingChart::setModel(const QAbstractItemModel* model, int nameColumn, int sortRole) {
  if (model_) disconnect(model_, nullptr, this, nullptr);
  model_ = model;
  nameColumn_ = nameColumn;
  sortRole_ = sortRole;
  // Every change of the model redraws the chart.
  connect(model_, &QAbstractItemModel::modelReset, this, &RankingChart::redraw);
  connect(model_, &QAbstractItemModel::layoutChanged, this, &RankingChart::redraw);
  connect(model_, &QAbstractItemModel::dataChanged, this, &RankingChart::redraw);
  connect(model_, &QAbstractItemModel::rowsInserted, this, &RankingChart::redraw);
  connect(model_, &QAbstractItemModel::rowsRemoved, this, &RankingChart::redraw);
  connect(model_, &QObject::destroyed, this, [this] {
    model_ = nullptr;
    redraw();
  });
  redraw();
}

void RankingChart::redraw() {
  bars_.clear();
  valueLabels_.clear();
  plot_->clearPlottables();
  plot_->clearItems();
  if (!model_ || choice_->currentIndex() < 0) return plot_->replot();
  const Choice& choice = choices_[static_cast<std::size_t>(choice_->currentIndex())];
  const int column = choice.column;

  // The values the table sorts by; the rows without one are named below.
  QStringList without;
  QString current;
  for (int row = 0; row < model_->rowCount(); ++row) {
    const QModelIndex name = model_->index(row, nameColumn_);
    const QModelIndex cell = model_->index(row, column);
    const QString text = name.data().toString();
    if (name.data(Qt::FontRole).value<QFont>().bold()) current = text;
    const QVariant key = cell.data(sortRole_);
    bool number = false;
    const double v = key.isValid() ? key.toDouble(&number) : 0;
    if (number && std::isfinite(v) && !cell.data().toString().isEmpty()) {
      bars_.push_back({text, v});
    } else {
      without << text;
    }
  }
  std::stable_sort(bars_.begin(), bars_.end(),
                   [](const auto& a, const auto& b) { return a.second < b.second; });

  // Best at the top: the first bar on the highest key.
  QVector<double> keys, values, currentKey, currentValue;
  QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
  const int n = static_cast<int>(bars_.size());
  for (int i = 0; i < n; ++i) {
    const double key = n - i;
    ticker->addTick(key, bars_[static_cast<std::size_t>(i)].first);
    if (bars_[static_cast<std::size_t>(i)].first == current) {
      currentKey << key;
      currentValue << bars_[static_cast<std::size_t>(i)].second;
    } else {
      keys << key;
      values << bars_[static_cast<std::size_t>(i)].second;
    }
  }
  const auto addBars = [&](const QVector<double>& k, const QVector<double>& v, QColor colour) {
    auto* bars = new QCPBars(plot_->yAxis, plot_->xAxis);
    bars->setWidth(0.7);
    bars->setPen(Qt::NoPen);
    bars->setBrush(colour);
    bars->setData(k, v, true);
  };
  addBars(keys, values, QColor(120, 150, 200));
  addBars(currentKey, currentValue, QColor(40, 70, 140));
  // The value at the end of each bar, as the table writes it (the column's decimals).
  for (int i = 0; i < n; ++i) {
    const double value = bars_[static_cast<std::size_t>(i)].second;
    auto* label = new QCPItemText(plot_);
    label->position->setAxes(plot_->xAxis, plot_->yAxis);
    label->position->setCoords(value, n - i);
    label->setPositionAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    label->setPadding(QMargins(4, 0, 0, 0));
    label->setFont(font());
    label->setText(QString::number(value, 'f', choice.decimals));
    valueLabels_ << label->text();
  }
  plot_->yAxis->setTicker(ticker);
  plot_->yAxis->setRange(0.4, n + 0.6);
  plot_->yAxis->grid()->setVisible(false);
  const double top = n > 0 ? bars_.back().second : 1;
  plot_->xAxis->setRange(0, top > 0 ? 1.3 * top : 1);  // room for the longest bar's value
  plot_->xAxis->setLabel(choice_->currentText());
  missing_->setText(without.isEmpty()
                        ? QString()
                        : tr("no bar: %1 (cannot run, or δ(t))").arg(without.join(", ")));
  missing_->setVisible(!without.isEmpty());
  plot_->replot();
}

}  // namespace trajlab
