// Issue 8, the window: each test is named after what broke, and checks values.

#include <qcustomplot.h>
#include <sys/stat.h>
#include <QAbstractSpinBox>
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QFileInfo>
#include <QHeaderView>
#include <QLineEdit>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScrollBar>
#include <QStandardItemModel>
#include <QTableView>
#include <cmath>

#include "common/limits.h"

#include "compare/comparison_table.h"
#include "compare/paper_table.h"
#include "compare/ranking_chart.h"
#include "metrics/metric_columns.h"
#include "scenario/view_state.h"
#include "window/quick_start.h"

#include "common/resource_dir.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

// Table 2's columns (as ComparisonTable lays them out).
enum { ShowColumn = 0, NameColumn = 1, ErrMaxColumn = 2, AccMaxColumn = 7 };

class TrustTest : public WindowTest {
 protected:
  void activate() {
    window->activateWindow();
    QApplication::setActiveWindow(window.get());
    QApplication::processEvents();
  }
  // Table 2 as shown (sorted or not): the view's model.
  QAbstractItemModel* shownTable() { return window->comparison()->view()->model(); }
  // The row of method m in Table 2 as shown.
  int rowOf(Method m) {
    QAbstractItemModel* t = shownTable();
    for (int row = 0; row < t->rowCount(); ++row)
      if (t->index(row, NameColumn).data(Qt::UserRole).toInt() == static_cast<int>(m)) return row;
    return -1;
  }
  QModelIndex cell(Method m, int column) { return shownTable()->index(rowOf(m), column); }
  QString cellText(Method m, int column) { return cell(m, column).data().toString(); }
  // Whether the cell at `row`, `column` of Table 2 as shown is bold.
  bool bold(int row, int column) {
    return shownTable()->index(row, column).data(Qt::FontRole).value<QFont>().bold();
  }
  Scenario withSegments(int n) {
    Scenario s = project()->scenario();
    s.knots.segments = n;
    return s;
  }
};

// --- Shortcuts ---

