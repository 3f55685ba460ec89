#include "comparison_table.h"
#include "method_text.h"
#include "plan/method.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>

#include "palette.h"

namespace trajlab {

namespace {

constexpr double kCm = 100.0;

enum Column {
  Show,
  Name,
  ErrMax,
  ErrMean,
  CartMax,
  CartMean,
  VelMax,
  AccMax,
  AccMean,
  Impulses,
  Smooth,
  About,
  ColumnCount
};

QTableWidgetItem* number(double v, int decimals) {
  auto* item = new QTableWidgetItem(QString::number(v, 'f', decimals));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

ComparisonTable::ComparisonTable(QWidget* parent)
    : QWidget(parent),
      joint_(new QComboBox(this)),
      definition_(new QComboBox(this)),
      table_(new QTableWidget(this)) {
  joint_->addItems({tr("joint θ1"), tr("joint θ2 (the paper's)")});
  joint_->setCurrentIndex(1);
  joint_->setToolTip(tr("Which joint's errors, velocities and accelerations the table shows"));
  definition_->addItems(
      {tr("time-synchronous error (the paper's)"), tr("geometric error (distance to the path)")});
  definition_->setToolTip(
      tr("Time-synchronous: against the desired point moving along the path through the "
         "knot times.\nGeometric: against the nearest point of the path."));
  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Table 2 for"), this));
  controls->addWidget(joint_);
  controls->addWidget(definition_);
  controls->addStretch(1);
  controls->addWidget(
      new QLabel(tr("✓ = overlay on canvas and plots · double-click = make current"), this));

  table_->setColumnCount(ColumnCount);
  table_->setHorizontalHeaderLabels(
      {tr("show"), tr("method"), tr("path err\nmax [°]"), tr("path err\nmean [°]"),
       tr("Cartesian\nmax [cm]"), tr("Cartesian\nmean [cm]"), tr("max |θ̇|\n[°/s]"),
       tr("max |θ̈|\n[°/s²]"), tr("mean |θ̈| incl. δ\n[°/s²]"), tr("impulses\nδ"),
       tr("weakest\nknot"), tr("about the method")});
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setAlternatingRowColors(true);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(controls);
  layout->addWidget(table_);

  connect(joint_, &QComboBox::currentIndexChanged, this, &ComparisonTable::refill);
  connect(definition_, &QComboBox::currentIndexChanged, this, &ComparisonTable::refill);
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (item->column() != Show) return;
    const auto m = static_cast<Method>(item->data(Qt::UserRole).toInt());
    if (item->checkState() == Qt::Checked)
      overlay_.insert(m);
    else
      overlay_.erase(m);
    emit overlayChanged();
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    if (row < static_cast<int>(outcomes_.size())) emit methodActivated(outcomes_[row].method);
  });
}

void ComparisonTable::setOutcomes(const std::vector<MethodOutcome>& outcomes, Method current) {
  outcomes_ = outcomes;
  current_ = current;
  refill();
}

std::vector<Method> ComparisonTable::overlay() const {
  std::vector<Method> methods;
  for (const MethodInfo& info : allMethods())
    if (overlay_.count(info.method)) methods.push_back(info.method);
  return methods;
}

void ComparisonTable::setOverlay(const std::vector<Method>& methods) {
  overlay_ = std::set<Method>(methods.begin(), methods.end());
  refill();
}

void ComparisonTable::refill() {
  const QSignalBlocker block(table_);
  const int j = joint_->currentIndex();
  const bool geometric = definition_->currentIndex() == 1;
  table_->setRowCount(static_cast<int>(outcomes_.size()));
  for (int row = 0; row < static_cast<int>(outcomes_.size()); ++row) {
    const MethodOutcome& o = outcomes_[row];
    auto* show = new QTableWidgetItem;
    show->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
    show->setCheckState(overlay_.count(o.method) ? Qt::Checked : Qt::Unchecked);
    show->setData(Qt::UserRole, static_cast<int>(o.method));
    show->setData(Qt::DecorationRole, methodColor(o.method));
    table_->setItem(row, Show, show);
    auto* nameItem = new QTableWidgetItem(
        o.result ? QString::fromStdString(methodLabel(o.result->settings)) : methodName(o.method));
    nameItem->setToolTip(methodId(o.method));
    QFont f = table_->font();
    f.setBold(o.method == current_);
    nameItem->setFont(f);
    table_->setItem(row, Name, nameItem);
    auto* about = new QTableWidgetItem(methodSummary(o.method) + (methodInfo(o.method).inPaper
                                                                      ? QString()
                                                                      : tr(" (beyond the paper)")));
    about->setForeground(QColor(90, 90, 100));
    table_->setItem(row, About, about);
    if (!o.result) {
      auto* why = new QTableWidgetItem(QString::fromStdString(o.error));
      why->setForeground(QColor(150, 0, 30));
      table_->setItem(row, ErrMax, why);
      table_->setSpan(row, ErrMax, 1, About - ErrMax);
      continue;
    }
    if (table_->columnSpan(row, ErrMax) > 1) table_->setSpan(row, ErrMax, 1, 1);
    const Metrics& m = o.result->metrics;
    const JointMetrics& jm = m.joints[j];
    const ErrorStats& err = geometric ? jm.geometricPathError : jm.pathError;
    const ErrorStats& cart = geometric ? m.geometricCartesianError : m.cartesianError;
    table_->setItem(row, ErrMax, number(radToDeg(err.max), 3));
    table_->setItem(row, ErrMean, number(radToDeg(err.mean), 3));
    table_->setItem(row, CartMax, number(cart.max * kCm, 3));
    table_->setItem(row, CartMean, number(cart.mean * kCm, 3));
    table_->setItem(row, VelMax, number(radToDeg(jm.maxVel), 1));
    table_->setItem(row, AccMax, number(radToDeg(jm.maxAcc), 1));
    table_->setItem(row, AccMean, number(radToDeg(jm.meanAccInclImpulses), 1));
    table_->setItem(row, Impulses, number(static_cast<double>(jm.impulses.size()), 0));
    Continuity weakest = Continuity::C2;
    for (Continuity c : m.continuity) weakest = std::min(weakest, c);
    auto* smooth = new QTableWidgetItem(continuityName(weakest));
    smooth->setTextAlignment(Qt::AlignCenter);
    smooth->setToolTip(tr("The weakest smoothness over the knots P0 … Pn (ends against rest)"));
    table_->setItem(row, Smooth, smooth);
  }
  // Keep the current method's row in view.
  for (int row = 0; row < static_cast<int>(outcomes_.size()); ++row)
    if (outcomes_[row].method == current_) {
      table_->selectRow(row);
      table_->scrollTo(table_->model()->index(row, Name));
    }
}

}  // namespace trajlab
