// Issue 20, Table 2 as a Qt model: each test is named after what broke, and checks the cells
// against the PlanTable (core's metrics through the metric column schema), not against what the
// table itself shows. Screenshots go to $TRAJLAB_SCREENSHOT_DIR when it is set.

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QTableView>
#include <cmath>
#include <limits>
#include <set>

#include "common/vec2.h"
#include "compare/comparison_model.h"
#include "compare/comparison_table.h"
#include "metrics/metric_columns.h"
#include "metrics/paper_table2.h"
#include "pipeline/compare.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "screenshot.h"
#include "shared/display_units.h"
#include "shared/method_text.h"
#include "shared/sort_last_proxy.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

using Model = ComparisonModel;

// The joint the window's Table 2 shows at the start: θ2, the paper's.
constexpr int kTheta2 = 1;

// What core's metrics `m` give a value column `id` of Table 2 for θ2: the number at the column's
// window decimals, δ(t) for an impulse.
QString expectedText(const Metrics& m, MetricId id) {
  const MetricColumn& column = metricColumn(id);
  if (isImpulse(column, m, kTheta2)) return QStringLiteral("δ(t)");
  return QString::number(columnValue(column, m, kTheta2), 'f', column.windowDecimals);
}

// The number a value column `id` sorts by for `m` (θ2): its value, +∞ for an impulse.
double expectedKey(const Metrics& m, MetricId id) {
  const MetricColumn& column = metricColumn(id);
  return isImpulse(column, m, kTheta2) ? std::numeric_limits<double>::infinity()
                                       : columnValue(column, m, kTheta2);
}

// The window label of column `id`, without the unit ("path err\nmax").
QString windowLabel(MetricId id) {
  const std::string_view label = metricColumn(id).windowLabel;
  return QString::fromUtf8(label.data(), static_cast<qsizetype>(label.size()));
}

// The outcome of `method` in `table`.
const MethodOutcome& outcomeOf(const PlanTable& table, Method method) {
  for (const MethodOutcome& o : table.outcomes)
    if (o.method == method) return o;
  throw Error("no outcome for " + std::string(methodInfo(method).id));
}

// The paper's example at n knot segments, every method compared, as the window's PlanTable.
std::shared_ptr<PlanTable> paperTableAt(int segments) {
  Scenario s = paperExample();
  s.knots.segments = segments;
  auto table = std::make_shared<PlanTable>();
  const PreparedScenario prepared = prepare(s);
  table->scenario = prepared.scenario;
  table->own = s.planner.method;
  table->outcomes = compareMethods(prepared, everyMethod());
  return table;
}

