// The Comparison dock beyond Table 2: Table 1 shows what `trajlab-cli cost` prints for the same
// scenario; the comparison exports as CSV, JSON and Markdown (the values read back are the
// outcomes', the Markdown is `compare --markdown`'s); the knots each method needs for an accuracy
// are core's knotsNeeded, searched in the background and restarted when the scenario changes.
// Screenshots go to $TRAJLAB_SCREENSHOT_DIR when it is set.

#include <QAction>
#include <QDockWidget>
#include <QHeaderView>
#include <QRegularExpression>
#include <QTabWidget>
#include <QTableView>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compare/comparison_table.h"
#include "compare/cost_table_view.h"
#include "compare/knots_needed_view.h"
#include "cost/cost_table.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "scenario/scenario_file.h"
#include "screenshot.h"
#include "shared/background_job.h"
#include "shared/cell_table_model.h"
#include "shared/method_text.h"
#include "support/cli_run.h"
#include "tune/knots_needed.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

const QString kPaperFile = QString::fromStdString(kPaper);

// The rows of the text tables `cli` printed: per table (in order), per method name its cells.
std::vector<std::map<QString, QStringList>> cliTables(const std::string& text) {
  std::vector<std::map<QString, QStringList>> tables;
  std::istringstream in(text);
  std::string line;
  bool inTable = false;
  while (std::getline(in, line)) {
    const QString row = QString::fromStdString(line);
    if (row.startsWith("method  ")) {
      tables.emplace_back();
      std::getline(in, line);  // the dashes
      inTable = true;
      continue;
    }
    if (row.trimmed().isEmpty()) inTable = false;
    if (!inTable) continue;
    QStringList cells = row.split(QRegularExpression(" {2,}"), Qt::SkipEmptyParts);
    const QString name = cells.takeFirst();
    tables.back()[name] = cells;
  }
  return tables;
}

class ComparisonTest : public WindowTest {
 protected:
  void SetUp() override {
    WindowTest::SetUp();
    ASSERT_TRUE(window->openFile(kPaperFile));
    settle();
  }
  ComparisonTable* comparison() { return window->comparison(); }
  // Exports the comparison through File ▸ Export comparison table… into `file`.
  void exportTo(const QString& file) {
    dialogs->saveAnswer = file;
    for (QAction* a : window->findChildren<QAction*>())
      if (a->text().contains("comparison")) a->trigger();
    dialogs->saveAnswer.clear();
  }
  // The text of the cell at `row`, `column` of `table` (a view's model: rows as shown).
  static QString cellText(const QAbstractItemModel* table, int row, int column) {
    return table->index(row, column).data().toString();
  }
  // The row of `name` in `table` (-1: none).
  static int rowOf(const QAbstractItemModel* table, const QString& name) {
    for (int r = 0; r < table->rowCount(); ++r)
      if (cellText(table, r, 0) == name) return r;
    return -1;
  }
  // The window, then the Comparison dock floating at a size to read it, as images to look at.
  void shoot(const QString& name) {
    saveScreenshot(window.get(), name + "-window.png");
    auto* dock = window->findChild<QDockWidget*>("comparison");
    dock->setFloating(true);
    dock->resize(1300, 460);
    saveScreenshot(dock, name + "-dock.png");
  }
};

