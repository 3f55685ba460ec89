#include "compare/comparison_table.h"
#include "plan/method.h"
#include "shared/method_text.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "compare/cost_table_view.h"
#include "compare/knots_needed_view.h"
#include "compare/paper_table.h"
#include "compare/ranking_chart.h"
#include "io/comparison_markdown.h"
#include "shared/display_units.h"
#include "shared/palette.h"
#include "shared/sort_item.h"

namespace trajlab {

namespace {

constexpr double kCm = 100.0;
constexpr double kDelta = std::numeric_limits<double>::infinity();  // an impulse: δ(t)
constexpr int kMethodRole = Qt::UserRole;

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
  Limits,
  About,
  ColumnCount
};

// The value of a joint column for joint j [display units]; kDelta for an impulsive max |θ̈|.
double jointValue(const Metrics& m, int column, int j, bool geometric) {
  const JointMetrics& jm = m.joints[j];
  const ErrorStats& err = geometric ? jm.geometricPathError : jm.pathError;
  switch (column) {
    case ErrMax:
      return radToDeg(err.max);
    case ErrMean:
      return radToDeg(err.mean);
    case VelMax:
      return radToDeg(jm.maxVel);
    case AccMax:
      return jm.impulseCount == 0 ? radToDeg(jm.maxAcc) : kDelta;
    case AccMean:
      return radToDeg(jm.meanAccInclImpulses);
    case Impulses:
      return static_cast<double>(jm.impulseCount);
    default:
      return 0;
  }
}

// How far joint j's samples leave its limits [deg] (0 when they stay within).
double limitExcessDeg(const PlanResult& result, const PlanTable& table, int j) {
  double excess = 0;
  for (const Sample& s : result.samples) {
    const double q = radToDeg(s.q[j]);
    excess = std::max({excess, table.limitsDeg[j][0] - q, q - table.limitsDeg[j][1]});
  }
  return excess;
}

int decimalsOf(int column) {
  switch (column) {
    case ErrMax:
    case ErrMean:
    case CartMax:
    case CartMean:
      return 3;
    case Impulses:
      return 0;
    default:
      return 1;
  }
}

}  // namespace

ComparisonTable::ComparisonTable(QWidget* parent)
    : QWidget(parent),
      joint_(new QComboBox(this)),
      definition_(new QComboBox(this)),
      values_(new QComboBox(this)),
      table_(new QTableWidget(this)),
      note_(new QLabel(this)),
      paper_(new PaperTable(this)),
      ranking_(new RankingChart({{ErrMax, tr("path error max [°]")},
                                 {ErrMean, tr("path error mean [°]")},
                                 {CartMax, tr("Cartesian error max [cm]")},
                                 {AccMax, tr("max |θ̈| [°/s²]")},
                                 {Impulses, tr("impulses δ")}},
                                this)),
      cost_(new CostTableView(this)),
      knots_(new KnotsNeededView(this)),
      tabs_(new QTabWidget(this)) {
  joint_->addItems({tr("joint θ1"), tr("joint θ2 (the paper's)"), tr("worse of θ1, θ2")});
  joint_->setCurrentIndex(Joint2);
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
  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Table 2 for"), this));
  controls->addWidget(joint_);
  controls->addWidget(definition_);
  controls->addWidget(values_);
  controls->addStretch(1);
  controls->addWidget(new QLabel(
      tr("✓ = overlay · double-click = make current · click a header to sort · best in green"),
      this));

  table_->setColumnCount(ColumnCount);
  table_->setHorizontalHeaderLabels(
      {tr("show"), tr("method"), tr("path err\nmax [°]"), tr("path err\nmean [°]"),
       tr("Cartesian\nmax [cm]"), tr("Cartesian\nmean [cm]"), tr("max |θ̇|\n[°/s]"),
       tr("max |θ̈|\n[°/s²]"), tr("mean |θ̈| incl. δ\n[°/s²]"), tr("impulses\nδ"),
       tr("weakest\nknot"), tr("joint\nlimits"), tr("about the method")});
  table_->horizontalHeaderItem(AccMax)->setToolTip(
      tr("Largest finite acceleration; δ(t) where the velocity jumps (impulses)"));
  table_->horizontalHeaderItem(Limits)->setToolTip(
      tr("Whether both joints stay within their limits along the planned motion"));
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  // Sorted by hand (the table refills on every plan): a click sorts by that column, again reverses.
  table_->horizontalHeader()->setSectionsClickable(true);
  table_->horizontalHeader()->setSortIndicatorShown(false);
  table_->setAlternatingRowColors(true);
  note_->setWordWrap(true);
  note_->setStyleSheet("color: #8a4b00;");
  // Reserved: two lines always, so that the table does not jump when a note appears.
  note_->setMinimumHeight(2 * note_->fontMetrics().lineSpacing());
  note_->setAlignment(Qt::AlignLeft | Qt::AlignTop);

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(table_);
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
  connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (item->column() != Show) return;
    const auto m = static_cast<Method>(item->data(kMethodRole).toInt());
    if (item->checkState() == Qt::Checked)
      overlay_.insert(m);
    else
      overlay_.erase(m);
    emit overlayChanged();
  });
  connect(table_->horizontalHeader(), &QHeaderView::sectionClicked, this, [this](int column) {
    if (column == About) return;
    sortOrder_ = column == sortColumn_ && sortOrder_ == Qt::AscendingOrder ? Qt::DescendingOrder
                                                                           : Qt::AscendingOrder;
    sortColumn_ = column;
    table_->horizontalHeader()->setSortIndicatorShown(true);
    table_->horizontalHeader()->setSortIndicator(column, sortOrder_);
    refill();
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
    if (const QTableWidgetItem* name = table_->item(row, Name))
      emit methodActivated(static_cast<Method>(name->data(kMethodRole).toInt()));
  });
}

