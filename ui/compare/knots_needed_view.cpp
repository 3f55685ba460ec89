#include "compare/knots_needed_view.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <memory>

#include "common/limits.h"
#include "compare/reason_delegate.h"
#include "plan/method_info.h"
#include "shared/background_job.h"
#include "shared/cell_table_model.h"
#include "shared/display_units.h"
#include "shared/method_text.h"
#include "shared/sort_last_proxy.h"
#include "scenario/scenario.h"

namespace trajlab {

namespace {

constexpr double kCmPerM = 100.0;

QString cm(double metres) {
  return QString::number(metres * kCmPerM, 'f', 4);
}

std::vector<Method> allMethodIds() {
  std::vector<Method> methods;
  for (const MethodInfo& info : allMethods()) methods.push_back(info.method);
  return methods;
}

}  // namespace

KnotsNeededView::KnotsNeededView(QWidget* parent)
    : QWidget(parent),
      tolerance_(new QDoubleSpinBox(this)),
      error_(new QComboBox(this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)),
      model_(new CellTableModel(ColumnCount, this)),
      proxy_(new SortLastProxy(CellTableModel::SortRole, CellTableModel::ReasonRole, this)),
      view_(new QTableView(this)),
      job_(new BackgroundJob(this)) {
  tolerance_->setDecimals(4);
  tolerance_->setRange(0.0001, limits::kMaxToleranceCm);
  tolerance_->setSingleStep(0.01);
  tolerance_->setValue(AccuracyGoal{}.toleranceCm);
  tolerance_->setSuffix(tr(" cm"));
  tolerance_->setKeyboardTracking(false);  // a typed value counts when committed
  tolerance_->setToolTip(tr("The largest maximum Cartesian path error allowed"));
  error_->addItems(
      {tr("time-synchronous error (the paper's)"), tr("geometric error (distance to the path)")});
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(160);
  progress_->setFormat(tr("searching %p%"));
  progress_->hide();
  cancel_->hide();
  cancel_->setToolTip(tr("Stop the search; it starts again when the scenario or the goal changes"));
  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Knots each method needs for a max path error ≤"), this));
  controls->addWidget(tolerance_);
  controls->addWidget(error_);
  controls->addWidget(progress_);
  controls->addWidget(cancel_);
  controls->addStretch(1);

  const QStringList labels{tr("method"),
                           tr("segments n\nneeded"),
                           tr("max error\nat n [cm]"),
                           tr("max error\nat n − 1 [cm]"),
                           tr("n the\nsmallest?"),
                           tr("n values\nplanned")};
  for (int c = 0; c < ColumnCount; ++c) model_->setHeader(c, labels[c]);
  model_->setHeader(
      Smallest, labels[Smallest],
      tr("yes: every smaller n was planned and misses the tolerance. Otherwise n meets it and "
         "n − 1 does not, but the error is not monotone in n: a smaller n may meet it too."));
  // The model through the sorting proxy; a reason written across the row.
  proxy_->setSourceModel(model_);
  view_->setModel(proxy_);
  view_->setItemDelegate(
      new ReasonDelegate(view_, CellTableModel::ReasonRole, Segments, ColumnCount - 1));
  view_->verticalHeader()->hide();
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 6);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  view_->setAlternatingRowColors(true);
  view_->setSortingEnabled(true);
  view_->sortByColumn(-1, Qt::AscendingOrder);
  status_->setWordWrap(true);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(controls);
  layout->addWidget(status_);
  layout->addWidget(view_, 1);

  connect(tolerance_, &QDoubleSpinBox::valueChanged, this, &KnotsNeededView::goalChanged);
  connect(error_, &QComboBox::currentIndexChanged, this, &KnotsNeededView::goalChanged);
  connect(cancel_, &QPushButton::clicked, job_, &BackgroundJob::cancel);
  connect(job_, &BackgroundJob::busyChanged, this, [this](bool busy) {
    progress_->setVisible(busy);
    cancel_->setVisible(busy);
  });
  connect(job_, &BackgroundJob::progress, this,
          [this](double f) { progress_->setValue(static_cast<int>(100 * f)); });
  connect(job_, &BackgroundJob::cancelled, this, [this] {
    status_->setText(
        tr("Cancelled: the search starts again when the scenario or the goal "
           "changes."));
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& message) {
    status_->setText(tr("Not searched: %1").arg(message));
  });
}

AccuracyGoal KnotsNeededView::goal() const {
  return {tolerance_->value(), error_->currentIndex() == 1 ? KnotSpec::ErrorKind::Geometric
                                                           : KnotSpec::ErrorKind::TimeSynchronous};
}