TEST_F(ComparisonTest, Table1ShowsWhatTheCostCommandPrints) {
  comparison()->tabs()->setCurrentWidget(comparison()->costTable());
  window->findChild<QDockWidget*>("comparison")->raise();
  QApplication::processEvents();
  const QAbstractItemModel* table = comparison()->costTable()->view()->model();
  ASSERT_EQ(table->rowCount(), static_cast<int>(allMethods().size()));

  const CliResult cli = runCli({"cost", "--all"});
  ASSERT_EQ(cli.code, 0) << cli.err;
  const auto tables = cliTables(cli.out);
  ASSERT_EQ(tables.size(), 2u);
  const auto& formulas = tables[0];
  const auto& times = tables[1];
  for (const MethodInfo& info : allMethods()) {
    const QString name = methodName(info.method);
    SCOPED_TRACE(name.toStdString());
    const int r = rowOf(table, name);
    ASSERT_GE(r, 0);
    const auto cell = [&](int column) { return cellText(table, r, column); };
    // times: TrajLab, paper ×2, MC68000 [ms], paper ×2 [ms], plan/seg [ms], servo step [µs],
    // CPU load, real-time.
    const QStringList& t = times.at(name);
    ASSERT_EQ(t.size(), 8);
    EXPECT_EQ(cell(CostTableView::Total), t[0]);
    EXPECT_EQ(cell(CostTableView::PaperTotal), t[1]);
    EXPECT_EQ(cell(CostTableView::Mc68000Ms), t[2]);
    EXPECT_EQ(cell(CostTableView::PaperMc68000Ms), t[3]);
    EXPECT_EQ(cell(CostTableView::PlanPerSegmentMs), t[4]);
    EXPECT_EQ(cell(CostTableView::ServoStepUs), t[5]);
    EXPECT_EQ(cell(CostTableView::CpuLoad), t[6]);
    EXPECT_EQ(cell(CostTableView::RealTime), t[7]);
    const QStringList& f = formulas.at(name);
    ASSERT_EQ(f.size(), 2);
    EXPECT_EQ(cell(CostTableView::Formula), f[0]);
    EXPECT_EQ(cell(CostTableView::PaperFormula), f[1]);
  }
  // Values, not only equal texts: the paper's example, 3-3…3 at n = 8, h = 10 (both joints).
  const int cubic = rowOf(table, methodName(Method::Cubic));
  const CliResult json = runCli({"cost", "--method", "cubic", "--json"});
  const auto parsed = nlohmann::json::parse(json.out)["methods"][0];
  const auto& planning = parsed["both_joints"]["planning"];
  EXPECT_EQ(cellText(table, cubic, CostTableView::Planning), QString("%1a %2m %3d")
                                                                 .arg(planning["add"].get<int>())
                                                                 .arg(planning["mul"].get<int>())
                                                                 .arg(planning["div"].get<int>()));
  EXPECT_EQ(cellText(table, cubic, CostTableView::RealTime), "yes");
  EXPECT_EQ(cellText(table, cubic, CostTableView::PaperFormula), "[(6+3h)a + (10+6h)m + 1d]n");
  // The line above names n and the shortest segment as `cost` does.
  const QRegularExpressionMatch shortest =
      QRegularExpression("segment of ([0-9.]+) ms").match(QString::fromStdString(cli.out));
  ASSERT_TRUE(shortest.hasMatch());
  EXPECT_TRUE(comparison()->costTable()->summary().contains("n = 8 segments, h = 10"));
  EXPECT_TRUE(comparison()->costTable()->summary().contains("(" + shortest.captured(1) + " ms)"))
      << comparison()->costTable()->summary().toStdString();

  // Sortable: by the MC68000 time, the cheapest first.
  comparison()->costTable()->view()->sortByColumn(CostTableView::Mc68000Ms, Qt::AscendingOrder);
  for (int r = 1; r < table->rowCount(); ++r)
    EXPECT_LE(cellText(table, r - 1, CostTableView::Mc68000Ms).toDouble(),
              cellText(table, r, CostTableView::Mc68000Ms).toDouble());
  shoot("compare-table1");
}

TEST_F(ComparisonTest, Table1FollowsTheScenario) {
  comparison()->tabs()->setCurrentWidget(comparison()->costTable());
  QApplication::processEvents();
  Scenario s = project()->scenario();
  s.knots.segments = 14;
  s.servoPeriod = 0.0001;
  project()->edit(s, "n = 14");
  settle();
  const CliResult cli = runCli(
      {"cost", kPaper, "--all", "--set", "knots.segments=14", "--set", "servo_period=0.0001"});
  const auto times = cliTables(cli.out)[1];
  const QAbstractItemModel* table = comparison()->costTable()->view()->model();
  for (const MethodInfo& info : allMethods()) {
    const int r = rowOf(table, methodName(info.method));
    ASSERT_GE(r, 0);
    EXPECT_EQ(cellText(table, r, CostTableView::Total), times.at(methodName(info.method))[0]);
    EXPECT_EQ(cellText(table, r, CostTableView::RealTime), times.at(methodName(info.method))[7]);
  }
}

