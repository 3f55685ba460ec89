// The window's long run (issue 12): the real MainWindow with its 3D view under Xvfb, driven as a
// user drives it through a seeded random mix of edits: knot drags on the canvas, slider moves (s,
// n, tb/tf), undo and redo, method switches, methods ticked for the overlay (ghost arms), docks
// undocked and closed, and the simulation watched in the 3D view. The scenario is saved after a
// warm-up and opened again at the end; the memory then and there (settled, the 3D view in a new
// GL context, what the allocator keeps for reuse given back as the idle window gives it back) must
// agree within 10 %, malloc's blocks in use and the anonymous resident memory both, the view's
// OpenGL objects exactly.

#include <QDockWidget>
#include <QElapsedTimer>
#include <QSlider>
#include <QTableView>
#include <algorithm>
#include <iostream>
#include <random>

#include "common/memory_policy.h"
#include "compare/comparison_table.h"
#include "gl_objects.h"
#include "gl_window_fixture.h"
#include "plan/method.h"
#include "support/resident_memory.h"

namespace trajlab {
namespace {

constexpr unsigned kSeed = 12;         // the number: any seed does
constexpr double kMemoryGrowth = 0.1;  // at most 10 % more memory in use at the end
constexpr int kMostOverlaid = 3;       // methods ticked for the overlay at a time

// What the process holds at one moment.
struct Footprint {
  double anonymousMiB = 0;  // resident, anonymous
  double fileMiB = 0;       // resident, file-backed (code and data read from disk)
  double heapMiB = 0;       // of it, malloc's blocks in use
  double mainHeapMiB = 0;   // of it, the main heap's mapping (malloc's one arena)
  GlObjects gl;
  int undoSteps = 0;
};

class WindowLongRun : public GlWindowTest {
 protected:
  enum class Edit { Drag, Slider, Undo, Redo, Method, Overlay, Simulate, Dock };
  static constexpr int kKinds = 8;
  static constexpr const char* kKindNames[kKinds] = {
      "drags",         "slider moves",        "undos",       "redos", "method switches",
      "overlay ticks", "simulations watched", "dock changes"};

  void SetUp() override {
    GlWindowTest::SetUp();
    window->canvas()->setTool(WorkspaceCanvas::Tool::Select);
  }

  // `edits` edits; memory and GL objects are measured after a warm-up of at least `warmUp` of them
  // that made every kind of edit (so that the GL driver's caches have seen every kind of frame:
  // Mesa's grow with the kinds of draw it has met), and at the end.
  void run(int edits, int warmUp) {
    std::mt19937 random(kSeed);
    QElapsedTimer clock;
    clock.start();
    Footprint start;
    int started = -1;  // the edit after which `start` was measured
    const QString startFile = dir.filePath("start.trajlab");
    for (int i = 0; i < edits; ++i) {
      if (started < 0 && i >= warmUp && std::count(done_, done_ + kKinds, 0) == 0) {
        ASSERT_TRUE(window->saveTo(startFile));
        start = footprint();
        started = i;
      }
      if (i % std::max(1, edits / 10) == 0) {  // the curve, for the reader
        giveBackFreedMemory();
        std::cout << "  edit " << i << ": " << anonymousMiB() << " MiB anonymous, "
                  << heapInUseMiB() << " MiB heap in use" << std::endl;
      }
      const Edit edit = pick(random);
      QElapsedTimer editClock;
      editClock.start();
      apply(edit, random);
      QApplication::processEvents();
      spent_[static_cast<int>(edit)] += editClock.elapsed() * 1e-3;
    }
    ASSERT_GE(started, 0) << "the warm-up never made every kind of edit";
    // A method every scenario of the run can plan, so that the plots can be checked.
    pickMethod(Method::Linear);
    expectPlotsMatchCore();
    // Back where the measure began: the file saved then opened again (a scenario of more samples
    // rightly takes more memory; what must not grow is what is left of the edits in between).
    const Scenario edited = project()->scenario();
    ASSERT_TRUE(window->openFile(startFile));
    const Footprint end = footprint();
    const double seconds = clock.elapsed() * 1e-3;
    std::cout << edits << " edits (seed " << kSeed << ") in " << seconds << " s:";
    for (int kind = 0; kind < kKinds; ++kind)
      std::cout << (kind ? ", " : " ") << done_[kind] << " " << kKindNames[kind] << " ("
                << spent_[kind] << " s)";
    const auto print = [](const Footprint& f) {
      std::cout << f.anonymousMiB << " MiB anonymous (" << f.heapMiB << " MiB heap in use; "
                << f.mainHeapMiB << " MiB the main heap's mapping), " << f.fileMiB
                << " MiB file-backed, " << f.undoSteps << " undo steps, GL: " << f.gl << "\n";
    };
    std::cout << "\n  after " << started << " edits: ";
    print(start);
    std::cout << "  at the end (heap in use " << 100 * (end.heapMiB / start.heapMiB - 1)
              << " %, anonymous " << 100 * (end.anonymousMiB / start.anonymousMiB - 1) << " %): ";
    print(end);
    RecordProperty("heap_start_mib", std::to_string(start.heapMiB));
    RecordProperty("heap_end_mib", std::to_string(end.heapMiB));
    EXPECT_LE(end.heapMiB, (1 + kMemoryGrowth) * start.heapMiB);
    EXPECT_LE(end.anonymousMiB, (1 + kMemoryGrowth) * start.anonymousMiB);
    EXPECT_EQ(end.gl, start.gl);
    // Every kind of edit happened, and the edits changed the scenario.
    for (int kind = 0; kind < kKinds; ++kind) EXPECT_GT(done_[kind], 0) << "edit kind " << kind;
    EXPECT_FALSE(edited == paperExample());
  }