// Every row of `shown` (a view's model, rows in the order shown) against `table`: each method
// once; a method that cannot run says why in its first value cell, its other value cells empty,
// after every method that can run; a method that can run shows, under each value header, that
// column's value of its own metrics.
void expectEveryCellIsItsMethods(const QAbstractItemModel& shown, const QTableView& view,
                                 const PlanTable& table) {
  ASSERT_EQ(shown.rowCount(), static_cast<int>(table.outcomes.size()));
  for (int i = 0; i < static_cast<int>(std::size(kWindowColumns)); ++i)
    EXPECT_TRUE(shown.headerData(Model::FirstValue + i, Qt::Horizontal)
                    .toString()
                    .startsWith(windowLabel(kWindowColumns[i])))
        << i;
  std::set<Method> seen;
  int firstCannot = -1;
  for (int row = 0; row < shown.rowCount(); ++row) {
    const auto method =
        static_cast<Method>(shown.index(row, Model::Name).data(Model::MethodRole).toInt());
    SCOPED_TRACE(std::string(methodInfo(method).id) + " in row " + std::to_string(row));
    seen.insert(method);
    const MethodOutcome& o = outcomeOf(table, method);
    const auto text = [&](int column) { return shown.index(row, column).data().toString(); };
    for (int c = 0; c < Model::ColumnCount; ++c) {
      EXPECT_EQ(view.rowSpan(row, c), 1) << c;
      EXPECT_EQ(view.columnSpan(row, c), 1) << c;
    }
    if (!o.result) {
      if (firstCannot < 0) firstCannot = row;
      const QString reason = "cannot run here: " + inDisplayUnits(o.error);
      EXPECT_EQ(text(Model::FirstValue), reason);
      EXPECT_EQ(shown.index(row, Model::Limits).data(Model::ReasonRole).toString(), reason);
      for (int c = Model::FirstValue + 1; c < Model::About; ++c) EXPECT_EQ(text(c), "") << c;
      EXPECT_EQ(text(Model::Name), methodName(method));
      continue;
    }
    EXPECT_LT(firstCannot, 0) << "a method that can run after one that cannot";
    EXPECT_EQ(shown.index(row, Model::FirstValue).data(Model::ReasonRole).toString(), "");
    EXPECT_EQ(text(Model::Name).toStdString(), methodLabel(o.result->settings));
    const Metrics& m = o.result->metrics;
    for (int i = 0; i < static_cast<int>(std::size(kWindowColumns)); ++i)
      EXPECT_EQ(text(Model::FirstValue + i), expectedText(m, kWindowColumns[i]))
          << metricColumn(kWindowColumns[i]).key;
    Continuity weakest = Continuity::C2;
    for (Continuity c : m.continuity) weakest = std::min(weakest, c);
    EXPECT_EQ(text(Model::Smooth), continuityName(weakest));
    EXPECT_FALSE(text(Model::Limits).isEmpty());
  }
  EXPECT_EQ(seen.size(), table.outcomes.size());
}

class ComparisonModelTest : public WindowTest {
 protected:
  QTableView* view() { return window->comparison()->view(); }
  // A click on the header of `column`, as the user's (the first sorts ascending, again reverses).
  void clickHeader(int column) {
    emit view()->horizontalHeader()->sectionClicked(column);
    settle();
  }
};

// Broke: sorted by path error with 4-3-4… at n = 2 (it needs 3 segments), the reason's merged
// cells (setSpan) stayed on the rows they were set on, so they covered two methods that can run,
// and the reason landed on another method's row.
TEST_F(ComparisonModelTest, SortedWithAMethodThatCannotRunEveryRowShowsItsOwnMethodsValues) {
  const int errorMax = Model::columnOf(MetricId::PathErrorMax);
  clickHeader(errorMax);
  pickMethod(Method::Block434);
  setSpin(window->parameters()->segmentsField(), 2);
  ASSERT_EQ(project()->scenario().knots.segments, 2);
  const std::shared_ptr<const PlanTable> table = window->planning()->table();
  ASSERT_TRUE(table);
  ASSERT_FALSE(outcomeOf(*table, Method::Block434).result);
  int planned = 0;
  for (const MethodOutcome& o : table->outcomes) planned += o.result.has_value();
  ASSERT_GT(planned, 2);

  // Ascending, then descending: the values are their methods', the reason last.
  for (Qt::SortOrder order : {Qt::AscendingOrder, Qt::DescendingOrder}) {
    SCOPED_TRACE(order == Qt::AscendingOrder ? "ascending" : "descending");
    const QAbstractItemModel& shown = *view()->model();
    expectEveryCellIsItsMethods(shown, *view(), *table);
    // 4-3-4…'s row, among the last (those that cannot run), shows its reason.
    int block434 = -1;
    for (int row = 0; row < shown.rowCount(); ++row)
      if (shown.index(row, Model::Name).data(Model::MethodRole).toInt() ==
          static_cast<int>(Method::Block434))
        block434 = row;
    EXPECT_GE(block434, planned);
    EXPECT_TRUE(shown.index(block434, errorMax).data().toString().contains("needs at least"));
    // Sorted by the numbers of θ2's max path error.
    for (int row = 1; row < planned; ++row) {
      const double a = shown.index(row - 1, errorMax).data(Model::SortRole).toDouble();
      const double b = shown.index(row, errorMax).data(Model::SortRole).toDouble();
      EXPECT_TRUE(order == Qt::AscendingOrder ? a <= b : a >= b) << row;
    }
    if (order == Qt::AscendingOrder) {
      auto* dock = window->findChild<QDockWidget*>("comparison");
      dock->setFloating(true);
      dock->resize(1300, 460);
      saveScreenshot(dock, "table2-cannot-run-sorted.png");
      clickHeader(errorMax);
    }
  }
}