void ComparisonTable::setTable(std::shared_ptr<const PlanTable> table, const QString& staleReason) {
  data_ = std::move(table);
  stale_ = staleReason;
  paper_->parentWidget()->setVisible(data_ && data_->paperExample && stale_.isEmpty());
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
    if (overlay_.count(info.method)) methods.push_back(info.method);
  return methods;
}

void ComparisonTable::setOverlay(const std::vector<Method>& methods) {
  overlay_ = std::set<Method>(methods.begin(), methods.end());
  refill();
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
  const QSignalBlocker block(table_);
  const int scroll = table_->verticalScrollBar()->value();
  table_->clearContents();
  table_->clearSpans();
  const std::vector<MethodOutcome> none;
  const std::vector<MethodOutcome>& outcomes = data_ ? data_->outcomes : none;
  const Method current = data_ ? data_->own : Method::Linear;
  const int choice = joint_->currentIndex();
  const bool geometric = definition_->currentIndex() == 1;
  const QColor greyed(150, 150, 155);
  table_->setRowCount(static_cast<int>(outcomes.size()));

  QStringList hiddenFails, hiddenWorse, untracked;
  int planned = 0;
  for (int row = 0; row < static_cast<int>(outcomes.size()); ++row) {
    const MethodOutcome& o = outcomes[row];
    auto* show = new SortItem;
    show->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
    show->setCheckState(overlay_.count(o.method) ? Qt::Checked : Qt::Unchecked);
    show->setData(kMethodRole, static_cast<int>(o.method));
    show->setData(Qt::DecorationRole, methodColor(o.method));
    show->setData(kSortRole, overlay_.count(o.method) ? 0 : 1);
    table_->setItem(row, Show, show);
    auto* nameItem = new SortItem(o.result ? QString::fromStdString(methodLabel(o.result->settings))
                                           : methodName(o.method));
    nameItem->setData(kMethodRole, static_cast<int>(o.method));
    nameItem->setData(kSortRole, row);
    nameItem->setToolTip(methodId(o.method));
    QFont f = table_->font();
    f.setBold(o.method == current);
    nameItem->setFont(f);
    table_->setItem(row, Name, nameItem);
    auto* about =
        new SortItem(methodSummary(o.method) +
                     (methodInfo(o.method).inPaper ? QString() : tr(" (beyond the paper)")));
    about->setForeground(QColor(90, 90, 100));
    table_->setItem(row, About, about);
    if (!o.result) {
      // Not planned: the reason across the number columns, sorted after every planned row.
      table_->setItem(row, ErrMax,
                      reasonCell(tr("cannot run here: %1").arg(inDisplayUnits(o.error))));
      for (int c = ErrMean; c < About; ++c) {
        auto* blank = new SortItem;
        blank->setData(kSortRole, kDelta);
        table_->setItem(row, c, blank);
      }
      table_->setSpan(row, ErrMax, 1, About - ErrMax);
      continue;
    }
    ++planned;
    // Tracked values where the simulation of this very table has them; planned ones otherwise.
    const bool tracked = values_->currentIndex() == TrackedValues && simulation_ &&
                         simulation_->table == data_ && simulation_->tracked.count(o.method);
    if (values_->currentIndex() == TrackedValues && !tracked) untracked << methodName(o.method);
    const Metrics& m = tracked ? simulation_->tracked.at(o.method) : o.result->metrics;
    for (int c : {ErrMax, ErrMean, VelMax, AccMax, AccMean, Impulses}) {
      const double v = choice == WorseJoint ? std::max(jointValue(m, c, 0, geometric),
                                                       jointValue(m, c, 1, geometric))
                                            : jointValue(m, c, choice, geometric);
      SortItem* item = numberCell(
          std::isinf(v) ? QStringLiteral("δ(t)") : QString::number(v, 'f', decimalsOf(c)), v);
      if (c == AccMax && std::isinf(v))
        item->setToolTip(
            tr("Velocity jumps (impulses); largest finite part %1 °/s²")
                .arg(radToDeg(std::max(m.joints[0].maxAcc, m.joints[1].maxAcc)), 0, 'f', 1));
      table_->setItem(row, c, item);
    }
    const ErrorStats& cart = geometric ? m.geometricCartesianError : m.cartesianError;
    table_->setItem(row, CartMax,
                    numberCell(QString::number(cart.max * kCm, 'f', 3), cart.max * kCm));
    table_->setItem(row, CartMean,
                    numberCell(QString::number(cart.mean * kCm, 'f', 3), cart.mean * kCm));
    Continuity weakest = Continuity::C2;
    for (Continuity c : m.continuity) weakest = std::min(weakest, c);
    SortItem* smooth = numberCell(continuityName(weakest), -static_cast<int>(weakest));  // C2 first
    smooth->setTextAlignment(Qt::AlignCenter);
    smooth->setToolTip(tr("The weakest smoothness over the knots P0 … Pn (ends against rest)"));
    table_->setItem(row, Smooth, smooth);
    // Joint limits: both joints, whatever the table shows.
    QStringList over;
    double worstExcess = 0;
    for (int j = 0; j < 2; ++j) {
      const double excess = limitExcessDeg(*o.result, *data_, j);
      worstExcess = std::max(worstExcess, excess);
      if (excess > 0) {
        over << tr("θ%1 by %2°").arg(j + 1).arg(excess, 0, 'f', 1);
        if (choice != WorseJoint && j != choice) hiddenFails << methodName(o.method);
      }
    }
    SortItem* limits = numberCell(
        over.isEmpty() ? tr("within") : tr("leaves: %1").arg(over.join(", ")), worstExcess);
    limits->setTextAlignment(Qt::AlignCenter);
    if (!over.isEmpty()) limits->setForeground(QColor(176, 0, 32));
    table_->setItem(row, Limits, limits);
    if (choice != WorseJoint &&
        jointValue(m, ErrMax, 1 - choice, geometric) > jointValue(m, ErrMax, choice, geometric))
      hiddenWorse << methodName(o.method);
  }

  // The best value of each column (the smallest; for smoothness the strongest), in green.
  if (planned >= 2 && stale_.isEmpty()) {
    for (int c :
         {ErrMax, ErrMean, CartMax, CartMean, VelMax, AccMax, AccMean, Impulses, Smooth, Limits}) {
      double best = kDelta;
      for (int row = 0; row < table_->rowCount(); ++row)
        if (outcomes[row].result)
          best = std::min(best, table_->item(row, c)->data(kSortRole).toDouble());
      if (std::isinf(best)) continue;
      for (int row = 0; row < table_->rowCount(); ++row) {
        QTableWidgetItem* item = table_->item(row, c);
        if (!outcomes[row].result || item->data(kSortRole).toDouble() != best) continue;
        item->setBackground(QColor(200, 236, 204));
        QFont bold = item->font();
        bold.setBold(true);
        item->setFont(bold);
      }
    }
  }
  if (!stale_.isEmpty())
    for (int row = 0; row < table_->rowCount(); ++row)
      for (int c = Name; c < ColumnCount; ++c)
        if (QTableWidgetItem* item = table_->item(row, c)) item->setForeground(greyed);

  // The note: stale values, and what the joint not shown hides.
  QStringList notes;
  if (!stale_.isEmpty())
    notes << tr("Not planned: %1 — greyed: the values of the last scenario that could be planned.")
                 .arg(stale_);
  const QString hidden = tr("θ%1").arg(choice == Joint1 ? 2 : 1);
  if (!hiddenFails.isEmpty())
    notes << tr("%1, not shown, leaves its limits with %2.").arg(hidden, hiddenFails.join(", "));
  if (!hiddenWorse.isEmpty() && choice != WorseJoint)
    notes << tr("%1, not shown, has the larger max path error for %2 of %3 methods (choose 'worse "
                "of θ1, θ2' to see it).")
                 .arg(hidden)
                 .arg(hiddenWorse.size())
                 .arg(planned);
  if (values_->currentIndex() == TrackedValues && !untracked.isEmpty())
    notes << tr("Not simulated (yet), planned values shown: %1.").arg(untracked.join(", "));
  note_->setText(notes.join(' '));

  if (sortColumn_ >= 0) table_->sortItems(sortColumn_, sortOrder_);
  // The current method's row is selected; the view keeps the user's scroll position (a ✓ must not
  // scroll the next row away) and brings the current method into view only when it changed.
  table_->selectionModel()->clearSelection();
  for (int row = 0; row < table_->rowCount(); ++row) {
    if (table_->item(row, Name)->data(kMethodRole).toInt() != static_cast<int>(current)) continue;
    table_->selectionModel()->select(table_->model()->index(row, Name),
                                     QItemSelectionModel::Select | QItemSelectionModel::Rows);
    if (current != shownCurrent_) table_->scrollToItem(table_->item(row, Show));  // keeps ✓ in view
  }
  if (current == shownCurrent_) table_->verticalScrollBar()->setValue(scroll);
  shownCurrent_ = current;
  ranking_->showTable(table_, Name, kSortRole);
}

}  // namespace trajlab
