#include "compare/cost_table_view.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "common/limits.h"
#include "cost/cost_table.h"
#include "io/text_table.h"
#include "shared/display_units.h"
#include "shared/method_text.h"
#include "shared/sort_item.h"

namespace trajlab {

namespace {

constexpr int kDefaultEvaluations = 10;  // as `trajlab-cli cost --h`

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

// A cell that sorts as its text.
SortItem* textCell(const QString& text) {
  auto* item = new SortItem(text);
  item->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  return item;
}

// "—" where the paper has no value, sorted after every number.
SortItem* noValueCell() {
  auto* item = new SortItem(QStringLiteral("—"));
  item->setTextAlignment(Qt::AlignCenter);
  return item;
}

// A count cell, sorted by its MC68000 time.
SortItem* countsCell(const OpCounts& counts) {
  return numberCell(text(countsText(counts)), mc68000Seconds(counts));
}

}  // namespace

CostTableView::CostTableView(QWidget* parent)
    : QWidget(parent),
      evaluations_(new QSpinBox(this)),
      summary_(new QLabel(this)),
      table_(new QTableWidget(this)),
      note_(new QLabel(this)) {
  evaluations_->setRange(1, 10'000);
  evaluations_->setValue(kDefaultEvaluations);
  evaluations_->setToolTip(
      tr("h: evaluations of the joint positions per segment (the paper's Table 1 is per h)"));
  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Table 1 (operation counts) at h ="), this));
  controls->addWidget(evaluations_);
  controls->addWidget(new QLabel(tr("evaluations per segment ·"), this));
  controls->addWidget(summary_, 1);

  table_->setColumnCount(ColumnCount);
  table_->setHorizontalHeaderLabels(
      {tr("method"), tr("planning\n(both joints)"), tr("evaluation\n(both joints)"),
       tr("TrajLab\ntotal"), tr("paper ×2\ntotal"), tr("MC68000\n[ms]"), tr("paper ×2\n[ms]"),
       tr("plan/seg\n[ms]"), tr("servo step\n[µs]"), tr("CPU\nload"), tr("real-\ntime"),
       tr("TrajLab formula (both joints, counted)"), tr("paper Table 1 (one joint)")});
  table_->horizontalHeaderItem(CpuLoad)->setToolTip(
      tr("Planning one segment within the shortest segment plus one servo step (both joints) "
         "every servo period, on the 8 MHz MC68000"));
  table_->horizontalHeaderItem(PaperTotal)
      ->setToolTip(tr("The paper counts one joint: twice its Table 1 at the same n and h"));
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setAlternatingRowColors(true);
  table_->setSortingEnabled(true);
  table_->sortByColumn(-1, Qt::AscendingOrder);  // table order until a header is clicked
  note_->setWordWrap(true);
  note_->setText(
      tr("a: add/sub, m: mul, d: div, t: sqrt (taken as %1 clocks); MC68000L8 at 8 MHz: ADD %2, "
         "MUL %3, DIV %4 clocks of 125 ns. Counted by running TrajLab's own planner and evaluator "
         "on a counting number type, as trajlab-cli cost.")
          .arg(kSqrtClocks)
          .arg(kAddClocks)
          .arg(kMulClocks)
          .arg(kDivClocks));
  note_->setStyleSheet("color: #555;");

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(controls);
  layout->addWidget(table_, 1);
  layout->addWidget(note_);
  connect(evaluations_, &QSpinBox::valueChanged, this, [this] {
    stale_ = true;
    if (isVisible()) refill();
  });
}

void CostTableView::setScenario(const std::optional<Scenario>& scenario) {
  if (scenario.has_value() == scenario_.has_value() && (!scenario || *scenario == *scenario_))
    return;
  scenario_ = scenario;
  stale_ = true;
  if (isVisible()) refill();
}

void CostTableView::setEvaluations(int h) {
  evaluations_->setValue(h);
}

QString CostTableView::summary() const {
  return summary_->text();
}

void CostTableView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (stale_) refill();
}

void CostTableView::refill() {
  stale_ = false;
  table_->setSortingEnabled(false);
  table_->clearContents();
  table_->setRowCount(0);
  if (!scenario_) {
    summary_->setText(tr("Nothing planned yet."));
    return;
  }
  const int n = scenario_->knots.segments, h = evaluations_->value();
  if (n > limits::kMaxCostSegments) {
    summary_->setText(tr("Not counted: n = %1 segments is more than a cost count takes (%2).")
                          .arg(n)
                          .arg(limits::kMaxCostSegments));
    return;
  }
  try {
    const CostTable whole = costTable(*scenario_, n, h, {});
    summary_->setText(
        tr("n = %1 segments, h = %2; real-time: planning within the shortest segment (%3 ms) plus "
           "one servo step every %4 ms")
            .arg(n)
            .arg(h)
            .arg(text(fixedDecimals(1e3 * whole.shortestSegment_s, 1)))
            .arg(text(fixedDecimals(1e3 * whole.servoPeriod_s, 3))));
  } catch (const std::exception& e) {
    summary_->setText(tr("Not counted: %1").arg(inDisplayUnits(e.what())));
    return;
  }
  // A row per method; one that cannot run at this n says why across the row.
  for (const MethodInfo& info : allMethods()) {
    const int r = table_->rowCount();
    table_->insertRow(r);
    auto* name = textCell(methodName(info.method));
    name->setToolTip(methodId(info.method));
    name->setData(kSortRole, r);
    table_->setItem(r, Name, name);
    try {
      const CostRow row = costTable(*scenario_, n, h, {info.method}).rows.front();
      const RealTimeVerdict& v = row.verdict;
      table_->setItem(r, Planning, countsCell(row.cost.planning));
      table_->setItem(r, Evaluation, countsCell(row.cost.evaluation));
      table_->setItem(r, Total, countsCell(row.total));
      table_->setItem(r, Mc68000Ms,
                      numberCell(text(fixedDecimals(1e3 * mc68000Seconds(row.total), 3)),
                                 mc68000Seconds(row.total)));
      if (row.paperTotal) {
        table_->setItem(r, PaperTotal, countsCell(*row.paperTotal));
        const double paper = mc68000Seconds(*row.paperTotal);
        table_->setItem(r, PaperMc68000Ms, numberCell(text(fixedDecimals(1e3 * paper, 3)), paper));
      } else {
        table_->setItem(r, PaperTotal, noValueCell());
        table_->setItem(r, PaperMc68000Ms, noValueCell());
      }
      table_->setItem(
          r, PlanPerSegmentMs,
          numberCell(text(fixedDecimals(1e3 * v.planPerSegment_s, 3)), v.planPerSegment_s));
      table_->setItem(r, ServoStepUs,
                      numberCell(text(fixedDecimals(1e6 * v.evalStep_s, 1)), v.evalStep_s));
      table_->setItem(r, CpuLoad,
                      numberCell(QString::asprintf("%.1f %%", 100 * v.load()), v.load()));
      SortItem* verdict = numberCell(v.affordable() ? tr("yes") : tr("NO"), v.affordable() ? 0 : 1);
      verdict->setForeground(v.affordable() ? QColor(0, 110, 40) : QColor(176, 0, 32));
      verdict->setToolTip(tr("fastest servo period at 100 % load: %1 ms")
                              .arg(text(fixedDecimals(1e3 * v.fastestServo(), 3))));
      table_->setItem(r, RealTime, verdict);
      table_->setItem(r, Formula,
                      textCell(text(row.cost.formula.text() +
                                    (row.cost.linearInN ? "" : " (not linear in n!)"))));
      table_->setItem(r, PaperFormula,
                      row.paper ? textCell(text(row.paper->text())) : noValueCell());
    } catch (const std::exception& e) {
      table_->setItem(r, Planning,
                      reasonCell(tr("cannot run here: %1").arg(inDisplayUnits(e.what()))));
      table_->setSpan(r, Planning, 1, ColumnCount - Planning);
    }
  }
  table_->setSortingEnabled(true);
}

}  // namespace trajlab
