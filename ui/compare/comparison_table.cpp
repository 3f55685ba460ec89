#include "compare/comparison_table.h"

#include "plan/method.h"
#include "plan/method_info.h"
#include "project/planning.h"
#include "shared/method_text.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include "compare/cost_table_view.h"
#include "compare/knots_needed_view.h"
#include "compare/paper_table.h"
#include "compare/ranking_chart.h"
#include "compare/reason_delegate.h"
#include "io/comparison_markdown.h"
#include "metrics/limit_fit.h"
#include "shared/sort_last_proxy.h"

namespace trajlab {

namespace {

// The ranking chart's choices: kRankedColumns, titled by their headers on one line.
std::vector<RankingChart::Choice> rankedChoices(const ComparisonModel& model) {
  std::vector<RankingChart::Choice> choices;
  for (MetricId id : kRankedColumns) {
    const int column = ComparisonModel::columnOf(id);
    choices.push_back({column,
                       model.headerData(column, Qt::Horizontal).toString().replace('\n', ' '),
                       metricColumn(id).windowDecimals});
  }
  return choices;
}

}  // namespace

ComparisonTable::ComparisonTable(QWidget* parent)
    : QWidget(parent),
      joint_(new QComboBox(this)),
      definition_(new QComboBox(this)),
      values_(new QComboBox(this)),
      againstPaper_(new QCheckBox(tr("ours − paper"), this)),
      model_(new ComparisonModel(this)),
      proxy_(new SortLastProxy(ComparisonModel::SortRole, ComparisonModel::ReasonRole, this)),
      view_(new QTableView(this)),
      note_(new QLabel(this)),
      paper_(new PaperTable(this)),
      ranking_(new RankingChart(rankedChoices(*model_), this)),
      cost_(new CostTableView(this)),
      knots_(new KnotsNeededView(this)),
      tabs_(new QTabWidget(this)) {
  joint_->addItems({tr("joint θ1"), tr("joint θ2 (the paper's)"), tr("worse of θ1, θ2")});
  joint_->setCurrentIndex(Joint2);
  joint_->setObjectName("table2Joint");
  joint_->setToolTip(
      tr("Which joint's errors, velocities and accelerations the table shows; 'worse' takes the "
         "larger of the two joints in every cell"));
  definition_->addItems(
      {tr("time-synchronous error (the paper's)"), tr("geometric error (distance to the path)")});
  definition_->setToolTip(
      tr("Time-synchronous: against the desired point moving along the path through the "
         "knot times.\nGeometric: against the nearest point of the path."));
  values_->addItems({tr("planned"), tr("tracked (simulated SCARA)")});
  values_->setToolTip(
      tr("Planned: the planner's trajectory.\nTracked: the motion of the simulated SCARA "
         "following it under its servo (maxima from the samples; no velocity jumps)."));
  againstPaper_->setToolTip(
      tr("Each value as ours minus the paper's Table 2 (θ2, time-synchronous): green within 5 %, "
         "orange beyond 15 %; the values themselves in the tooltips"));
  againstPaper_->hide();
  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Table 2 for"), this));
  controls->addWidget(joint_);
  controls->addWidget(definition_);
  controls->addWidget(values_);
  controls->addWidget(againstPaper_);
  controls->addStretch(1);
  // Time-scale to fit: shown where the scenario sets rate limits (robot.limits).
  fit_ = new QPushButton(tr("Time-scale to fit"), this);
  fit_->hide();
  connect(fit_, &QPushButton::clicked, this, [this] {
    if (fitScale_ > 0) emit timeScaleRequested(fitScale_);
  });
  controls->addWidget(fit_);
  // The hint under the choices, wrapped when the table is narrow (it sets no minimum width).
  auto* hint = new QLabel(
      tr("✓ = overlay · double-click = make current · click a header to sort · best in green"),
      this);
  hint->setWordWrap(true);
  hint->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);

