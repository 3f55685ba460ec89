#include "compare/comparison_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/vec2.h"
#include "io/comparison_markdown.h"
#include "metrics/paper_table2.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "project/planning.h"
#include "shared/display_units.h"
#include "shared/method_text.h"
#include "shared/palette.h"

namespace trajlab {

namespace {

constexpr double kDelta = std::numeric_limits<double>::infinity();  // an impulse: δ(t) sorts last
// The colours: stale values, the best value's background, a joint limit left, the line about it.
const QColor kGreyed(150, 150, 155);
const QColor kBest(200, 236, 204);
const QColor kOverLimits(176, 0, 32);
const QColor kAbout(90, 90, 100);
// Against the paper: agreeing (within 5 %), far (beyond 15 %), no paper value.
const QColor kAgrees(200, 236, 204);
const QColor kFar(255, 214, 170);
const QColor kNoPaper(150, 150, 155);

// The window's header of a metric column: "path err\nmax [°]", "max |θ̇|\n[°/s]", "impulses\nδ".
QString valueHeader(const MetricColumn& column) {
  const QString label = QString::fromUtf8(column.windowLabel.data(),
                                          static_cast<qsizetype>(column.windowLabel.size()));
  const std::string unit = unitSymbol(column);
  if (unit.empty()) return label;
  return label + (label.contains('\n') ? " [" : "\n[") + QString::fromStdString(unit) + "]";
}

}  // namespace

ComparisonModel::ComparisonModel(QObject* parent) : CellTableModel(ColumnCount, parent) {
  setHeader(Show, tr("show"));
  setHeader(Name, tr("method"));
  setHeader(Smooth, tr("weakest\nknot"));
  setHeader(Limits, tr("joint\nlimits"),
            tr("Whether both joints stay within their position limits along the planned motion, "
               "and within their velocity, acceleration and jerk limits where the scenario sets "
               "them (robot.limits; ⚠ marks a row that exceeds one, its tooltip says where)"));
  setHeader(About, tr("about the method"));
  setValueHeaders();
}

void ComparisonModel::setValueHeaders() {
  for (int c = FirstValue; c < Smooth; ++c) {
    const MetricColumn& metric = metricColumn(metricAt(c));
    setHeader(c, valueHeader(metric),
              metric.impulsive
                  ? tr("Largest finite acceleration; δ(t) where the velocity jumps (impulses)")
                  : QString());
  }
}

int ComparisonModel::columnOf(MetricId id) {
  const auto* at = std::find(std::begin(kWindowColumns), std::end(kWindowColumns), id);
  if (at == std::end(kWindowColumns)) return -1;
  return FirstValue + static_cast<int>(at - std::begin(kWindowColumns));
}

MetricId ComparisonModel::metricAt(int column) const {
  const MetricId id = kWindowColumns[column - FirstValue];
  return shown_.geometric ? metricColumn(id).geometric : id;
}

void ComparisonModel::show(Shown shown) {
  shown_ = std::move(shown);
  // The simulation is held only while its values are shown (it holds a scenario's plans).
  if (!shown_.tracked) shown_.simulation.reset();
  setValueHeaders();
  std::vector<Row> rows;
  std::vector<RowMetrics> metrics;
  if (shown_.table)
    for (std::size_t i = 0; i < shown_.table->outcomes.size(); ++i)
      rows.push_back(
          makeRow(shown_.table->outcomes[i], static_cast<int>(i), metrics.emplace_back()));
  metrics_ = std::move(metrics);
  if (plannedCount() >= 2 && !shown_.stale && !shown_.againstPaper) markBest(rows);
  // Stale values greyed, whatever their colour.
  if (shown_.stale)
    for (Row& row : rows)
      for (int c = Name; c < ColumnCount; ++c) row.cells[c].foreground = kGreyed;
  setRows(std::move(rows));
}

void ComparisonModel::setOverlay(std::set<Method> methods) {
  overlay_ = std::move(methods);
  if (rowCount() > 0) emit dataChanged(index(0, Show), index(rowCount() - 1, Show));
}

ComparisonModel::Row ComparisonModel::makeRow(const MethodOutcome& o, int index,
                                              RowMetrics& shown) const {
  Row row{o.method, {}, std::vector<Cell>(ColumnCount)};
  const PlanTable& table = *shown_.table;

  // The method: its label as planned, bold for the scenario's own; a line about it.
  Cell& name = row.cells[Name];
  name.text =
      o.result ? QString::fromStdString(methodLabel(o.result->settings)) : methodName(o.method);
  name.sortKey = static_cast<double>(index);
  name.toolTip = methodId(o.method);
  name.bold = o.method == table.own;
  Cell& about = row.cells[About];
  about.text = methodSummary(o.method) +
               (methodInfo(o.method).inPaper ? QString() : tr(" (beyond the paper)"));
  about.foreground = kAbout;

  // Not planned: the reason in the first value cell (a delegate writes it across the values).
  if (!o.result) {
    setReason(row, tr("cannot run here: %1").arg(inDisplayUnits(o.error)), FirstValue, Limits);
    return row;
  }

  // Tracked values where the simulation of this very table has them; planned ones otherwise.
  const ShownSimulation* simulation = shown_.simulation.get();
  shown.tracked = shown_.tracked && simulation && simulation->table == shown_.table &&
                  simulation->tracked.count(o.method);
  shown.metrics = shown.tracked ? &simulation->tracked.at(o.method) : &o.result->metrics;
  const Metrics& m = *shown.metrics;
  for (int c = FirstValue; c < Smooth; ++c)
    row.cells[c] = shown_.againstPaper ? paperCell(m, c, o.method) : valueCell(m, c);

  // The weakest smoothness over the knots, C2 first.
  Continuity weakest = Continuity::C2;
  for (Continuity c : m.continuity) weakest = std::min(weakest, c);
  Cell& smooth = row.cells[Smooth];
  smooth.text = continuityName(weakest);
  smooth.sortKey = -static_cast<double>(weakest);
  smooth.alignment = Qt::AlignCenter;
  smooth.toolTip = tr("The weakest smoothness over the knots P0 … Pn (ends against rest)");

  // Joint limits: both joints, whatever the table shows; the position limits, then the rate
  // limits the scenario sets (core measured both on the planned pieces).
  const Metrics& planned = o.result->metrics;
  QStringList over;
  for (int j = 0; j < 2; ++j) {
    shown.limitExcessDeg[j] = radToDeg(planned.joints[j].limitExcess);
    if (shown.limitExcessDeg[j] > 0)
      over << tr("θ%1 by %2°").arg(j + 1).arg(shown.limitExcessDeg[j], 0, 'f', 1);
  }
  QStringList rates;
  for (const LimitCheck& check : planned.limitChecks)
    if (check.exceeded()) rates << QString::fromStdString(limitCheckText(check));
  shown.ratesExceeded = static_cast<int>(rates.size());
  Cell& limits = row.cells[Limits];
  QStringList words;
  if (!over.isEmpty()) words << tr("leaves: %1").arg(over.join(", "));
  if (!rates.isEmpty())
    words << (rates.size() == 1 ? tr("⚠ 1 rate limit") : tr("⚠ %1 rate limits").arg(rates.size()));
  limits.text = words.isEmpty() ? tr("within") : words.join(" · ");
  limits.sortKey = std::max(shown.limitExcessDeg[0], shown.limitExcessDeg[1]) +
                   static_cast<double>(rates.size());
  limits.alignment = Qt::AlignCenter;
  if (!words.isEmpty()) limits.foreground = kOverLimits;
  if (!rates.isEmpty())
    limits.toolTip = tr("Exceeds (robot.limits):\n%1\nTime-scale to fit: %2")
                         .arg(rates.join("\n"), QString::fromStdString(limitFitText(planned)));
  else if (!planned.limitChecks.empty())
    limits.toolTip = tr("Within every velocity, acceleration and jerk limit (robot.limits).\n"
                        "Time-scale to fit: %1")
                         .arg(QString::fromStdString(limitFitText(planned)));
  return row;
}

ComparisonModel::Cell ComparisonModel::valueCell(const Metrics& m, int column) const {
  const MetricColumn& metric = metricColumn(metricAt(column));
  // The joint shown, or the larger of the two (an impulse where either joint has one).
  const int joint = shown_.joint == WorseJoint ? 0 : static_cast<int>(shown_.joint);
  double value = columnValue(metric, m, joint);
  bool impulse = isImpulse(metric, m, joint);
  if (shown_.joint == WorseJoint) {
    value = std::max(value, columnValue(metric, m, 1));
    impulse = impulse || isImpulse(metric, m, 1);
  }
  if (!impulse) return numberCell(QString::number(value, 'f', metric.windowDecimals), value);
  // An impulse: δ(t), sorted after every finite value; the largest finite part in the tooltip.
  Cell cell = numberCell(QStringLiteral("δ(t)"), kDelta);
  cell.toolTip = tr("Velocity jumps (impulses); largest finite part %1 %2")
                     .arg(std::max(columnValue(metric, m, 0), columnValue(metric, m, 1)), 0, 'f',
                          metric.windowDecimals)
                     .arg(QString::fromStdString(unitSymbol(metric)));
  return cell;
}

ComparisonModel::Cell ComparisonModel::paperCell(const Metrics& m, int column,
                                                 Method method) const {
  const MetricColumn& metric = metricColumn(metricAt(column));
  const int joint = shown_.joint == Joint1 ? 0 : 1;
  // Sorted by ours, as without the paper (the ranking chart reads the same numbers).
  Cell cell = valueCell(m, column);
  const QString ours = cell.text;
  const std::optional<PaperDeviation> d = paperDeviation(metric, m, joint, method);
  if (!d) {
    cell.text = QStringLiteral("—");
    cell.foreground = kNoPaper;
    cell.toolTip = paperTable2(method) ? tr("ours %1; the paper has no such column").arg(ours)
                                       : tr("ours %1; not in the paper's Table 2").arg(ours);
    return cell;
  }

  // δ(t) on either side: said in words; otherwise the signed difference, coloured by its band.
  const QString unit = QString::fromStdString(unitSymbol(metric));
  const int decimals = metric.windowDecimals;
  const QString paper =
      d->paperImpulse ? QStringLiteral("δ(t)") : QString::number(d->paper, 'f', decimals);
  cell.toolTip = tr("ours %1, the paper's %2 %3").arg(ours, paper, unit);
  if (d->oursImpulse || d->paperImpulse) {
    const bool both = d->oursImpulse && d->paperImpulse;
    cell.text = both             ? tr("δ(t) both")
                : d->oursImpulse ? tr("δ(t) vs %1").arg(paper)
                                 : tr("%1 vs δ(t)").arg(ours);
    cell.background = both ? kAgrees : kFar;
    return cell;
  }
  const double rel = std::abs(d->relative);
  // Signed; a difference that rounds to 0 shown as 0 ("-0.000" is no sign a teacher can use).
  cell.text = QString::number(d->difference, 'f', decimals);
  if (cell.text.toDouble() == 0)
    cell.text = QString::number(0.0, 'f', decimals);
  else if (d->difference > 0)
    cell.text.prepend('+');
  cell.toolTip += tr(": %1%2 %").arg(d->relative >= 0 ? "+" : "").arg(100 * d->relative, 0, 'f', 1);
  if (rel <= kPaperClose) cell.background = kAgrees;
  if (rel > kPaperNear) cell.background = kFar;
  return cell;
}

void ComparisonModel::markBest(std::vector<Row>& rows) const {
  for (int c = FirstValue; c < About; ++c) {
    double best = kDelta;
    for (const Row& row : rows)
      if (row.reason.isEmpty()) best = std::min(best, row.cells[c].sortKey.toDouble());
    if (std::isinf(best)) continue;
    for (Row& row : rows)
      if (row.reason.isEmpty() && row.cells[c].sortKey.toDouble() == best) {
        row.cells[c].bold = true;
        row.cells[c].background = kBest;
      }
  }
}

const Metrics* ComparisonModel::metrics(int row) const {
  return metrics_.at(static_cast<std::size_t>(row)).metrics;
}

bool ComparisonModel::showsTracked(int row) const {
  return metrics_.at(static_cast<std::size_t>(row)).tracked;
}

int ComparisonModel::rateLimitsExceeded(int row) const {
  return metrics_.at(static_cast<std::size_t>(row)).ratesExceeded;
}

double ComparisonModel::limitExcessDeg(int row, int joint) const {
  return metrics_.at(static_cast<std::size_t>(row))
      .limitExcessDeg.at(static_cast<std::size_t>(joint));
}

int ComparisonModel::plannedCount() const {
  return static_cast<int>(std::count_if(metrics_.begin(), metrics_.end(),
                                        [](const RowMetrics& row) { return row.metrics; }));
}

QVariant ComparisonModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.column() != Show || role == MethodRole || role == ReasonRole)
    return CellTableModel::data(index, role);
  const Method method = row(index.row()).method;
  const bool ticked = overlay_.count(method) > 0;
  switch (role) {
    case Qt::CheckStateRole:
      return ticked ? Qt::Checked : Qt::Unchecked;
    case Qt::DecorationRole:
      return methodColor(method);
    case SortRole:
      return ticked ? 0.0 : 1.0;
    default:
      return {};
  }
}

bool ComparisonModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || index.column() != Show || role != Qt::CheckStateRole) return false;
  const Method m = row(index.row()).method;
  if (static_cast<Qt::CheckState>(value.toInt()) == Qt::Checked)
    overlay_.insert(m);
  else
    overlay_.erase(m);
  emit dataChanged(index, index);
  emit overlayChanged();
  return true;
}

Qt::ItemFlags ComparisonModel::flags(const QModelIndex& index) const {
  if (index.isValid() && index.column() == Show) return Qt::ItemIsUserCheckable | Qt::ItemIsEnabled;
  return CellTableModel::flags(index);
}

}  // namespace trajlab