// The sort role: the number itself (a double), so that 9.5 sorts before 10.2; none where the
// method cannot run, which sorts last in either order, in every column.
TEST(ComparisonModel, TheSortRoleHoldsEachCellsNumberAndTheMethodsThatCannotRunSortLast) {
  const std::shared_ptr<PlanTable> table = paperTableAt(2);
  Model model;
  model.show({.table = table});
  ASSERT_EQ(model.rowCount(), static_cast<int>(table->outcomes.size()));
  int cannot = 0;
  for (int row = 0; row < model.rowCount(); ++row) {
    const MethodOutcome& o = table->outcomes[static_cast<std::size_t>(row)];
    SCOPED_TRACE(methodInfo(o.method).id);
    EXPECT_EQ(model.row(row).method, o.method);
    for (int i = 0; i < static_cast<int>(std::size(kWindowColumns)); ++i) {
      const QVariant key = model.index(row, Model::FirstValue + i).data(Model::SortRole);
      if (!o.result) {
        EXPECT_FALSE(key.isValid()) << i;
        continue;
      }
      ASSERT_EQ(key.typeId(), QMetaType::Double) << i;
      EXPECT_EQ(key.toDouble(), expectedKey(o.result->metrics, kWindowColumns[i])) << i;
    }
    cannot += !o.result;
  }
  ASSERT_GT(cannot, 0);

  SortLastProxy proxy(Model::SortRole, Model::ReasonRole);
  proxy.setSourceModel(&model);
  const int planned = model.rowCount() - cannot;
  for (int column = Model::Show; column < Model::About; ++column) {
    for (Qt::SortOrder order : {Qt::AscendingOrder, Qt::DescendingOrder}) {
      SCOPED_TRACE("column " + std::to_string(column) +
                   (order == Qt::AscendingOrder ? " ascending" : " descending"));
      proxy.sort(column, order);
      for (int row = 0; row < proxy.rowCount(); ++row)
        EXPECT_EQ(proxy.index(row, Model::Name).data(Model::ReasonRole).toString().isEmpty(),
                  row < planned)
            << row;
      for (int row = 1; row < planned; ++row) {
        const double a = proxy.index(row - 1, column).data(Model::SortRole).toDouble();
        const double b = proxy.index(row, column).data(Model::SortRole).toDouble();
        EXPECT_TRUE(order == Qt::AscendingOrder ? a <= b : a >= b) << row;
      }
    }
  }
}

// Under the geometric error definition the error columns show their geometric twins (the
// schema's), under the same headers; the worse joint takes the larger of the two joints.
// Issue 23: a row is flagged (⚠ and a tooltip naming joint, kind, largest, limit, first time)
// exactly where its method exceeds one of robot.limits, as core measured it.
TEST(ComparisonModel, TheRowsThatExceedARateLimitAreFlagged) {
  Scenario s = paperExample();
  s.robot.rateLimitsDeg[0] = std::array<double, 2>{1000, 40};
  auto table = std::make_shared<PlanTable>();
  const PreparedScenario prepared = prepare(s);
  table->scenario = prepared.scenario;
  table->own = s.planner.method;
  table->outcomes = compareMethods(prepared, everyMethod());
  Model model;
  model.show({.table = table});
  int flagged = 0, clear = 0;
  for (int row = 0; row < model.rowCount(); ++row) {
    const MethodOutcome& o = outcomeOf(*table, model.row(row).method);
    if (!o.result) continue;
    const bool over = o.result->metrics.joints[1].maxVel > degToRad(40) * (1 + kLimitTolerance);
    SCOPED_TRACE(methodInfo(o.method).id);
    EXPECT_EQ(model.rateLimitsExceeded(row), over ? 1 : 0);
    const QString text = model.index(row, Model::Limits).data().toString();
    const QString tip = model.index(row, Model::Limits).data(Qt::ToolTipRole).toString();
    EXPECT_EQ(text.contains("⚠"), over) << text.toStdString();
    EXPECT_EQ(tip.contains("θ2 velocity: largest"), over) << tip.toStdString();
    EXPECT_TRUE(tip.contains("Time-scale to fit")) << tip.toStdString();
    (over ? flagged : clear)++;
  }
  EXPECT_GT(flagged, 0);
  EXPECT_GT(clear, 0);
}