  // The model through the sorting proxy; the reasons written across the value columns.
  proxy_->setSourceModel(model_);
  view_->setModel(proxy_);
  view_->setItemDelegate(new ReasonDelegate(view_, ComparisonModel::ReasonRole,
                                            ComparisonModel::FirstValue, ComparisonModel::Limits));
  view_->verticalHeader()->hide();
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 6);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  view_->horizontalHeader()->setStretchLastSection(true);
  // Sorted by the proxy: a click sorts by that column, again reverses.
  view_->horizontalHeader()->setSectionsClickable(true);
  view_->horizontalHeader()->setSortIndicatorShown(false);
  view_->setAlternatingRowColors(true);
  note_->setWordWrap(true);
  note_->setStyleSheet("color: #8a4b00;");
  // Reserved: two lines always, so that the table does not jump when a note appears.
  note_->setMinimumHeight(2 * note_->fontMetrics().lineSpacing());
  note_->setAlignment(Qt::AlignLeft | Qt::AlignTop);

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(view_);
  auto* paperBox = new QWidget(split);
  auto* paperLayout = new QVBoxLayout(paperBox);
  paperLayout->setContentsMargins(0, 0, 0, 0);
  paperLayout->addWidget(new QLabel(tr("The paper's Table 2 (θ2, as printed)"), paperBox));
  paperLayout->addWidget(paper_);
  split->addWidget(paperBox);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  paperBox->hide();

  auto* table2 = new QWidget(tabs_);
  auto* layout = new QVBoxLayout(table2);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(controls);
  layout->addWidget(hint);
  layout->addWidget(split, 1);
  layout->addWidget(note_);
  tabs_->addTab(table2, tr("Table 2: errors, velocities, accelerations"));
  tabs_->addTab(cost_, tr("Table 1: operation counts, MC68000 time"));
  tabs_->addTab(knots_, tr("Knots for an accuracy"));
  tabs_->setDocumentMode(true);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(tabs_);

  connect(joint_, &QComboBox::currentIndexChanged, this, &ComparisonTable::refill);
  connect(definition_, &QComboBox::currentIndexChanged, this, &ComparisonTable::refill);
  connect(values_, &QComboBox::currentIndexChanged, this, [this](int index) {
    emit trackedValuesShown(index == TrackedValues);
    refill();
  });
  connect(againstPaper_, &QCheckBox::toggled, this, [this](bool on) {
    // The paper reports θ2's time-synchronous error: held so while the differences are shown.
    if (on) {
      joint_->setCurrentIndex(Joint2);
      definition_->setCurrentIndex(0);
    }
    joint_->setEnabled(!on);
    definition_->setEnabled(!on);
    refill();
  });
  connect(model_, &ComparisonModel::overlayChanged, this, &ComparisonTable::overlayChanged);
  connect(view_->horizontalHeader(), &QHeaderView::sectionClicked, this, [this](int column) {
    if (column == ComparisonModel::About) return;
    const Qt::SortOrder order =
        column == proxy_->sortColumn() && proxy_->sortOrder() == Qt::AscendingOrder
            ? Qt::DescendingOrder
            : Qt::AscendingOrder;
    view_->horizontalHeader()->setSortIndicatorShown(true);
    view_->horizontalHeader()->setSortIndicator(column, order);
    proxy_->sort(column, order);
  });
  connect(view_, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
    emit methodActivated(static_cast<Method>(index.data(ComparisonModel::MethodRole).toInt()));
  });
  ranking_->setModel(model_, ComparisonModel::Name, ComparisonModel::SortRole);
}

void ComparisonTable::setAgainstPaper(bool on) {
  againstPaper_->setChecked(on && !againstPaper_->isHidden());
}

void ComparisonTable::setTable(std::shared_ptr<const PlanTable> table, const QString& staleReason) {
  data_ = std::move(table);
  stale_ = staleReason;
  const bool paper = data_ && data_->paperExample && stale_.isEmpty();
  paper_->parentWidget()->setVisible(paper);
  againstPaper_->setVisible(paper);
  if (!paper) againstPaper_->setChecked(false);
  const std::optional<Scenario> scenario =
      data_ ? std::optional<Scenario>(data_->scenario) : std::nullopt;
  cost_->setScenario(scenario);
  knots_->setScenario(scenario);
  refill();
}

std::string ComparisonTable::markdown() const {
  const int joint = joint_->currentIndex() == Joint1 ? 1 : joint_->currentIndex() == Joint2 ? 2 : 0;
  return comparisonMarkdown(data_ ? data_->outcomes : std::vector<MethodOutcome>{}, {joint, false});
}

std::vector<Method> ComparisonTable::overlay() const {
  std::vector<Method> methods;
  for (const MethodInfo& info : allMethods())
    if (model_->overlay().count(info.method)) methods.push_back(info.method);
  return methods;
}

void ComparisonTable::setOverlay(const std::vector<Method>& methods) {
  model_->setOverlay(std::set<Method>(methods.begin(), methods.end()));
}

void ComparisonTable::setJoint(JointChoice joint) {
  joint_->setCurrentIndex(joint);
}

QString ComparisonTable::note() const {
  return note_->text();
}

void ComparisonTable::setSimulation(std::shared_ptr<const ShownSimulation> simulation) {
  simulation_ = std::move(simulation);
  if (values_->currentIndex() == TrackedValues) refill();
}

