// Crash recovery: the recovery copy of unsaved work (ui/project/recovery_*), its offer at start
// (ui/window/recovery_offer) and a real `trajlab` process killed with SIGKILL.

#include <QDateTime>
#include <QDir>
#include <QLockFile>
#include <QProcess>
#include <QPushButton>
#include <QStatusBar>
#include <atomic>
#include <thread>

#include "common/resource_dir.h"
#include "plan/method.h"
#include "project/recovery_copy.h"
#include "project/recovery_keeper.h"
#include "project/recovery_store.h"
#include "scenario/scenario_file.h"
#include "support/built_program.h"
#include "window_fixture.h"

namespace trajlab {
namespace {

// Answers the recovery question with `recoveryAnswer` and records what it was asked.
struct RecoveryDialogs : RecordingDialogs {
  RecoveryChoice recoveryAnswer = RecoveryChoice::Restore;
  std::vector<QString> offered;  // the work named in each question
  RecoveryChoice askRestore(QWidget*, const QString& what, const QDateTime&) override {
    offered.push_back(what);
    return recoveryAnswer;
  }
};

const QString kPaperFile = QString::fromStdString(paperExampleFile());

class RecoveryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir.isValid());
    recoveryDir = dir.filePath("recovery");
    scenarioFile = dir.filePath("fig6.json");
    ASSERT_TRUE(QFile::copy(kPaperFile, scenarioFile));
  }

  // A window keeping its recovery copies in `recoveryDir`, its dialogs answering recovery with
  // `answer`.
  std::unique_ptr<MainWindow> window(Dialogs::RecoveryChoice answer,
                                     RecoveryDialogs** dialogs = nullptr) {
    auto w = std::make_unique<MainWindow>(MainWindow::Options{
        .useSettings = false, .recoveryDir = recoveryDir, .simulateTableAlways = false});
    auto recording = std::make_unique<RecoveryDialogs>();
    recording->recoveryAnswer = answer;
    if (dialogs) *dialogs = recording.get();
    w->setDialogs(std::move(recording));
    w->show();
    w->planning()->waitForIdle();
    QApplication::processEvents();
    return w;
  }

  // The copies (*.json, files or folders) in the recovery folder.
  QStringList copies() const {
    return QDir(recoveryDir).entryList({"*.json"}, QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot);
  }

  // The scenario file with knots.s = 1.5, as `--set knots.s=1.5` makes it.
  Scenario edited() const { return loadScenario(scenarioFile.toStdString(), {"knots.s=1.5"}); }

  // A window that opened the file, made the edit, wrote its copy and ended without a clean exit
  // (destroyed unclosed, as a crash leaves it: the lock released, the copy kept).
  void crashWithUnsavedEdit() {
    auto crashed = window(Dialogs::RecoveryChoice::Later);
    ASSERT_TRUE(crashed->openFile(scenarioFile));
    crashed->project()->edit(edited(), "s = 1.5");
    ASSERT_TRUE(crashed->recovery()->writeNow());
    ASSERT_EQ(copies().size(), 1);
  }

  // A window that is offered one copy, restores it and has the edit of crashWithUnsavedEdit.
  void expectEditRestored() {
    RecoveryDialogs* dialogs = nullptr;
    auto w = window(Dialogs::RecoveryChoice::Restore, &dialogs);
    EXPECT_TRUE(w->offerRecovery());
    EXPECT_EQ(dialogs->offered.size(), 1u);
    EXPECT_EQ(w->project()->scenario(), edited());
  }

  // Starts `process` as a real trajlab with `arguments`, on the offscreen platform with its own
  // settings and recovery folders (those of this test).
  void startGui(QProcess& process, const QStringList& arguments) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("TRAJLAB_RECOVERY_DIR", recoveryDir);
    env.insert("XDG_CONFIG_HOME", dir.filePath("config"));
    env.insert("XDG_DATA_HOME", dir.filePath("data"));
    process.setProcessEnvironment(env);
    process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process.start(QString::fromStdString(builtProgram("trajlab")), arguments);
  }

  QTemporaryDir dir;
  QString recoveryDir, scenarioFile;
};

