// Issue 20, Table 2 as a Qt model: each test is named after what broke, and checks the cells
// against the PlanTable (core's metrics through the metric column schema), not against what the
// table itself shows. Screenshots go to $TRAJLAB_SCREENSHOT_DIR when it is set.

#include <QDockWidget>
#include <QHeaderView>
#include <QTableView>
#include <cmath>
#include <limits>
#include <set>

#include "compare/comparison_model.h"
#include "compare/comparison_table.h"
#include "metrics/metric_columns.h"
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
  table->limitsDeg = s.robot.jointLimitsDeg;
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

}  // namespace
}  // namespace trajlab