void ComparisonTable::setValues(ValuesChoice values) {
  values_->setCurrentIndex(values);
}

void ComparisonTable::refill() {
  const int scroll = view_->verticalScrollBar()->value();
  const Method current = data_ ? data_->own : Method::Linear;
  model_->show({data_, simulation_, static_cast<JointChoice>(joint_->currentIndex()),
                definition_->currentIndex() == 1, values_->currentIndex() == TrackedValues,
                !stale_.isEmpty(), againstPaper_->isChecked()});
  note_->setText(noteText());
  showFit();

  // The current method's row is selected; the view keeps the user's scroll position (a ✓ must not
  // scroll the next row away) and brings the current method into view only when it changed.
  view_->selectionModel()->clearSelection();
  if (const int row = model_->rowOf(current); row >= 0) {
    const QModelIndex at = proxy_->mapFromSource(model_->index(row, ComparisonModel::Name));
    view_->selectionModel()->select(at, QItemSelectionModel::Select | QItemSelectionModel::Rows);
    if (current != shownCurrent_) view_->scrollTo(at.siblingAtColumn(ComparisonModel::Show));
  }
  if (current == shownCurrent_) view_->verticalScrollBar()->setValue(scroll);
  shownCurrent_ = current;
}

void ComparisonTable::showFit() {
  // The scenario's own method, as planned: the uniform time scale that meets its tightest limit.
  fitScale_ = 0;
  const MethodOutcome* own = nullptr;
  if (data_)
    for (const MethodOutcome& o : data_->outcomes)
      if (o.method == data_->own && o.result) own = &o;
  const bool limited = own && !own->result->metrics.limitChecks.empty() && stale_.isEmpty();
  fit_->setVisible(limited);
  if (!limited) return;
  const LimitFit fit = fitLimits(own->result->metrics);
  fit_->setEnabled(fit.possible);
  const QString words = QString::fromStdString(limitFitText(own->result->metrics));
  fit_->setText(fit.possible ? tr("Time-scale to fit (×%1)").arg(fit.scale, 0, 'f', 3)
                             : tr("Time-scale to fit"));
  fit_->setToolTip(
      fit.possible
          ? tr("Times %1's motion uniformly so that its tightest rate limit is met exactly "
               "(velocity / k, acceleration / k², jerk / k³), through the timing (undoable): %2")
                .arg(methodName(data_->own), words)
          : tr("%1: %2").arg(methodName(data_->own), words));
  if (fit.possible) fitScale_ = fit.scale;
}

QString ComparisonTable::noteText() const {
  // What the joint not shown hides (its limits left, its larger error), and what is not tracked.
  const int choice = joint_->currentIndex();
  const MetricColumn& error =
      metricColumn(model_->metricAt(ComparisonModel::columnOf(MetricId::PathErrorMax)));
  QStringList hiddenFails, hiddenWorse, untracked;
  for (int row = 0; row < model_->rowCount(); ++row) {
    const Metrics* m = model_->metrics(row);
    if (!m) continue;
    const QString name = methodName(model_->row(row).method);
    if (values_->currentIndex() == TrackedValues && !model_->showsTracked(row)) untracked << name;
    if (choice == WorseJoint) continue;
    if (model_->limitExcessDeg(row, 1 - choice) > 0) hiddenFails << name;
    if (columnValue(error, *m, 1 - choice) > columnValue(error, *m, choice)) hiddenWorse << name;
  }

  QStringList notes;
  if (againstPaper_->isChecked())
    notes << tr(
        "Ours − the paper's Table 2 (θ2, time-synchronous; the paper's Fig. 6 example): "
        "green within 5 %, orange beyond 15 %, — where the paper has no value.");
  if (!stale_.isEmpty())
    notes << tr("Not planned: %1 — greyed: the values of the last scenario that could be planned.")
                 .arg(stale_);
  const QString hidden = tr("θ%1").arg(choice == Joint1 ? 2 : 1);
  if (!hiddenFails.isEmpty())
    notes << tr("%1, not shown, leaves its limits with %2.").arg(hidden, hiddenFails.join(", "));
  if (!hiddenWorse.isEmpty())
    notes << tr("%1, not shown, has the larger max path error for %2 of %3 methods (choose 'worse "
                "of θ1, θ2' to see it).")
                 .arg(hidden)
                 .arg(hiddenWorse.size())
                 .arg(model_->plannedCount());
  if (!untracked.isEmpty())
    notes << tr("Not simulated (yet), planned values shown: %1.").arg(untracked.join(", "));
  return notes.join(' ');
}

}  // namespace trajlab