// --- The keeper: when the copy is written and deleted ---

// Broke under load: five edits 40 ms apart took longer than the 300 ms delay, and the time of the
// write was asserted in wall-clock milliseconds. Here the delay is an hour: the write is due, not
// done, later changes do not put it off, and writeNow() is what the timer calls when it is due.
// Broke again in CI: the write was due 3 600 491 ms after the change — Qt's coarse timer may be
// 5 % late; the keeper's timer is precise, and the due time never exceeds the delay.
TEST_F(RecoveryTest, KeeperWritesOneCopyAtTheDelayAfterTheFirstChangeWithTheLastEdit) {
  constexpr int kHourMs = 3600 * 1000;
  Project project;
  ViewState view;
  view.errorGain = 20;
  RecoveryKeeper keeper(
      &project, std::make_unique<RecoveryStore>(recoveryDir), [&] { return viewStateToJson(view); },
      kHourMs);
  QSignalSpy written(&keeper, &RecoveryKeeper::written);
  EXPECT_EQ(keeper.pendingWriteMs(), -1);
  Scenario s = project.scenario();
  s.knots.segments = 9;
  project.edit(s, "n");
  const int first = keeper.pendingWriteMs();
  EXPECT_GT(first, kHourMs - 60 * 1000);
  EXPECT_LE(first, kHourMs);
  QTest::qWait(50);
  for (int i = 2; i <= 5; ++i) {  // four more edits: the same write
    s.knots.segments = 8 + i;
    project.edit(s, "n");
  }
  EXPECT_LE(keeper.pendingWriteMs(), first - 40);  // not restarted by the later edits
  EXPECT_EQ(written.count(), 0);
  EXPECT_FALSE(keeper.store().hasCopy());
  ASSERT_TRUE(keeper.writeNow());
  EXPECT_EQ(written.count(), 1);
  EXPECT_EQ(keeper.pendingWriteMs(), -1);
  const RecoveryCopy copy = readRecoveryCopy(keeper.store().copyFile());
  EXPECT_EQ(copy.scenario.knots.segments, 13);
  EXPECT_EQ(viewStateFromJson(copy.scenario.viewJson).errorGain, 20);
  EXPECT_TRUE(copy.fileName.isEmpty());
  EXPECT_LE(std::abs(copy.savedAt.secsTo(QDateTime::currentDateTimeUtc())), 5);
  // A later change: another write due, a delay later.
  s.knots.segments = 20;
  project.edit(s, "n");
  EXPECT_GT(keeper.pendingWriteMs(), kHourMs - 60 * 1000);
  ASSERT_TRUE(keeper.writeNow());
  EXPECT_EQ(written.count(), 2);
  EXPECT_EQ(readRecoveryCopy(keeper.store().copyFile()).scenario.knots.segments, 20);
}

// The timer writes the copy by itself once the delay has passed (waited for, however long).
TEST_F(RecoveryTest, KeeperWritesWhenTheDelayHasPassed) {
  Project project;
  RecoveryKeeper keeper(
      &project, std::make_unique<RecoveryStore>(recoveryDir),
      [] { return viewStateToJson(ViewState{}); }, 50);
  QSignalSpy written(&keeper, &RecoveryKeeper::written);
  Scenario s = project.scenario();
  s.knots.segments = 12;
  project.edit(s, "n");
  ASSERT_TRUE(written.wait(kHangMs));
  EXPECT_EQ(keeper.pendingWriteMs(), -1);
  EXPECT_EQ(readRecoveryCopy(keeper.store().copyFile()).scenario.knots.segments, 12);
}