TEST_F(TrustTest, CtrlShiftZRedoesItWasAnAmbiguousShortcut) {
  setSpin(window->parameters()->sField(), 2.0);
  project()->undoStack()->undo();
  settle();
  ASSERT_EQ(project()->scenario().knots.s, paperExample().knots.s);
  activate();
  QTest::keyClick(window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  settle();
  EXPECT_EQ(project()->scenario().knots.s, 2.0);
  EXPECT_EQ(project()->undoStack()->index(), 1);
}

TEST_F(TrustTest, CtrlShiftSOpensSaveAsItDidNothing) {
  activate();
  QTest::keyClick(window.get(), Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
  ASSERT_EQ(dialogs->saveSuggestions.size(), 1u);
  EXPECT_TRUE(dialogs->saveSuggestions[0].endsWith("scenario.json"));
}

TEST_F(TrustTest, NoShortcutIsRegisteredTwice) {
  std::map<QString, int> uses;
  for (QAction* a : window->findChildren<QAction*>())
    for (const QKeySequence& k : a->shortcuts()) ++uses[k.toString()];
  for (const auto& [key, count] : uses) EXPECT_EQ(count, 1) << key.toStdString();
}

// --- Playback keys after typing ---

TEST_F(TrustTest, SpaceHomeEndPlayAfterAValueWasTypedItBlankedTheField) {
  activate();
  QDoubleSpinBox* spin = window->parameters()->sField()->spinBox();
  spin->setFocus();
  spin->selectAll();
  QTest::keyClicks(spin, "2.5");
  QTest::keyClick(spin, Qt::Key_Return);
  settle();
  ASSERT_EQ(project()->scenario().knots.s, 2.5);
  ASSERT_TRUE(spin->hasFocus());

  window->timeline()->setTime(1.0);
  QTest::keyClick(spin, Qt::Key_Home);
  EXPECT_DOUBLE_EQ(window->timeline()->time(), shown().prepared.knots.time.front());
  QTest::keyClick(spin, Qt::Key_End);
  EXPECT_DOUBLE_EQ(window->timeline()->time(), shown().prepared.knots.time.back());
  QTest::keyClick(spin, Qt::Key_Space);
  EXPECT_TRUE(window->timeline()->playing());
  window->timeline()->setPlaying(false);
  EXPECT_EQ(spin->value(), 2.5);
  EXPECT_EQ(project()->scenario().knots.s, 2.5);
}

TEST_F(TrustTest, CtrlZAfterAValueWasTypedDidNothingUntilTheCanvasWasClicked) {
  activate();
  const double before = project()->scenario().knots.s;
  QDoubleSpinBox* spin = window->parameters()->sField()->spinBox();
  spin->setFocus();
  spin->selectAll();
  QTest::keyClicks(spin, "4.5");
  QTest::keyClick(spin, Qt::Key_Return);
  settle();
  ASSERT_EQ(project()->scenario().knots.s, 4.5);
  ASSERT_TRUE(spin->hasFocus());
  QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier);
  settle();
  EXPECT_EQ(project()->scenario().knots.s, before);
  EXPECT_DOUBLE_EQ(spin->value(), before);
  QTest::keyClick(spin, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  settle();
  EXPECT_EQ(project()->scenario().knots.s, 4.5);
}

TEST_F(TrustTest, ASpaceWhileTypingStaysInTheField) {
  activate();
  QDoubleSpinBox* spin = window->parameters()->sField()->spinBox();
  spin->setFocus();
  spin->selectAll();
  QTest::keyClicks(spin, "2");
  QTest::keyClick(spin, Qt::Key_Space);
  EXPECT_FALSE(window->timeline()->playing());
}

// --- Ranges of the panel ---

TEST_F(TrustTest, TheKnotCountTakesTheFilesRangeItStoppedAt64) {
  EXPECT_EQ(window->parameters()->segmentsField()->spinBox()->maximum(),
            limits::kMaxStoredSegments);
  project()->edit(withSegments(5000), "n = 5000");
  settle();
  EXPECT_EQ(window->parameters()->segmentsField()->value(), 5000);
  EXPECT_EQ(shown().prepared.knots.segments(), 5000);
}

TEST_F(TrustTest, ATypedValueOutOfRangeIsRefusedWithAMessageItWasDroppedSilently) {
  activate();
  NumberField* field = window->parameters()->segmentsField();
  QDoubleSpinBox* spin = field->spinBox();
  spin->setFocus();
  spin->selectAll();
  QTest::keyClicks(spin, "200000");
  QTest::keyClick(spin, Qt::Key_Return);
  settle();
  EXPECT_EQ(project()->scenario().knots.segments, 8);
  EXPECT_EQ(spin->value(), 8);
  EXPECT_TRUE(field->message().contains("200000")) << field->message().toStdString();
  EXPECT_TRUE(field->message().contains("100000")) << field->message().toStdString();
  EXPECT_EQ(project()->undoStack()->count(), 0);
}

TEST_F(TrustTest, RefusalsUseDisplayUnits) {
  activate();
  NumberField* field = window->parameters()->findChildren<NumberField*>()[0];
  for (NumberField* f : window->parameters()->findChildren<NumberField*>())
    if (f->spinBox()->suffix() == " ms") field = f;
  ASSERT_EQ(field->spinBox()->suffix(), " ms");
  field->spinBox()->setFocus();
  field->spinBox()->selectAll();
  QTest::keyClicks(field->spinBox(), "0.001");
  QTest::keyClick(field->spinBox(), Qt::Key_Return);
  EXPECT_TRUE(field->message().contains("ms")) << field->message().toStdString();
  EXPECT_EQ(project()->scenario().servoPeriod, paperExample().servoPeriod);
}

TEST_F(TrustTest, ACoreRefusalInTheWindowWasInMetres) {
  // A chord through the base: the core refuses it in SI, the window says it in cm.
  Scenario s = project()->scenario();
  s.path.points = {{0.3, 0.01}, {-0.3, 0.01}};
  s.knots.segments = 1;
  project()->edit(s, "chord");
  settle();
  const std::string error = window->planning()->error().toStdString();
  EXPECT_EQ(error,
            "path at s = 23.2739 cm of 60 cm: leaves the reachable annulus 6.8 cm ≤ r ≤ 65.6 cm "
            "at point (6.72607, 1) cm");
}

TEST_F(TrustTest, EveryBadInputClassIsRefusedByTheWindowAndTheProjectIsUntouched) {
  // The classes of the CLI's bad-input suite, opened in the window: one error naming the file and
  // the rule, the project as it was.
  const Scenario before = project()->scenario();
  const QString paper = QString::fromStdString(paperExampleFile());
  const QByteArray text = readFile(paper);
  const auto with = [&](const char* from, const QByteArray& to) {
    QByteArray changed = text;
    return changed.replace(from, to);
  };
  const QString fifo = dir.filePath("fifo.json");
  ASSERT_EQ(::mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
  const struct {
    QByteArray text;  // written to bad.json unless `file` is given
    QString file;
    QString expected;
  } cases[] = {
      {with("0.294", "1e400"), {}, "robot.l1 = 1e400: the number is beyond the range of a double"},
      {with("\"segments\": 8", "\"segments\": 4294967304"),
       {},
       "knots.segments = 4294967304 must be an integer from 1 to 1000000"},
      {with("\"servo_period\"", "\"servo_period\": 1, \"servo_period\""),
       {},
       "servo_period: the key appears twice in one object"},
      {"{\"trajlab\": 1, \"view\": " + QByteArray(5000, '[') + QByteArray(5000, ']') + "}",
       {},
       "nested deeper than 32 levels"},
      {with("0.294", "-0.294"), {}, "robot.l1 = -29.4 cm must be positive and at most 1000 cm"},
      {{}, "/dev/zero", "cannot read /dev/zero: it is not a regular file"},
      {{}, fifo, "it is not a regular file"},
  };
  for (const auto& c : cases) {
    const QString file = c.file.isEmpty() ? dir.filePath("bad.json") : c.file;
    if (c.file.isEmpty()) writeFile(file, c.text);
    dialogs->errors.clear();
    EXPECT_FALSE(window->openFile(file)) << c.expected.toStdString();
    ASSERT_EQ(dialogs->errors.size(), 1u) << c.expected.toStdString();
    EXPECT_TRUE(dialogs->errors[0].contains(c.expected)) << dialogs->errors[0].toStdString();
    EXPECT_TRUE(dialogs->errors[0].contains(QFileInfo(file).fileName()));
    EXPECT_TRUE(project()->scenario() == before);
  }
}

// --- Impossible choices and defaults ---

TEST_F(TrustTest, KnotsAtVerticesIsDisabledOnAFreehandPathItWasOfferedThenRefused) {
  Scenario s = project()->scenario();
  s.path.type = PathSpec::Type::Freehand;
  s.path.points = {{0.45, 0.2}, {0.46, 0.1}, {0.45, 0.0}, {0.44, -0.1}};
  project()->edit(s, "freehand");
  settle();
  auto* model = qobject_cast<QStandardItemModel*>(window->parameters()->knotModeBox()->model());
  ASSERT_NE(model, nullptr);
  EXPECT_FALSE(model->item(1)->isEnabled());
  project()->undoStack()->undo();
  settle();
  EXPECT_TRUE(model->item(1)->isEnabled());
}

TEST_F(TrustTest, SetStartStopAlphaPlansWithItsDefaultItFailedAtOnce) {
  pickMethod(Method::LspbCubic);
  ASSERT_TRUE(window->planning()->error().isEmpty());
  window->parameters()->alphaBox()->click();
  settle();
  ASSERT_TRUE(project()->scenario().planner.alpha.has_value());
  EXPECT_TRUE(window->planning()->error().isEmpty()) << window->planning()->error().toStdString();
  EXPECT_EQ(shown().main.settings.alpha, project()->scenario().planner.alpha);
}

// --- Invalid combination: every method that can run is planned ---

TEST_F(TrustTest, AnInvalidCombinationPlansEveryOtherMethodTable2KeptOldValuesUnmarked) {
  pickMethod(Method::Block434);
  setSpin(window->parameters()->segmentsField(), 2);
  ASSERT_FALSE(window->planning()->error().isEmpty());
  const auto table = window->planning()->table();
  ASSERT_TRUE(table);
  EXPECT_FALSE(window->planning()->tableIsStale());
  int planned = 0;
  for (const MethodOutcome& o : table->outcomes) {
    if (!o.result) continue;
    ++planned;
    EXPECT_EQ(o.result->trajectory.pieces().front().t0, 0.0);
    EXPECT_EQ(o.result->samples.size(), prepare(project()->scenario()).reference.t.size());
  }
  const auto expected = compareMethods(prepare(project()->scenario()), everyMethod());
  int expectedPlanned = 0;
  for (const MethodOutcome& o : expected) expectedPlanned += o.result.has_value();
  EXPECT_EQ(planned, expectedPlanned);
  EXPECT_GT(planned, 0);
  EXPECT_LT(planned, static_cast<int>(expected.size()));
  EXPECT_TRUE(cellText(Method::Block434, ErrMaxColumn).contains("needs at least"));
  EXPECT_FALSE(cellText(Method::Linear, ErrMaxColumn).contains("cannot"));
  // The canvas and plots keep the last valid plan of the scenario's own method.
  EXPECT_EQ(shown().prepared.knots.segments(), 8);
}

TEST_F(TrustTest, ABadScenarioMarksTable2AsStale) {
  Scenario s = project()->scenario();
  s.path.points = {{0.01, 0.0}, {0.4, 0.0}};  // through the base: cannot be prepared
  project()->edit(s, "through the base");
  settle();
  EXPECT_TRUE(window->planning()->tableIsStale());
  EXPECT_TRUE(window->comparison()->note().contains("Not planned"))
      << window->comparison()->note().toStdString();
}

// --- Large inputs: background, progress, Cancel, File ▸ New ---

TEST_F(TrustTest, ALargeScenarioPlansInTheBackgroundItFrozeTheWindow) {
  QSignalSpy progress(window->planning(), &Planning::progress);
  project()->edit(withSegments(limits::kMaxStoredSegments), "n = 100000");
  EXPECT_TRUE(window->planning()->busy());  // the edit returned before the plan finished
  EXPECT_EQ(shown().prepared.knots.segments(), 8);
  settle();
  EXPECT_FALSE(window->planning()->busy());
  EXPECT_EQ(shown().prepared.knots.segments(), limits::kMaxStoredSegments);
  ASSERT_GE(progress.count(), 2);
  EXPECT_DOUBLE_EQ(progress.last().first().toDouble(), 1.0);
}

TEST_F(TrustTest, CancelStopsALargePlanAndKeepsTheLastResult) {
  project()->edit(withSegments(limits::kMaxStoredSegments), "n = 100000");
  ASSERT_TRUE(window->planning()->busy());
  window->planning()->cancel();
  settle();
  EXPECT_FALSE(window->planning()->busy());
  EXPECT_TRUE(window->planning()->error().contains("cancelled"));
  EXPECT_EQ(shown().prepared.knots.segments(), 8);
}

TEST_F(TrustTest, FileNewRecoversFromALargePlanItDidNot) {
  project()->edit(withSegments(limits::kMaxStoredSegments), "n = 100000");
  ASSERT_TRUE(window->planning()->busy());
  window->newProject();  // discards the edit
  // The paper example plans at once or in the background, as the machine's measured speed
  // predicts (a wall-clock estimate: under load it may go to the background); either way the
  // large plan is dropped and the window ends idle with the paper example.
  settle();
  EXPECT_FALSE(window->planning()->busy());
  EXPECT_TRUE(project()->scenario() == paperExample());
  EXPECT_EQ(shown().prepared.knots.segments(), 8);
  EXPECT_TRUE(window->planning()->error().isEmpty());
}

// --- The view a file sets ---

TEST_F(TrustTest, AViewCentreOf1e16IsRefusedNamingTheKeyTheGridLoopHung) {
  const QString file = dir.filePath("far.json");
  ASSERT_TRUE(window->saveTo(file));
  QByteArray text = readFile(file);
  const int at = text.indexOf("\"view\"");
  ASSERT_GE(at, 0);
  text = text.left(at) +
         R"("view": {"canvas_center_m": [1e16, 0], "canvas_scale_px_per_m": 400}})" + "\n";
  writeFile(file, text);
  setSpin(window->parameters()->sField(), 2.5);
  const Scenario before = project()->scenario();
  EXPECT_FALSE(window->openFile(file));
  ASSERT_EQ(dialogs->errors.size(), 1u);
  EXPECT_TRUE(dialogs->errors[0].contains("view.canvas_center_m"))
      << dialogs->errors[0].toStdString();
  EXPECT_TRUE(dialogs->errors[0].contains("far.json"));
  EXPECT_TRUE(project()->scenario() == before);
}

TEST_F(TrustTest, TheGridIsPaintedFarFromTheOriginItNeverAdvanced) {
  // Even a centre the canvas itself is asked for (it clamps) paints in bounded time.
  window->canvas()->setView(Vec2(1e16, -1e16), 400);
  EXPECT_LE(std::abs(window->canvas()->viewCenter().x()), kMaxViewCenterM);
  EXPECT_FALSE(window->canvas()->grab().isNull());
}

TEST(ViewState, EveryNumberIsFiniteAndInRangeElseTheKeyIsNamed) {
  const std::pair<const char*, const char*> bad[] = {
      {R"({"canvas_center_m": [1e16, 0], "canvas_scale_px_per_m": 400})", "view.canvas_center_m"},
      {R"({"canvas_center_m": [0, 0], "canvas_scale_px_per_m": 1e300})",
       "view.canvas_scale_px_per_m"},
      {R"({"canvas_center_m": [0, 0]})", "view.canvas_scale_px_per_m"},
      {R"({"canvas_center_m": "here", "canvas_scale_px_per_m": 400})", "view.canvas_center_m"},
      {R"({"error_gain": 0})", "view.error_gain"},
      {R"({"error_gain": "big"})", "view.error_gain"},
      {R"({"time_s": 1e300})", "view.time_s"},
      {R"({"overlay": "linear"})", "view.overlay"},
  };
  for (const auto& [json, key] : bad) {
    try {
      viewStateFromJson(json);
      ADD_FAILURE() << "accepted " << json;
    } catch (const Error& e) {
      EXPECT_TRUE(std::string(e.what()).starts_with(key)) << e.what();
    }
  }
  const ViewState ok = viewStateFromJson(
      R"({"canvas_center_m": [0.3, -0.1], "canvas_scale_px_per_m": 500, "error_gain": 25,
          "overlay": ["lspb", "no-such-method"], "time_s": 1.5})");
  ASSERT_TRUE(ok.canvasCenter);
  EXPECT_EQ(*ok.canvasCenter, Vec2(0.3, -0.1));
  EXPECT_EQ(ok.canvasScale, 500);
  EXPECT_EQ(ok.errorGain, 25);
  EXPECT_EQ(ok.overlay, std::vector<Method>{Method::Lspb});
  EXPECT_EQ(ok.time, 1.5);
}

// --- Plots ---

TEST_F(TrustTest, ThePositionPlotDrawsTheJointLimits) {
  const auto& limits = project()->scenario().robot.jointLimitsDeg;
  const std::vector<std::pair<int, double>> expected{
      {0, limits[0][0]}, {0, limits[0][1]}, {1, limits[1][0]}, {1, limits[1][1]}};
  EXPECT_EQ(window->plots()->limitLines(), expected);
  Scenario s = project()->scenario();
  s.robot.jointLimitsDeg[1] = {-150, 170};
  project()->edit(s, "limits");
  settle();
  EXPECT_EQ(window->plots()->limitLines()[2], std::make_pair(1, -150.0));
  EXPECT_EQ(window->plots()->limitLines()[3], std::make_pair(1, 170.0));
}

TEST_F(TrustTest, OverlaidMethodsImpulsesAreDrawnTheyWereNot) {
  pickMethod(Method::Cubic);  // no velocity jumps of its own
  ASSERT_EQ(window->plots()->impulseArrows(), 0);
  window->comparison()->setOverlay({Method::Linear});
  emit window->comparison()->overlayChanged();
  settle();
  const PlanResult linear = planMethod(prepare(project()->scenario()), Method::Linear);
  const int expected = static_cast<int>(linear.metrics.joints[0].impulses.size() +
                                        linear.metrics.joints[1].impulses.size());
  EXPECT_EQ(window->plots()->impulseArrows(), expected);
}

// Issue 11: where the acceleration jumps (C1) and where the velocity jumps (C0) is marked at the
// knots under the acceleration row, as Table 2's continuity column counts them.
TEST_F(TrustTest, TheKnotsWhereTheMotionIsNotC2AreMarked) {
  for (Method method : {Method::LinearOverlapped, Method::Cubic, Method::Linear}) {
    pickMethod(method);
    const std::vector<Continuity>& continuity = shown().main.metrics.continuity;
    const auto& marks = window->plots()->continuityMarks();
    int below = 0;
    for (Continuity c : continuity) below += c != Continuity::C2;
    EXPECT_EQ(static_cast<int>(marks.size()), below) << methodInfo(method).id;  // 9 knots: room
    for (const auto& [k, name] : marks)
      EXPECT_EQ(name.toStdString(), continuityName(continuity.at(k))) << k;
  }
  pickMethod(Method::Linear);
  EXPECT_EQ(window->plots()->continuityMarks().front().second, "C0");
}

// Issue 11: Table 2 as a ranking — the bars are the table's own values, best first.
TEST_F(TrustTest, TheRankingChartShowsTheTablesValuesBestFirst) {
  RankingChart* ranking = window->comparison()->ranking();
  const auto& bars = ranking->bars();
  ASSERT_EQ(bars.size(), allMethods().size());  // every method plans on the paper example
  for (std::size_t i = 1; i < bars.size(); ++i) EXPECT_LE(bars[i - 1].second, bars[i].second);
  EXPECT_EQ(bars.front().first.toStdString(), "Linear + 3-2(3)…3");
  EXPECT_NEAR(bars.front().second, 0.181, 5e-4);  // θ2's max path error [°], as in Table 2
  // max |θ̈|: the methods with impulses (δ(t)) have no bar.
  ranking->columnChoice()->setCurrentIndex(3);
  EXPECT_LT(ranking->bars().size(), allMethods().size());
  EXPECT_GE(ranking->bars().size(), 8u);
}

// Issue 21: each bar carries its value, written with the column's decimals (as Table 2 writes it).
TEST_F(TrustTest, TheRankingBarsCarryTheirValuesTheyHadNone) {
  RankingChart* ranking = window->comparison()->ranking();
  const std::pair<int, MetricId> shownColumns[] = {{0, MetricId::PathErrorMax},
                                                   {3, MetricId::MaxAcc}};
  for (const auto& [choice, id] : shownColumns) {
    ranking->columnChoice()->setCurrentIndex(choice);
    const auto& bars = ranking->bars();
    const QStringList& labels = ranking->valueLabels();
    ASSERT_EQ(labels.size(), static_cast<int>(bars.size()));
    for (std::size_t i = 0; i < bars.size(); ++i)
      EXPECT_EQ(labels[static_cast<int>(i)],
                QString::number(bars[i].second, 'f', metricColumn(id).windowDecimals))
          << bars[i].first.toStdString();
  }
  ranking->columnChoice()->setCurrentIndex(0);
  EXPECT_EQ(ranking->valueLabels().front().toStdString(), "0.181");  // θ2's max error [°]
  EXPECT_EQ(ranking->valueLabels().front(), cellText(Method::LinearOverlapped, ErrMaxColumn));
}

// The box a QCPItemText draws its text in [px], from the item as QCustomPlot lays it out.
QRectF drawnBox(const QCPItemText& item) {
  const QRect text =
      QFontMetrics(item.font())
          .boundingRect(QRect(), Qt::TextDontClip | item.textAlignment(), item.text());
  const QSizeF size = text.marginsAdded(item.padding()).size();
  const Qt::Alignment at = item.positionAlignment();
  QPointF topLeft = item.position->pixelPosition();
  if (at & Qt::AlignHCenter) topLeft.rx() -= size.width() / 2;
  if (at & Qt::AlignRight) topLeft.rx() -= size.width();
  if (at & Qt::AlignVCenter) topLeft.ry() -= size.height() / 2;
  if (at & Qt::AlignBottom) topLeft.ry() -= size.height();
  return {topLeft, size};
}

// Issue 21: on linear interpolation (an impulse at every knot, both joints) the δ labels
// overlapped; now no two label boxes meet, every box lies in the acceleration row, and the labels
// together name every impulse (a merged label its count, "δθ1 ×3, max 32.7°/s").
TEST_F(TrustTest, DeltaLabelsNeverOverlapAndNameEveryImpulseTheyOverlapped) {
  pickMethod(Method::Linear);
  for (int segments : {8, 30}) {
    project()->edit(withSegments(segments), "segments");
    settle();
    SCOPED_TRACE(segments);
    const auto& joints = shown().main.metrics.joints;
    const int impulses = static_cast<int>(joints[0].impulses.size() + joints[1].impulses.size());
    ASSERT_GE(impulses, 2 * (segments - 1));  // every interior knot, both joints
    std::vector<QRectF> boxes;
    int named = 0;
    QCustomPlot* plot = window->plots()->plot();
    const QRect row = plot->axisRects().at(PlotPanel::Acceleration)->rect();
    for (int i = 0; i < plot->itemCount(); ++i) {
      const auto* text = qobject_cast<QCPItemText*>(plot->item(i));
      if (!text || !text->text().startsWith("δ")) continue;
      boxes.push_back(drawnBox(*text));
      const QRegularExpressionMatch count = QRegularExpression("×(\\d+)").match(text->text());
      named += count.hasMatch() ? count.captured(1).toInt() : 1;
      EXPECT_TRUE(QRectF(row).contains(boxes.back())) << text->text().toStdString();
    }
    EXPECT_EQ(static_cast<int>(boxes.size()), window->plots()->impulseLabels().size());
    EXPECT_EQ(named, impulses);
    for (std::size_t a = 0; a < boxes.size(); ++a)
      for (std::size_t b = a + 1; b < boxes.size(); ++b)
        EXPECT_FALSE(boxes[a].intersects(boxes[b]))
            << window->plots()->impulseLabels()[static_cast<int>(a)].toStdString() << " / "
            << window->plots()->impulseLabels()[static_cast<int>(b)].toStdString();
    EXPECT_EQ(window->plots()->impulseArrows(), impulses);
  }
}

// Issue 21: with many knots the canvas's knot labels crowded, and at the canvas's edge they were
// cut. Now no two labels meet, every one lies inside the canvas, the first and last are labelled,
// also when the path runs along the canvas's edge.
TEST_F(TrustTest, KnotLabelsAreThinnedAndKeptInsideTheCanvasTheyCrowdedAndWereCut) {
  const auto expectReadable = [&](const char* what) -> std::size_t {
    SCOPED_TRACE(what);
    WorkspaceCanvas* canvas = window->canvas();
    const auto labels = canvas->knotLabels();
    const int n = shown().prepared.knots.segments();
    EXPECT_GE(labels.size(), 2u);
    if (labels.size() < 2) return labels.size();
    EXPECT_EQ(labels.front().knot, 0);
    EXPECT_EQ(labels.back().knot, n);
    for (std::size_t a = 0; a < labels.size(); ++a) {
      EXPECT_TRUE(QRectF(canvas->rect()).contains(labels[a].box)) << "P" << labels[a].knot;
      for (std::size_t b = a + 1; b < labels.size(); ++b)
        EXPECT_FALSE(labels[a].box.intersects(labels[b].box))
            << "P" << labels[a].knot << " / P" << labels[b].knot;
    }
    return labels.size();
  };
  project()->edit(withSegments(200), "segments");
  settle();
  const std::size_t fitted = expectReadable("fitted");
  EXPECT_LT(fitted, 100u);  // thinned
  EXPECT_GE(fitted, 3u);
  // The path (x ≈ const on the paper example) 3 px from the canvas's right edge.
  WorkspaceCanvas* canvas = window->canvas();
  const double knotX = shown().prepared.knots.point.front().x();
  const double scale = canvas->viewScale();
  canvas->setView({knotX - (canvas->width() / 2.0 - 3) / scale, canvas->viewCenter().y()}, scale);
  expectReadable("at the right edge");
  project()->edit(withSegments(8), "segments");
  settle();
  canvas->fitToView();
  EXPECT_EQ(expectReadable("8 knots"), 9u);  // room for every one
}

// --- Table 2 ---

TEST_F(TrustTest, MaxAccelerationOfLinearReadsDeltaItRead0) {
  EXPECT_EQ(cellText(Method::Linear, AccMaxColumn), "δ(t)");
  EXPECT_NE(cellText(Method::Cubic, AccMaxColumn), "δ(t)");
}

TEST_F(TrustTest, TickingAMethodKeepsTheTableWhereItWasItScrolledBack) {
  window->resize(1000, 700);
  QApplication::processEvents();
  QScrollBar* bar = window->comparison()->view()->verticalScrollBar();
  ASSERT_GT(bar->maximum(), 0) << "the table must scroll for this test";
  bar->setValue(bar->maximum());
  shownTable()->setData(cell(Method::GlobalSpline, ShowColumn), Qt::Checked, Qt::CheckStateRole);
  settle();
  EXPECT_EQ(bar->value(), bar->maximum());
  EXPECT_EQ(window->comparison()->overlay(), std::vector<Method>{Method::GlobalSpline});
}

TEST_F(TrustTest, Table2SwitchesBetweenPlannedAndTrackedValues) {
  // Every method's tracked Table 2 comes from the simulated SCARA (a second simulation stage), run
  // here once the table shows tracked values (this window simulates them on demand).
  const auto planned = [&] {
    for (const MethodOutcome& o : window->planning()->table()->outcomes)
      if (o.method == Method::Cubic) return o.result->metrics.joints[1].pathError.max;
    return 0.0;
  }();
  EXPECT_EQ(cellText(Method::Cubic, ErrMaxColumn), QString::number(radToDeg(planned), 'f', 3));
  ASSERT_TRUE(window->planning()->simulation());
  EXPECT_TRUE(window->planning()->simulation()->tracked.empty());
  window->comparison()->setValues(ComparisonTable::TrackedValues);
  settle();
  const auto simulation = window->planning()->simulation();
  ASSERT_TRUE(simulation);
  ASSERT_EQ(simulation->table, window->planning()->table());
  ASSERT_EQ(simulation->tracked.size(), allMethods().size());
  const double tracked = simulation->tracked.at(Method::Cubic).joints[1].pathError.max;
  EXPECT_EQ(cellText(Method::Cubic, ErrMaxColumn), QString::number(radToDeg(tracked), 'f', 3));
  EXPECT_NE(tracked, planned);
  window->comparison()->setValues(ComparisonTable::PlannedValues);
  EXPECT_EQ(cellText(Method::Cubic, ErrMaxColumn), QString::number(radToDeg(planned), 'f', 3));
}

// The window's default: Table 2's tracked values are simulated with every plan, unasked.
TEST(TrustWindow, Table2IsSimulatedWithEveryPlanByDefault) {
  MainWindow window(MainWindow::Options{.useSettings = false});
  window.show();
  window.planning()->waitForIdle();
  const auto simulation = window.planning()->simulation();
  ASSERT_TRUE(simulation);
  EXPECT_EQ(simulation->table, window.planning()->table());
  EXPECT_EQ(simulation->tracked.size(), allMethods().size());
}

TEST_F(TrustTest, Table2SortsByAColumnAndHighlightsTheBest) {
  QHeaderView* header = window->comparison()->view()->horizontalHeader();
  QAbstractItemModel* t = shownTable();
  header->sectionClicked(ErrMaxColumn);
  settle();
  double previous = -1;
  int planned = 0;
  for (int row = 0; row < t->rowCount(); ++row) {
    bool ok = false;
    const double v = t->index(row, ErrMaxColumn).data().toString().toDouble(&ok);
    if (!ok) continue;
    EXPECT_GE(v, previous) << "row " << row;
    previous = v;
    ++planned;
  }
  EXPECT_GT(planned, 10);
  EXPECT_TRUE(bold(0, ErrMaxColumn));  // the smallest error, highlighted
  EXPECT_FALSE(bold(t->rowCount() - 1, ErrMaxColumn));
  header->sectionClicked(ErrMaxColumn);  // again: descending
  settle();
  EXPECT_TRUE(bold(planned - 1, ErrMaxColumn));
}

TEST_F(TrustTest, TheWorseJointShowsTheLargerOfTheTwo) {
  window->comparison()->setJoint(ComparisonTable::WorseJoint);
  for (const MethodOutcome& o : window->planning()->table()->outcomes) {
    const auto& j = o.result->metrics.joints;
    const double worse = radToDeg(std::max(j[0].pathError.max, j[1].pathError.max));
    EXPECT_EQ(cellText(o.method, ErrMaxColumn), QString::number(worse, 'f', 3));
  }
}

TEST_F(TrustTest, Table2SaysWhenTheJointNotShownIsWorse) {
  int worse = 0;
  for (const MethodOutcome& o : window->planning()->table()->outcomes)
    worse += o.result->metrics.joints[0].pathError.max > o.result->metrics.joints[1].pathError.max;
  ASSERT_GT(worse, 0);
  EXPECT_TRUE(window->comparison()->note().contains(QString("θ1, not shown")))
      << window->comparison()->note().toStdString();
  EXPECT_TRUE(window->comparison()->note().contains(QString("%1 of").arg(worse)));
}

TEST_F(TrustTest, ThePapersTable2IsBesideTrajLabsOnThePaperExample) {
  QWidget* paper = window->comparison()->paperTable()->parentWidget();
  EXPECT_TRUE(paper->isVisible());
  setSpin(window->parameters()->sField(), 2.0);
  EXPECT_FALSE(paper->isVisible());
  pickMethod(Method::Lspb);
  project()->undoStack()->undo();  // the method
  project()->undoStack()->undo();  // s
  settle();
  EXPECT_TRUE(paper->isVisible());
}

// --- Drawing, files, help, layout ---

TEST_F(TrustTest, ANewPathRenamesTheScenarioItKeptTheOldName) {
  drawLine(Vec2(0.40, 0.25), Vec2(0.42, -0.20));
  EXPECT_EQ(project()->scenario().name, "Drawn line");
  project()->undoStack()->undo();
  EXPECT_EQ(project()->scenario().name, paperExample().name);
}

TEST_F(TrustTest, DialogsDoNotOpenInTheExamplesFolderTheExportDialogDid) {
  const QString example = QString::fromStdString(paperExampleFile());
  ASSERT_TRUE(QFileInfo::exists(example));
  ASSERT_TRUE(window->openFile(example));
  const QString examples = QFileInfo(example).absolutePath();
  EXPECT_NE(QDir(window->lastDir()).canonicalPath(), QDir(examples).canonicalPath());
  // A folder the user saved to is where the next export opens.
  ASSERT_TRUE(window->saveTo(dir.filePath("mine.json")));
  EXPECT_EQ(QDir(window->lastDir()).canonicalPath(), QDir(dir.path()).canonicalPath());
}

TEST_F(TrustTest, HelpHasAQuickStartNamingEveryToolKey) {
  const QString text = quickStartHtml();
  QMenu* tools = nullptr;
  for (QAction* a : window->menuBar()->actions())
    if (a->text().remove('&') == "Tools") tools = a->menu();
  ASSERT_NE(tools, nullptr);
  ASSERT_GE(tools->actions().size(), 5);
  for (QAction* a : tools->actions())
    EXPECT_TRUE(text.contains("<b>" + a->shortcut().toString() + "</b>"))
        << a->shortcut().toString().toStdString();
  for (const char* key : {"Space", "PageUp", "Home", "Ctrl+Shift+Z"})
    EXPECT_TRUE(text.contains(key)) << key;
}

TEST_F(TrustTest, DockSizesComeBackWhenTheWindowGrowsTheyStayedSqueezed) {
  QDockWidget* plots = nullptr;
  QDockWidget* table = nullptr;
  for (QDockWidget* d : window->findChildren<QDockWidget*>()) {
    if (d->objectName() == "plots") plots = d;
    if (d->objectName() == "comparison") table = d;
  }
  ASSERT_TRUE(plots && table);
  const int width = plots->width(), height = table->height();
  window->resize(window->minimumSizeHint());
  QApplication::processEvents();
  ASSERT_LT(plots->width(), width);
  window->resize(1400, 900);
  QApplication::processEvents();
  EXPECT_NEAR(plots->width(), width, 12);
  EXPECT_NEAR(table->height(), height, 12);
}

TEST_F(TrustTest, TheLegendFitsAtTheMinimumWindowSizeItWasCut) {
  window->resize(window->minimumSizeHint());
  QApplication::processEvents();
  QCustomPlot* plot = window->plots()->plot();
  plot->replot();
  auto* top = qobject_cast<QCPLayoutGrid*>(plot->plotLayout()->element(0, 0));
  ASSERT_NE(top, nullptr);
  auto* legend = qobject_cast<QCPLegend*>(top->element(0, 0));
  ASSERT_NE(legend, nullptr);
  ASSERT_GE(legend->itemCount(), 3);
  EXPECT_LE(legend->outerRect().right(), plot->width());
  for (int i = 0; i < legend->itemCount(); ++i)
    EXPECT_LE(legend->item(i)->outerRect().right(), plot->width()) << i;
}

}  // namespace
}  // namespace trajlab
