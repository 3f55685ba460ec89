#include "compare/cost_table_view.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>

#include "common/limits.h"
#include "compare/reason_delegate.h"
#include "cost/cost_table.h"
#include "io/text_table.h"
#include "plan/method_info.h"
#include "shared/cell_table_model.h"
#include "shared/display_units.h"
#include "shared/method_text.h"
#include "shared/sort_last_proxy.h"
#include "scenario/scenario.h"

namespace trajlab {

namespace {

constexpr int kDefaultEvaluations = 10;  // as `trajlab-cli cost --h`

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

using Cell = CellTableModel::Cell;

// "—" where the paper has no value, sorted after every number.
Cell noValueCell() {
  return {.text = QStringLiteral("—"), .alignment = Qt::AlignCenter};
}

// A count cell, sorted by its MC68000 time.
Cell countsCell(const OpCounts& counts) {
  return CellTableModel::numberCell(text(countsText(counts)), mc68000Seconds(counts));
}

}  // namespace

CostTableView::CostTableView(QWidget* parent)
    : QWidget(parent),
      evaluations_(new QSpinBox(this)),
      summary_(new QLabel(this)),
      model_(new CellTableModel(ColumnCount, this)),
      proxy_(new SortLastProxy(CellTableModel::SortRole, CellTableModel::ReasonRole, this)),
      view_(new QTableView(this)),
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

  const QStringList labels{tr("method"),
                           tr("planning\n(both joints)"),
                           tr("evaluation\n(both joints)"),
                           tr("TrajLab\ntotal"),
                           tr("paper ×2\ntotal"),
                           tr("MC68000\n[ms]"),
                           tr("paper ×2\n[ms]"),
                           tr("plan/seg\n[ms]"),
                           tr("servo step\n[µs]"),
                           tr("CPU\nload"),
                           tr("real-\ntime"),
                           tr("TrajLab formula (both joints, counted)"),
                           tr("paper Table 1 (one joint)")};
  for (int c = 0; c < ColumnCount; ++c) model_->setHeader(c, labels[c]);
  model_->setHeader(
      CpuLoad, labels[CpuLoad],
      tr("Planning one segment within the shortest segment plus one servo step (both joints) "
         "every servo period, on the 8 MHz MC68000"));
  model_->setHeader(PaperTotal, labels[PaperTotal],
                    tr("The paper counts one joint: twice its Table 1 at the same n and h"));
  // The model through the sorting proxy; a reason written across the row.
  proxy_->setSourceModel(model_);
  view_->setModel(proxy_);
  view_->setItemDelegate(
      new ReasonDelegate(view_, CellTableModel::ReasonRole, Planning, ColumnCount - 1));
  view_->verticalHeader()->hide();
  view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 6);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  view_->horizontalHeader()->setStretchLastSection(true);
  view_->setAlternatingRowColors(true);
  view_->setSortingEnabled(true);
  view_->sortByColumn(-1, Qt::AscendingOrder);  // table order until a header is clicked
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
  layout->addWidget(view_, 1);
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
  if (!scenario_) {
    summary_->setText(tr("Nothing planned yet."));
    model_->setRows({});  // nothing counted
    return;
  }
  const int n = scenario_->knots.segments, h = evaluations_->value();
  if (n > limits::kMaxCostSegments) {
    summary_->setText(tr("Not counted: n = %1 segments is more than a cost count takes (%2).")
                          .arg(n)
                          .arg(limits::kMaxCostSegments));
    model_->setRows({});  // nothing counted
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
    model_->setRows({});  // nothing counted
    return;
  }
  // A row per method; one that cannot run at this n says why across the row.
  std::vector<CellTableModel::Row> rows;
  for (const MethodInfo& info : allMethods()) {
    CellTableModel::Row& r = rows.emplace_back();
    r.method = info.method;
    r.cells.resize(ColumnCount);
    const auto cell = [&r](int column) -> Cell& { return r.cells[column]; };
    cell(Name) = {.text = methodName(info.method),
                  .sortKey = static_cast<double>(rows.size() - 1),
                  .toolTip = methodId(info.method)};
    try {
      const CostRow row = costTable(*scenario_, n, h, {info.method}).rows.front();
      const RealTimeVerdict& v = row.verdict;
      cell(Planning) = countsCell(row.cost.planning);
      cell(Evaluation) = countsCell(row.cost.evaluation);
      cell(Total) = countsCell(row.total);
      cell(Mc68000Ms) = CellTableModel::numberCell(
          text(fixedDecimals(1e3 * mc68000Seconds(row.total), 3)), mc68000Seconds(row.total));
      if (row.paperTotal) {
        cell(PaperTotal) = countsCell(*row.paperTotal);
        const double paper = mc68000Seconds(*row.paperTotal);
        cell(PaperMc68000Ms) =
            CellTableModel::numberCell(text(fixedDecimals(1e3 * paper, 3)), paper);
      } else {
        cell(PaperTotal) = noValueCell();
        cell(PaperMc68000Ms) = noValueCell();
      }
      cell(PlanPerSegmentMs) = CellTableModel::numberCell(
          text(fixedDecimals(1e3 * v.planPerSegment_s, 3)), v.planPerSegment_s);
      cell(ServoStepUs) =
          CellTableModel::numberCell(text(fixedDecimals(1e6 * v.evalStep_s, 1)), v.evalStep_s);
      cell(CpuLoad) =
          CellTableModel::numberCell(QString::asprintf("%.1f %%", 100 * v.load()), v.load());
      Cell& verdict = cell(RealTime) =
          CellTableModel::numberCell(v.affordable() ? tr("yes") : tr("NO"), v.affordable() ? 0 : 1);
      verdict.foreground = v.affordable() ? QColor(0, 110, 40) : QColor(176, 0, 32);
      verdict.toolTip = tr("fastest servo period at 100 % load: %1 ms")
                            .arg(text(fixedDecimals(1e3 * v.fastestServo(), 3)));
      cell(Formula) = CellTableModel::textCell(
          text(row.cost.formula.text() + (row.cost.linearInN ? "" : " (not linear in n!)")));
      cell(PaperFormula) =
          row.paper ? CellTableModel::textCell(text(row.paper->text())) : noValueCell();
    } catch (const std::exception& e) {
      CellTableModel::setReason(r, tr("cannot run here: %1").arg(inDisplayUnits(e.what())),
                                Planning, ColumnCount - 1);
    }
  }
  model_->setRows(std::move(rows));
}

}  // namespace trajlab