TEST_F(RecoveryTest, KeeperDeletesTheCopyWhenSavedOrUndoneToTheSavedState) {
  Project project;
  RecoveryKeeper keeper(
      &project, std::make_unique<RecoveryStore>(recoveryDir),
      [] { return viewStateToJson(ViewState{}); }, 100);
  Scenario s = project.scenario();
  s.knots.s = 1.5;
  project.edit(s, "s");
  QSignalSpy written(&keeper, &RecoveryKeeper::written);
  ASSERT_TRUE(written.wait(kHangMs));
  ASSERT_TRUE(keeper.store().hasCopy());
  project.save(scenarioFile, viewStateToJson(ViewState{}));
  EXPECT_FALSE(keeper.store().hasCopy());
  QTest::qWait(300);  // clean: nothing more is written
  EXPECT_FALSE(keeper.store().hasCopy());
  // Edited again, then undone to the file as saved.
  s.knots.s = 2;
  project.edit(s, "s");
  ASSERT_TRUE(written.wait(kHangMs));
  EXPECT_EQ(readRecoveryCopy(keeper.store().copyFile()).fileName,
            QFileInfo(scenarioFile).absoluteFilePath());
  project.undoStack()->undo();
  EXPECT_FALSE(project.isDirty());
  EXPECT_FALSE(keeper.store().hasCopy());
}

TEST_F(RecoveryTest, CopyIsNeverSeenHalfWritten) {
  // A scenario of 20 000 points (about 1 MB) rewritten 10 times while another thread reads the
  // copy as fast as it can: every read finds a whole copy.
  Project project;
  RecoveryKeeper keeper(
      &project, std::make_unique<RecoveryStore>(recoveryDir),
      [] { return viewStateToJson(ViewState{}); }, 100000);
  Scenario s = project.scenario();
  s.path.points.clear();
  for (int i = 0; i < 20000; ++i) {
    const double a = 1e-4 * i;
    s.path.points.push_back({0.45 * std::cos(a), 0.45 * std::sin(a)});
  }
  const QString copyFile = keeper.store().copyFile();
  std::atomic<bool> stop = false;
  std::atomic<int> whole = 0;
  std::vector<std::string> broken;
  std::thread reader([&] {
    while (!stop) {
      if (!QFileInfo::exists(copyFile)) continue;
      try {
        readRecoveryCopy(copyFile);
        ++whole;
      } catch (const std::exception& e) {
        broken.push_back(e.what());
      }
    }
  });
  for (int i = 0; i < 10; ++i) {
    s.knots.segments = 8 + i;
    project.edit(s, "n");
    ASSERT_TRUE(keeper.writeNow());
  }
  stop = true;
  reader.join();
  EXPECT_TRUE(broken.empty()) << broken.front();
  EXPECT_GT(whole, 0);
  EXPECT_EQ(readRecoveryCopy(copyFile).scenario, [&] {
    Scenario last = s;
    last.viewJson = viewStateToJson(ViewState{});
    return last;
  }());
  // Only the copy and its lock are left: no temporary.
  EXPECT_EQ(QDir(recoveryDir).entryList(QDir::Files | QDir::Hidden).size(), 2);
}

// --- The window: kept while dirty, deleted by saving and by a clean exit ---

TEST_F(RecoveryTest, WindowDeletesTheCopyOnSave) {
  auto w = window(Dialogs::RecoveryChoice::Later);
  ASSERT_NE(w->recovery(), nullptr);
  ASSERT_TRUE(w->openFile(scenarioFile));
  w->project()->edit(edited(), "s = 1.5");
  QSignalSpy written(w->recovery(), &RecoveryKeeper::written);
  ASSERT_TRUE(written.wait(kHangMs));
  EXPECT_EQ(copies().size(), 1);
  ASSERT_TRUE(w->saveTo(scenarioFile));
  EXPECT_TRUE(copies().isEmpty());
}