 private:
  // A user's mix: mostly drags and sliders, often undo, now and then the rest.
  static Edit pick(std::mt19937& random) {
    static constexpr Edit kinds[] = {Edit::Drag,   Edit::Slider,  Edit::Undo,     Edit::Redo,
                                     Edit::Method, Edit::Overlay, Edit::Simulate, Edit::Dock};
    std::discrete_distribution<int> weights({25, 25, 14, 6, 12, 5, 10, 3});
    return kinds[weights(random)];
  }

  void apply(Edit edit, std::mt19937& random) {
    switch (edit) {
      case Edit::Drag:
        dragKnot(random);
        break;
      case Edit::Slider:
        if (!moveSlider(random)) return;
        break;
      case Edit::Undo:
        trigger(QKeySequence::Undo);
        break;
      case Edit::Redo:
        trigger(QKeySequence::Redo);
        break;
      case Edit::Method:
        switchMethod(random);
        break;
      case Edit::Overlay:
        tickOverlay(random);
        break;
      case Edit::Simulate:
        watchSimulation(random);
        break;
      case Edit::Dock:
        changeDocks(random);
        break;
    }
    ++done_[static_cast<int>(edit)];
  }

  // A knot dragged by up to 25 px each way, in two moves, as a mouse does.
  void dragKnot(std::mt19937& random) {
    const std::vector<Vec2>& knots = shown().prepared.knots.point;
    const size_t k = std::uniform_int_distribution<size_t>(0, knots.size() - 1)(random);
    std::uniform_real_distribution<double> offset(-25, 25);
    const double dx = offset(random), dy = offset(random);
    WorkspaceCanvas* canvas = window->canvas();
    const QPointF from = canvas->toScreen(knots[k]), to = from + QPointF(dx, dy);
    mouse(canvas, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    mouse(canvas, QEvent::MouseMove, (from + to) / 2, Qt::NoButton, Qt::LeftButton);
    mouse(canvas, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
    mouse(canvas, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  }

  // One of s, n and tb/tf (those enabled; false when none is) moved by up to a tenth of its
  // slider; n stays within 4 … 50 (slider positions 120 … 340 of its logarithmic 1 … 10⁵), where
  // the paper example plans in the GUI thread.
  bool moveSlider(std::mt19937& random) {
    ParameterPanel* panel = window->parameters();
    std::vector<NumberField*> fields;
    for (NumberField* f : {panel->sField(), panel->segmentsField(), panel->blendField()})
      if (f->isEnabled()) fields.push_back(f);
    if (fields.empty()) return false;
    NumberField* field =
        fields[std::uniform_int_distribution<size_t>(0, fields.size() - 1)(random)];
    const bool n = field == panel->segmentsField();
    QSlider* slider = field->slider();
    const int lo = n ? 120 : slider->minimum(), hi = n ? 340 : slider->maximum();
    const int step = std::uniform_int_distribution<int>(-100, 100)(random);
    slider->setValue(std::clamp(slider->value() + step, lo, hi));
    return true;
  }

  // The Edit menu's action with the shortcut `key` (Undo, Redo).
  void trigger(QKeySequence::StandardKey key) {
    for (QAction* a : window->findChildren<QAction*>())
      if (a->shortcuts().contains(QKeySequence(key))) {
        a->trigger();
        return;
      }
    FAIL() << "no action for " << QKeySequence(key).toString().toStdString();
  }

  void switchMethod(std::mt19937& random) {
    QComboBox* box = window->parameters()->methodBox();
    const int index = std::uniform_int_distribution<int>(0, box->count() - 1)(random);
    box->setCurrentIndex(index);
    emit box->activated(index);
  }

  // A method's ✓ in Table 2 ticked, or one ticked before unticked when enough are shown.
  void tickOverlay(std::mt19937& random) {
    QAbstractItemModel* table = window->comparison()->view()->model();
    std::vector<QModelIndex> ticked, free;
    for (int row = 0; row < table->rowCount(); ++row)
      if (const QModelIndex item = table->index(row, 0); table->flags(item) & Qt::ItemIsEnabled)
        (item.data(Qt::CheckStateRole).toInt() == Qt::Checked ? ticked : free).push_back(item);
    const bool untick = ticked.size() >= kMostOverlaid || free.empty();
    std::vector<QModelIndex>& from = untick ? ticked : free;
    if (from.empty()) return;
    table->setData(from[std::uniform_int_distribution<size_t>(0, from.size() - 1)(random)],
                   untick ? Qt::Unchecked : Qt::Checked, Qt::CheckStateRole);
  }

  // The background simulation let finish, then watched: the time cursor at a few places and
  // playback for a moment, the 3D view drawing every frame.
  void watchSimulation(std::mt19937& random) {
    settle();
    Timeline* timeline = window->timeline();
    const Trajectory& motion = shown().main.trajectory;
    std::uniform_real_distribution<double> at(motion.startTime(), motion.endTime());
    for (int i = 0; i < 4; ++i) {
      timeline->setTime(at(random));
      QApplication::processEvents();
    }
    timeline->setPlaying(true);
    QTest::qWait(200);
    timeline->setPlaying(false);
    EXPECT_FALSE(window->robotView()->grabImage().isNull());
  }

  QDockWidget* dock(const QString& name) { return window->findChild<QDockWidget*>(name); }

  // The 3D dock undocked and back (Qt gives the view a new GL context each time), the plots
  // raised over it and back, or the comparison dock closed and opened.
  void changeDocks(std::mt19937& random) {
    QDockWidget* robot = dock("view3d");
    switch (std::uniform_int_distribution<int>(0, 2)(random)) {
      case 0:
        undockAndBack();
        break;
      case 1:
        dock("plots")->raise();
        QApplication::processEvents();
        robot->raise();
        break;
      case 2:
        dock("comparison")->close();
        QApplication::processEvents();
        dock("comparison")->show();
        break;
    }
    QApplication::processEvents();
  }

  // The 3D dock undocked and docked again: Qt gives the view a new GL context.
  void undockAndBack() {
    QDockWidget* robot = dock("view3d");
    robot->setFloating(true);
    ASSERT_TRUE(QTest::qWaitForWindowExposed(robot));
    robot->setFloating(false);
  }

  // Settled (planning and simulation done, the 3D view drawn), then measured: the GL objects in the
  // context the edits drew with; then memory, with the view in a new context. The GL driver keeps
  // caches in each context that grow with the kinds of frame drawn and go with the context (Mesa's
  // llvmpipe: some 40 MB after 100 edits, all of it given back with the context; heaptrack put
  // every other allocation within a few MB of the start), so memory is compared without them.
  // Compared, after the free memory is given back as the idle window does: malloc's blocks in use
  // (a leak anywhere, ours, Qt's, MuJoCo's or the driver's beyond its caches, shows there) and the
  // anonymous resident memory, which also holds what the allocator cannot give back around blocks
  // still in use (with a malloc arena per thread, 1 000 edits left it 82 % up in the threads'
  // arenas with the blocks in use 1.4 % up: see keepFreedMemory).
  Footprint footprint() {
    settle();
    EXPECT_FALSE(window->robotView()->grabImage().isNull());
    const GlObjects gl = countGlObjects(view);
    undockAndBack();
    settle();
    EXPECT_FALSE(window->robotView()->grabImage().isNull());
    giveBackFreedMemory();
    return {anonymousMiB(),
            fileBackedMiB(),
            heapInUseMiB(),
            mainHeapMiB(),
            gl,
            project()->undoStack()->count()};
  }

  int done_[kKinds] = {};      // edits made, per kind
  double spent_[kKinds] = {};  // and the time they took [s]
};

// The long run: 1 000 edits (ctest label `long`; ./trajlab.sh long-runs).
TEST_F(WindowLongRun, AThousandEditsKeepMemoryAndGlObjectsFlat) {
  run(1000, 50);
}

// Its short version for CI: the same mix, 100 edits.
TEST_F(WindowLongRun, AHundredEditsKeepMemoryAndGlObjectsFlat) {
  run(100, 30);
}

}  // namespace
}  // namespace trajlab