// Broke as Table 2 did: a method that cannot run at n wrote its reason into merged cells, which
// stayed on their rows when the table was sorted. At n = 2, sorted by the MC68000 time (the
// largest first): every row shows its own method's counts (core's costTable), and the methods
// that cannot run say why, after all the others.
TEST_F(ComparisonTest, Table1SortedWithMethodsThatCannotRunShowsEachRowItsOwnMethods) {
  comparison()->tabs()->setCurrentWidget(comparison()->costTable());
  QApplication::processEvents();
  Scenario s = project()->scenario();
  s.knots.segments = 2;
  project()->edit(s, "n = 2");
  settle();
  comparison()->costTable()->view()->sortByColumn(CostTableView::Mc68000Ms, Qt::DescendingOrder);
  const Scenario& planned = window->planning()->table()->scenario;
  const QAbstractItemModel* table = comparison()->costTable()->view()->model();
  ASSERT_EQ(table->rowCount(), static_cast<int>(allMethods().size()));
  int cannot = 0;
  for (int r = 0; r < table->rowCount(); ++r) {
    const auto method =
        static_cast<Method>(table->index(r, 0).data(CellTableModel::MethodRole).toInt());
    SCOPED_TRACE(std::string(methodInfo(method).id) + " in row " + std::to_string(r));
    EXPECT_EQ(cellText(table, r, CostTableView::Name), methodName(method));
    try {
      const CostRow row = costTable(planned, 2, 10, {method}).rows.front();
      EXPECT_EQ(cannot, 0) << "a method that can run after one that cannot";
      EXPECT_EQ(cellText(table, r, CostTableView::Total).toStdString(), countsText(row.total));
      EXPECT_TRUE(table->index(r, CostTableView::Planning)
                      .data(CellTableModel::ReasonRole)
                      .toString()
                      .isEmpty());
    } catch (const std::exception&) {
      ++cannot;
      EXPECT_TRUE(cellText(table, r, CostTableView::Planning).startsWith("cannot run here: "));
      for (int c = CostTableView::Evaluation; c < CostTableView::ColumnCount; ++c)
        EXPECT_EQ(cellText(table, r, c), "") << c;
    }
  }
  EXPECT_GT(cannot, 0);
}

TEST_F(ComparisonTest, ExportsReadBackAsTheOutcomes) {
  QTemporaryDir dir;
  const std::vector<MethodOutcome>& outcomes = window->planning()->table()->outcomes;
  constexpr double kCm = 100;

  exportTo(dir.filePath("comparison.json"));
  ASSERT_TRUE(dialogs->errors.empty()) << dialogs->errors.front().toStdString();
  const auto json = nlohmann::json::parse(readFile(dir.filePath("comparison.json")).toStdString());
  ASSERT_EQ(json["methods"].size(), outcomes.size());
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const auto& entry = json["methods"][i];
    const MethodOutcome& o = outcomes[i];
    EXPECT_EQ(entry["id"], std::string(methodInfo(o.method).id));
    ASSERT_TRUE(o.result);
    const Metrics& m = o.result->metrics;
    EXPECT_DOUBLE_EQ(entry["duration_s"].get<double>(), m.duration);
    EXPECT_DOUBLE_EQ(entry["max_path_error_cm"].get<double>(), kCm * m.cartesianError.max);
    EXPECT_DOUBLE_EQ(entry["geometric"]["mean_path_error_cm"].get<double>(),
                     kCm * m.geometricCartesianError.mean);
    for (int j = 0; j < 2; ++j) {
      EXPECT_DOUBLE_EQ(entry["joints"][j]["max_path_error_deg"].get<double>(),
                       radToDeg(m.joints[j].pathError.max));
      EXPECT_DOUBLE_EQ(entry["joints"][j]["max_acc_deg_s2"].get<double>(),
                       radToDeg(m.joints[j].maxAcc));
      EXPECT_EQ(entry["joints"][j]["impulses"].size(), m.joints[j].impulses.size());
      EXPECT_EQ(entry["joints"][j]["impulse_count"].get<long>(), m.joints[j].impulseCount);
    }
  }

  exportTo(dir.filePath("comparison.csv"));
  ASSERT_TRUE(dialogs->errors.empty());
  std::istringstream csv(readFile(dir.filePath("comparison.csv")).toStdString());
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.substr(0, 47), "id,name,joint,duration_s,max_path_error_deg,max");
  size_t rows = 0;
  while (std::getline(csv, line)) {
    // id,"name",joint,duration_s,max_path_error_deg,max_path_error_cm,…,max_vel_deg_s (12th)
    const QStringList cells = QString::fromStdString(line).split(',');
    const MethodOutcome& o = outcomes[rows / 2];
    const int j = cells[2].toInt() - 1;
    EXPECT_EQ(cells[0].toStdString(), methodInfo(o.method).id);
    EXPECT_EQ(j, static_cast<int>(rows % 2));
    const Metrics& m = o.result->metrics;
    EXPECT_DOUBLE_EQ(cells[3].toDouble(), m.duration);
    EXPECT_DOUBLE_EQ(cells[4].toDouble(), radToDeg(m.joints[j].pathError.max));
    EXPECT_DOUBLE_EQ(cells[5].toDouble(), kCm * m.cartesianError.max);
    EXPECT_DOUBLE_EQ(cells[12].toDouble(), radToDeg(m.joints[j].maxVel));
    ++rows;
  }
  EXPECT_EQ(rows, 2 * outcomes.size());

  exportTo(dir.filePath("comparison.md"));
  ASSERT_TRUE(dialogs->errors.empty());
  const CliResult cli = runCli({"compare", kPaper, "--markdown"});
  EXPECT_EQ(readFile(dir.filePath("comparison.md")).toStdString(), cli.out);
  // The joint chosen in the table is the one exported (--joint worse).
  comparison()->setJoint(ComparisonTable::WorseJoint);
  exportTo(dir.filePath("worse.md"));
  EXPECT_EQ(readFile(dir.filePath("worse.md")).toStdString(),
            runCli({"compare", kPaper, "--markdown", "--joint", "worse"}).out);

  // Another extension is refused, naming it, and nothing is written.
  exportTo(dir.filePath("comparison.txt"));
  ASSERT_EQ(dialogs->errors.size(), 1u);
  EXPECT_TRUE(
      dialogs->errors[0].contains("unknown comparison format '.txt' (use .csv, .json or .md)"))
      << dialogs->errors[0].toStdString();
  EXPECT_FALSE(QFile::exists(dir.filePath("comparison.txt")));
}