void KnotsNeededView::setGoal(const AccuracyGoal& goal) {
  tolerance_->setValue(goal.toleranceCm);
  error_->setCurrentIndex(goal.error == KnotSpec::ErrorKind::Geometric ? 1 : 0);
}

void KnotsNeededView::setScenario(const std::optional<Scenario>& scenario) {
  if (scenario.has_value() == scenario_.has_value() && (!scenario || *scenario == *scenario_))
    return;
  scenario_ = scenario;
  goalChanged();
}

QString KnotsNeededView::status() const {
  return status_->text();
}

void KnotsNeededView::goalChanged() {
  stale_ = true;
  job_->cancel();  // its answers are for another question
  if (isVisible()) search();
}

void KnotsNeededView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) search();
}

void KnotsNeededView::search() {
  stale_ = false;
  answers_.clear();
  model_->setRows({});
  if (!scenario_) {
    status_->setText(tr("Nothing planned yet."));
    return;
  }
  const AccuracyGoal goal = this->goal();
  status_->setText(tr("Searching the n each method needs for ≤ %1 cm (%2 error, s = %3)…")
                       .arg(goal.toleranceCm)
                       .arg(errorKindName(goal.error))
                       .arg(scenario_->knots.s));
  job_->start([this, base = *scenario_, goal](const CancelToken* token) -> std::function<void()> {
    auto answers =
        std::make_shared<std::vector<MethodKnots>>(knotsNeeded(base, goal, allMethodIds(), token));
    return [this, answers] { showAnswers(*answers); };
  });
}

void KnotsNeededView::showAnswers(const std::vector<MethodKnots>& answers) {
  answers_ = answers;
  const AccuracyGoal goal = this->goal();
  status_->setText(tr("Segments n each method needs for a %1 max path error ≤ %2 cm, s = %3 "
                      "(end segments s times shorter), at the scenario's servo period:")
                       .arg(errorKindName(goal.error))
                       .arg(goal.toleranceCm)
                       .arg(scenario_->knots.s));
  using Cell = CellTableModel::Cell;
  std::vector<CellTableModel::Row> rows;
  for (const MethodKnots& a : answers) {
    CellTableModel::Row& r = rows.emplace_back();
    r.method = a.method;
    r.cells.resize(ColumnCount);
    r.cells[Name] = {.text = methodName(a.method),
                     .sortKey = static_cast<double>(rows.size() - 1),
                     .toolTip = methodId(a.method)};
    if (!a.search) {
      CellTableModel::setReason(r, tr("cannot: %1").arg(inDisplayUnits(a.error)), Segments,
                                ColumnCount - 1);
      continue;
    }
    const KnotSearch& s = *a.search;
    r.cells[Segments] = CellTableModel::numberCell(QString::number(s.n), s.n);
    r.cells[ErrorAtN] = CellTableModel::numberCell(cm(s.errorAtN), s.errorAtN);
    r.cells[ErrorBelow] =
        s.errorBelow ? CellTableModel::numberCell(cm(*s.errorBelow), *s.errorBelow)
                     : CellTableModel::numberCell(tr("— (n is the fewest the method takes)"), 0);
    Cell& smallest = r.cells[Smallest] = CellTableModel::numberCell(
        s.smallest() ? tr("yes") : tr("n − 1 fails"), s.smallest() ? 0 : 1);
    if (s.n == s.smallestN)
      smallest.toolTip = tr("n is the fewest segments the method takes");
    else if (s.smallest())
      smallest.toolTip = tr("every n from %1 to %2 was planned and misses the tolerance")
                             .arg(s.smallestN)
                             .arg(s.n - 1);
    else
      smallest.toolTip = tr("n − 1 misses the tolerance, and so does every n from %1 to %2; an n "
                            "from %3 to %4 may meet it (the error is not monotone in n)")
                             .arg(s.smallestN)
                             .arg(s.scannedTo)
                             .arg(s.scannedTo + 1)
                             .arg(s.n - 2);
    r.cells[Plans] = CellTableModel::numberCell(QString::number(s.plans), s.plans);
  }
  // The fewest knots in green.
  int fewest = limits::kMaxSegments + 1;
  for (const MethodKnots& a : answers)
    if (a.search) fewest = std::min(fewest, a.search->n);
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (answers[i].search && answers[i].search->n == fewest) {
      rows[i].cells[Segments].bold = true;
      rows[i].cells[Segments].background = QColor(200, 236, 204);
    }
  model_->setRows(std::move(rows));
}

}  // namespace trajlab