TEST(ComparisonModel, TheGeometricDefinitionAndTheWorseJointShowTheSchemasValues) {
  const std::shared_ptr<PlanTable> table = paperTableAt(8);
  Model model;
  model.show({.table = table, .joint = Model::WorseJoint, .geometric = true});
  for (int row = 0; row < model.rowCount(); ++row) {
    const Metrics& m = table->outcomes[static_cast<std::size_t>(row)].result->metrics;
    for (MetricId id : {MetricId::PathErrorMax, MetricId::CartesianErrorMean}) {
      const MetricColumn& twin = metricColumn(metricColumn(id).geometric);
      const double worse = std::max(columnValue(twin, m, 0), columnValue(twin, m, 1));
      const QModelIndex cell = model.index(row, Model::columnOf(id));
      EXPECT_EQ(cell.data(Model::SortRole).toDouble(), worse);
      EXPECT_EQ(cell.data().toString(), QString::number(worse, 'f', twin.windowDecimals));
    }
  }
  EXPECT_EQ(model.headerData(Model::columnOf(MetricId::PathErrorMax), Qt::Horizontal).toString(),
            "path err\nmax [°]");
}

// The paper's printed value under a window column, read from the descriptor's PaperRow field by
// field (not through the schema's paper column): empty for δ(t); no value at all (nullopt of
// the outer optional) for a column the paper lacks.
std::optional<std::optional<double>> printedValue(const PaperRow& row, MetricId id) {
  switch (id) {
    case MetricId::PathErrorMax:
      return std::optional<double>(row.maxPathErrorDeg);
    case MetricId::PathErrorMean:
      return std::optional<double>(row.meanPathErrorDeg);
    case MetricId::CartesianErrorMax:
      return std::optional<double>(row.maxPathErrorCm);
    case MetricId::CartesianErrorMean:
      return std::optional<double>(row.meanPathErrorCm);
    case MetricId::MaxVel:
      return std::optional<double>(row.maxVelDegS);
    case MetricId::MaxAcc:
      return row.maxAccDegS2;
    case MetricId::MeanAccInclImpulses:
      return row.meanAccDegS2;
    default:
      return std::nullopt;
  }
}