TEST_F(ComparisonTest, KnotsForAnAccuracyAreCoresSearchedInTheBackground) {
  KnotsNeededView* view = comparison()->knotsNeeded();
  comparison()->tabs()->setCurrentWidget(view);
  QApplication::processEvents();
  EXPECT_TRUE(view->job()->busy() || !view->answers().empty());
  view->job()->waitForIdle();
  QApplication::processEvents();
  const AccuracyGoal goal = view->goal();
  EXPECT_EQ(goal.toleranceCm, 0.1);
  EXPECT_EQ(goal.error, KnotSpec::ErrorKind::TimeSynchronous);
  const std::vector<MethodKnots> core = knotsNeeded(loadScenario(kPaper), goal, everyMethod());
  ASSERT_EQ(view->answers().size(), core.size());
  const QAbstractItemModel* table = view->view()->model();
  for (size_t i = 0; i < core.size(); ++i) {
    SCOPED_TRACE(methodInfo(core[i].method).id);
    const int r = rowOf(table, methodName(core[i].method));
    ASSERT_GE(r, 0);
    ASSERT_EQ(view->answers()[i].search.has_value(), core[i].search.has_value());
    if (!core[i].search) {
      EXPECT_TRUE(cellText(table, r, KnotsNeededView::Segments).startsWith("cannot: "));
      continue;
    }
    EXPECT_EQ(cellText(table, r, KnotsNeededView::Segments), QString::number(core[i].search->n));
    EXPECT_EQ(cellText(table, r, KnotsNeededView::ErrorAtN),
              QString::number(core[i].search->errorAtN * 100, 'f', 4));
  }
  EXPECT_EQ(cellText(table, rowOf(table, methodName(Method::Cubic)), KnotsNeededView::Segments),
            "37");
  EXPECT_EQ(cellText(table, rowOf(table, methodName(Method::LinearOverlapped)),
                     KnotsNeededView::Segments),
            "7");
  shoot("compare-knots");
}

// Broke on a fast machine: the search ended before the edit it was to be cancelled by. Its
// results are held, so that it is under way at the edit however fast the machine is.
TEST_F(ComparisonTest, AScenarioChangeCancelsTheSearchAndStartsAgain) {
  KnotsNeededView* view = comparison()->knotsNeeded();
  view->job()->holdResults(true);
  comparison()->tabs()->setCurrentWidget(view);
  QApplication::processEvents();
  ASSERT_TRUE(view->job()->busy());
  QSignalSpy cancelled(view->job(), &BackgroundJob::cancelled);
  Scenario s = project()->scenario();
  s.knots.s = 1.5;
  project()->edit(s, "s");
  settle();
  EXPECT_EQ(cancelled.count(), 1);
  EXPECT_TRUE(view->job()->busy());  // searching again, for the new s
  view->job()->holdResults(false);
  view->job()->waitForIdle();
  QApplication::processEvents();
  ASSERT_FALSE(view->answers().empty());
  for (const MethodKnots& k : view->answers()) {
    if (k.search) {
      EXPECT_EQ(k.search->spec.s, 1.5);
    }
  }
  // A goal of its own: geometric error, 0.5 cm.
  view->setGoal({0.5, KnotSpec::ErrorKind::Geometric});
  view->job()->waitForIdle();
  QApplication::processEvents();
  for (const MethodKnots& k : view->answers()) {
    if (k.search) {
      EXPECT_EQ(k.search->spec.error, KnotSpec::ErrorKind::Geometric);
      EXPECT_LE(k.search->errorAtN, 0.005);
    }
  }
}

TEST_F(ComparisonTest, TheSearchWaitsWhileTheTabIsHidden) {
  KnotsNeededView* view = comparison()->knotsNeeded();
  EXPECT_FALSE(view->isVisible());
  EXPECT_FALSE(view->job()->busy());
  EXPECT_TRUE(view->answers().empty());
}

}  // namespace
}  // namespace trajlab