TEST_F(RecoveryTest, CleanExitDeletesTheCopyAndItsLock) {
  RecoveryDialogs* dialogs = nullptr;
  auto w = window(Dialogs::RecoveryChoice::Later, &dialogs);
  w->project()->edit(edited(), "s = 1.5");
  ASSERT_TRUE(w->recovery()->writeNow());
  EXPECT_EQ(copies().size(), 1);
  dialogs->answer = Dialogs::SaveChoice::Discard;  // closed, the changes discarded by the user
  EXPECT_TRUE(w->close());
  EXPECT_TRUE(copies().isEmpty());
  w.reset();
  EXPECT_TRUE(QDir(recoveryDir).entryList(QDir::Files | QDir::Hidden).isEmpty());
}

// --- The offer at start ---

TEST_F(RecoveryTest, RestoreBringsBackTheWorkAsUnsavedChangesToItsFile) {
  crashWithUnsavedEdit();
  const QString orphan = copies().front();
  RecoveryDialogs* dialogs = nullptr;
  auto w = window(Dialogs::RecoveryChoice::Restore, &dialogs);
  ASSERT_TRUE(w->offerRecovery());
  ASSERT_EQ(dialogs->offered.size(), 1u);
  EXPECT_TRUE(dialogs->offered[0].contains("fig6.json")) << dialogs->offered[0].toStdString();
  EXPECT_TRUE(dialogs->errors.empty());
  EXPECT_EQ(w->project()->scenario(), edited());
  EXPECT_EQ(w->project()->scenario().knots.s, 1.5);
  EXPECT_TRUE(w->project()->isDirty());
  EXPECT_EQ(w->project()->fileName(), QFileInfo(scenarioFile).absoluteFilePath());
  EXPECT_TRUE(w->windowTitle().startsWith("fig6.json"));
  // The old copy gave way to this window's, which holds the same work.
  ASSERT_EQ(copies().size(), 1);
  EXPECT_NE(copies().front(), orphan);
  EXPECT_EQ(readRecoveryCopy(w->recovery()->store().copyFile()).scenario.knots.s, 1.5);
  // Undo returns to the file as saved: clean, and the copy is gone.
  w->project()->undoStack()->undo();
  EXPECT_EQ(w->project()->scenario(), loadScenario(scenarioFile.toStdString()));
  EXPECT_FALSE(w->project()->isDirty());
  EXPECT_TRUE(copies().isEmpty());
}

TEST_F(RecoveryTest, RestoredUntitledWorkIsUntitledAndDirty) {
  Scenario work = paperExample();
  work.knots.segments = 12;
  {
    auto crashed = window(Dialogs::RecoveryChoice::Later);
    crashed->project()->edit(work, "n = 12");
    ASSERT_TRUE(crashed->recovery()->writeNow());
  }
  RecoveryDialogs* dialogs = nullptr;
  auto w = window(Dialogs::RecoveryChoice::Restore, &dialogs);
  ASSERT_TRUE(w->offerRecovery());
  ASSERT_EQ(dialogs->offered.size(), 1u);
  EXPECT_TRUE(dialogs->offered[0].contains("untitled")) << dialogs->offered[0].toStdString();
  EXPECT_EQ(w->project()->scenario().knots.segments, 12);
  EXPECT_TRUE(w->project()->fileName().isEmpty());
  EXPECT_TRUE(w->project()->isDirty());
}

TEST_F(RecoveryTest, RestoreBringsBackTheView) {
  ViewState view;
  {
    auto crashed = window(Dialogs::RecoveryChoice::Later);
    crashed->project()->edit(edited(), "s = 1.5");
    view = crashed->viewState();
    view.errorGain = 37;
    view.overlay = {Method::Lspb};
    crashed->applyViewState(view);
    ASSERT_TRUE(crashed->recovery()->writeNow());
  }
  auto w = window(Dialogs::RecoveryChoice::Restore);
  ASSERT_TRUE(w->offerRecovery());
  w->planning()->waitForIdle();
  EXPECT_EQ(w->viewState().errorGain, 37);
  EXPECT_EQ(w->viewState().overlay, std::vector<Method>{Method::Lspb});
}