// Issue 21, the teacher's difference mode: on the paper's example each value cell shows ours −
// the paper's (θ2), signed at the column's decimals, green within 5 %, orange beyond 15 %, δ(t)
// in words, "—" where the paper has no value; the cells still sort by ours and no best is marked.
TEST(ComparisonModel, AgainstThePaperEachCellShowsOursMinusThePapersValue) {
  const std::shared_ptr<PlanTable> table = paperTableAt(paperExample().knots.segments);
  Model model;
  model.show({.table = table, .againstPaper = true});
  int compared = 0, agreeing = 0, far = 0;
  for (int row = 0; row < model.rowCount(); ++row) {
    const MethodOutcome& o = table->outcomes[static_cast<std::size_t>(row)];
    SCOPED_TRACE(methodInfo(o.method).id);
    ASSERT_TRUE(o.result);
    const Metrics& m = o.result->metrics;
    const std::optional<PaperRow> paper = methodInfo(o.method).paperTable2;
    for (MetricId id : kWindowColumns) {
      SCOPED_TRACE(metricColumn(id).key);
      const MetricColumn& column = metricColumn(id);
      const QModelIndex cell = model.index(row, Model::columnOf(id));
      EXPECT_EQ(cell.data(Model::SortRole).toDouble(), expectedKey(m, id));
      EXPECT_FALSE(cell.data(Qt::FontRole).value<QFont>().bold());
      const auto printed = paper ? printedValue(*paper, id) : std::nullopt;
      if (!printed) {
        EXPECT_EQ(cell.data().toString(), "—");
        continue;
      }
      const bool oursImpulse = isImpulse(column, m, kTheta2);
      if (oursImpulse || !*printed) {
        EXPECT_EQ(cell.data().toString(),
                  oursImpulse && !*printed ? "δ(t) both"
                  : oursImpulse
                      ? "δ(t) vs " + QString::number(**printed, 'f', column.windowDecimals)
                      : expectedText(m, id) + " vs δ(t)");
        continue;
      }
      // The difference at the column's decimals, its sign, its band's colour.
      const double ours = columnValue(column, m, kTheta2);
      const double difference = ours - **printed;
      EXPECT_NEAR(cell.data().toString().toDouble(), difference,
                  0.5 * std::pow(10.0, -column.windowDecimals) + 1e-12);
      if (cell.data().toString().toDouble() > 0) {
        EXPECT_TRUE(cell.data().toString().startsWith('+'));
      }
      EXPECT_FALSE(cell.data().toString().startsWith("-0.0") &&
                   cell.data().toString().toDouble() == 0);
      const double rel = std::abs(difference / **printed);
      const QColor background = cell.data(Qt::BackgroundRole).value<QBrush>().color();
      if (rel <= kPaperClose) {
        EXPECT_EQ(background, QColor(200, 236, 204));
        ++agreeing;
      } else if (rel > kPaperNear) {
        EXPECT_EQ(background, QColor(255, 214, 170));
        ++far;
      }
      EXPECT_TRUE(cell.data(Qt::ToolTipRole).toString().startsWith("ours " + expectedText(m, id)));
      ++compared;
    }
  }
  // Every method of the paper's Table 2 compared on its seven columns; most agree.
  EXPECT_GT(compared, 40);
  EXPECT_GT(agreeing, compared / 2);
  EXPECT_LT(far, compared / 4);
}

// The choice in the window: on the paper's example only; on, it holds θ2 and the paper's error
// definition (what the paper reports) and the note says what the cells are; another scenario
// turns it off and hides it.
TEST_F(ComparisonModelTest,
       OursMinusPaperIsOfferedOnThePapersExampleAndHoldsTheJointAndDefinition) {
  ComparisonTable* compare = window->comparison();
  QCheckBox* choice = compare->againstPaperChoice();
  ASSERT_FALSE(choice->isHidden());
  auto* joint = compare->findChild<QComboBox*>("table2Joint");
  ASSERT_TRUE(joint);
  compare->setJoint(ComparisonTable::Joint1);
  settle();
  choice->setChecked(true);
  settle();
  EXPECT_TRUE(compare->model()->shown().againstPaper);
  EXPECT_EQ(compare->model()->shown().joint, Model::Joint2);
  EXPECT_FALSE(compare->model()->shown().geometric);
  EXPECT_FALSE(joint->isEnabled());
  EXPECT_TRUE(compare->note().startsWith("Ours − the paper's Table 2"));
  const int linear = compare->model()->rowOf(Method::Linear);
  ASSERT_GE(linear, 0);
  EXPECT_NE(
      compare->model()->index(linear, Model::columnOf(MetricId::ImpulseCount)).data().toString(),
      "");
  saveScreenshot(window->findChild<QDockWidget*>("comparison"), "table2-against-paper.png");

  // Another scenario: not the paper's example, so no differences.
  setSpin(window->parameters()->segmentsField(), paperExample().knots.segments + 1);
  ASSERT_FALSE(window->planning()->table()->paperExample);
  EXPECT_TRUE(choice->isHidden());
  EXPECT_FALSE(choice->isChecked());
  EXPECT_FALSE(compare->model()->shown().againstPaper);
  EXPECT_TRUE(joint->isEnabled());
}

}  // namespace
}  // namespace trajlab