TEST_F(RecoveryTest, DiscardDeletesTheCopy) {
  crashWithUnsavedEdit();
  RecoveryDialogs* dialogs = nullptr;
  auto w = window(Dialogs::RecoveryChoice::Discard, &dialogs);
  EXPECT_FALSE(w->offerRecovery());
  EXPECT_EQ(dialogs->offered.size(), 1u);
  EXPECT_TRUE(copies().isEmpty());
  EXPECT_EQ(w->project()->scenario(), paperExample());
  EXPECT_FALSE(w->project()->isDirty());
}

TEST_F(RecoveryTest, LaterKeepsTheCopyForTheNextStart) {
  crashWithUnsavedEdit();
  const QStringList kept = copies();
  {
    auto w = window(Dialogs::RecoveryChoice::Later);
    EXPECT_FALSE(w->offerRecovery());
    EXPECT_EQ(copies(), kept);
  }
  expectEditRestored();  // at the next start
}

TEST_F(RecoveryTest, PresetAnswerIsNotAsked) {
  crashWithUnsavedEdit();
  auto w = std::make_unique<MainWindow>(
      MainWindow::Options{.useSettings = false,
                          .recoveryDir = recoveryDir,
                          .recoveryAnswer = Dialogs::RecoveryChoice::Restore,
                          .simulateTableAlways = false});
  auto dialogs = std::make_unique<RecoveryDialogs>();
  RecoveryDialogs* recording = dialogs.get();
  w->setDialogs(std::move(dialogs));
  EXPECT_TRUE(w->offerRecovery());
  EXPECT_TRUE(recording->offered.empty());
  EXPECT_EQ(w->project()->scenario(), edited());
}

TEST_F(RecoveryTest, UnreadableCopiesAreReportedAndMovedAside) {
  crashWithUnsavedEdit();
  const QByteArray whole = readFile(QDir(recoveryDir).filePath(copies().front()));
  ASSERT_TRUE(QFile::remove(QDir(recoveryDir).filePath(copies().front())));
  const auto put = [&](const QString& name, const QByteArray& text) {
    writeFile(QDir(recoveryDir).filePath(name), text);
  };
  put("truncated.json", whole.left(whole.size() / 2));
  put("words.json", "this is not JSON");
  put("huge.json", QByteArray((16 << 20) + 1, ' '));
  put("format.json",
      QByteArray(whole).replace("\"trajlab_recovery\": 1", "\"trajlab_recovery\": 2"));
  put("scenario.json", QByteArray(whole).replace("\"s\": 1.5", "\"s\": 0.5"));
  ASSERT_TRUE(QDir(recoveryDir).mkdir("folder.json"));

  RecoveryDialogs* dialogs = nullptr;
  auto w = window(Dialogs::RecoveryChoice::Restore, &dialogs);
  EXPECT_FALSE(w->offerRecovery());
  EXPECT_TRUE(dialogs->offered.empty());
  // Each named, with what is wrong and the rule.
  const std::vector<std::pair<QString, QString>> expected{
      {"truncated.json", "not valid JSON: line"},
      {"words.json", "not valid JSON: line 1"},
      {"huge.json", "it has 16777217 bytes, more than the 16777216 TrajLab reads"},
      {"format.json",
       "trajlab_recovery = 2 must be 1 (the recovery copy format this version reads)"},
      {"scenario.json", "scenario: knots.s = 0.5"},
      {"folder.json", "it is a folder"}};
  ASSERT_EQ(dialogs->errors.size(), expected.size());
  for (const auto& [name, why] : expected) {
    const auto found =
        std::find_if(dialogs->errors.begin(), dialogs->errors.end(), [&](const QString& e) {
          return e.contains(QDir(recoveryDir).filePath(name) + ":") ||
                 e.contains(QDir(recoveryDir).filePath(name) + " ");
        });
    ASSERT_NE(found, dialogs->errors.end()) << name.toStdString();
    EXPECT_TRUE(found->contains(why)) << found->toStdString();
    EXPECT_TRUE(
        found->contains("moved aside to " + QDir(recoveryDir).filePath(name) + ".unreadable-"))
        << found->toStdString();
  }
  // Moved aside, kept, and not offered or reported again.
  EXPECT_TRUE(copies().isEmpty());
  EXPECT_EQ(QDir(recoveryDir).entryList({"*.unreadable-*"}, QDir::Files | QDir::Dirs).size(), 6);
  RecoveryDialogs* again = nullptr;
  auto next = window(Dialogs::RecoveryChoice::Restore, &again);
  EXPECT_FALSE(next->offerRecovery());
  EXPECT_TRUE(again->errors.empty());
}

// --- Several instances ---

TEST_F(RecoveryTest, RunningInstancesDoNotTakeEachOthersCopies) {
  auto first = window(Dialogs::RecoveryChoice::Restore);
  first->project()->edit(edited(), "s = 1.5");
  ASSERT_TRUE(first->recovery()->writeNow());
  RecoveryDialogs* dialogs = nullptr;
  auto second = window(Dialogs::RecoveryChoice::Restore, &dialogs);
  EXPECT_NE(second->recovery()->store().copyFile(), first->recovery()->store().copyFile());
  EXPECT_FALSE(second->offerRecovery());
  EXPECT_TRUE(dialogs->offered.empty());
  Scenario other = paperExample();
  other.knots.segments = 9;
  second->project()->edit(other, "n = 9");
  ASSERT_TRUE(second->recovery()->writeNow());
  // Two copies, each its instance's.
  EXPECT_EQ(copies().size(), 2);
  EXPECT_EQ(readRecoveryCopy(first->recovery()->store().copyFile()).scenario.knots.s, 1.5);
  EXPECT_EQ(readRecoveryCopy(second->recovery()->store().copyFile()).scenario.knots.segments, 9);
}

TEST_F(RecoveryTest, StaleLockOfAKilledProcessIsTakenOver) {
  crashWithUnsavedEdit();
  // The copy's lock as a process that is gone left it: a real lock file, its process id
  // replaced by that of a process that has ended.
  QProcess gone;
  gone.start("sh", {"-c", "echo $$"});
  ASSERT_TRUE(gone.waitForFinished(kHangMs));
  const QByteArray deadPid = gone.readAllStandardOutput().trimmed();
  QByteArray lockText;
  {
    QLockFile sample(dir.filePath("sample.lock"));
    ASSERT_TRUE(sample.tryLock(0));
    lockText = readFile(dir.filePath("sample.lock"));
  }
  lockText = deadPid + lockText.mid(lockText.indexOf('\n'));
  writeFile(QDir(recoveryDir).filePath(copies().front() + ".lock"), lockText);
  expectEditRestored();
}

// --- What the user sees ---

TEST_F(RecoveryTest, OfferDialogNamesTheWorkAndOffersRestoreDiscardLater) {
  QString text;
  QStringList buttons;
  QImage shot;
  QTimer::singleShot(0, [&] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    ASSERT_NE(box, nullptr);
    text = box->text();
    for (QAbstractButton* b : box->buttons()) buttons << b->text();
    shot = box->grab().toImage();
    for (QAbstractButton* b : box->buttons())
      if (b->text() == "Later") b->click();
  });
  Dialogs real;
  const auto choice =
      real.askRestore(nullptr, "“fig6.json” (/home/me/fig6.json)", QDateTime::currentDateTimeUtc());
  EXPECT_EQ(choice, Dialogs::RecoveryChoice::Later);
  EXPECT_TRUE(text.contains("“fig6.json” (/home/me/fig6.json)")) << text.toStdString();
  buttons.sort();
  EXPECT_EQ(buttons, (QStringList{"Discard", "Later", "Restore"}));
  ASSERT_FALSE(shot.isNull());
  if (const QByteArray out = qgetenv("TRAJLAB_SCREENSHOT_DIR"); !out.isEmpty())
    shot.save(QDir(QString::fromLocal8Bit(out)).filePath("recovery-offer.png"));
}

// --- Done when: unsaved work survives kill -9 ---

TEST_F(RecoveryTest, UnsavedWorkSurvivesKillDashNine) {
  // A real trajlab with an unsaved edit (--set).
  QProcess gui;
  startGui(gui, {"--set", "knots.s=1.5", scenarioFile});
  ASSERT_TRUE(gui.waitForStarted(kHangMs));
  QElapsedTimer clock;
  clock.start();
  while (copies().isEmpty() && clock.elapsed() < kHangMs) QTest::qWait(100);
  ASSERT_EQ(copies().size(), 1) << "no recovery copy after 30 s";
  const QString copyFile = QDir(recoveryDir).filePath(copies().front());
  EXPECT_EQ(readRecoveryCopy(copyFile).scenario.knots.s, 1.5);
  gui.kill();  // SIGKILL: no clean exit, the lock left behind
  ASSERT_TRUE(gui.waitForFinished(kHangMs));
  EXPECT_EQ(gui.exitStatus(), QProcess::CrashExit);
  EXPECT_TRUE(QFileInfo::exists(copyFile + ".lock"));

  // A second process restores it (and, ending without a clean exit, keeps it as its own copy).
  QProcess second;
  startGui(second, {"--recovery", "restore", "--screenshot", dir.filePath("shot.png")});
  ASSERT_TRUE(second.waitForFinished(kHangMs));
  EXPECT_EQ(second.exitCode(), 0);
  ASSERT_EQ(copies().size(), 1);
  EXPECT_NE(QDir(recoveryDir).filePath(copies().front()), copyFile);

  // And the window here restores that: the edited scenario, unsaved, belonging to the file.
  auto w = window(Dialogs::RecoveryChoice::Restore);
  ASSERT_TRUE(w->offerRecovery());
  EXPECT_EQ(w->project()->scenario(), edited());
  EXPECT_EQ(w->project()->scenario().knots.s, 1.5);
  EXPECT_TRUE(w->project()->isDirty());
  EXPECT_EQ(w->project()->fileName(), QFileInfo(scenarioFile).absoluteFilePath());
}

// A window killed before it had unsaved work left its lock and no copy, and every next start
// left that lock where it was: the next start recognises it at once (its process is gone) and
// removes it.
TEST_F(RecoveryTest, AKilledWindowsLockIsRemovedAtTheNextStart) {
  QProcess gui;
  startGui(gui, {scenarioFile});
  ASSERT_TRUE(gui.waitForStarted(kHangMs));
  const auto locks = [&] { return QDir(recoveryDir).entryList({"*.lock"}, QDir::Files); };
  QElapsedTimer clock;
  clock.start();
  while (locks().isEmpty() && clock.elapsed() < kHangMs) QTest::qWait(50);
  ASSERT_EQ(locks().size(), 1) << "no lock after the hang deadline";
  const QString killed = locks().front();
  gui.kill();  // SIGKILL: no clean exit, the lock left behind
  ASSERT_TRUE(gui.waitForFinished(kHangMs));
  ASSERT_EQ(locks(), QStringList{killed});
  EXPECT_TRUE(copies().isEmpty());

  // The next start: only its own lock is left.
  const RecoveryStore next(recoveryDir);
  EXPECT_EQ(locks(), QStringList{QFileInfo(next.copyFile()).fileName() + ".lock"});
}

}  // namespace
}  // namespace trajlab
