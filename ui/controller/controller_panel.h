#pragma once
// The Controller dock: streams the project's scenario to a dual-CPU pulse controller (or its
// emulator) and shows how it goes. The link (TCP or serial), the controller's HELLO, a local
// emulator to try it without hardware, the mode (ticks, or knots in joint or Cartesian space; the
// method is the scenario's own), Stream / Stop / E-stop, live gauges, commanded against reported
// positions, and the end in words. Everything that blocks runs in two worker threads (the link's,
// controller_worker.h, and the emulator's, emulator_worker.h); the planning and the protocol are
// core's (makeStreamJob, HostSession, runSession).

#include <QString>
#include <QWidget>
#include <atomic>
#include <memory>
#include <optional>
#include <utility>

#include "host/host_session.h"
#include "host/stream_job.h"
#include "link/messages.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QScrollArea;
class QSplitter;
class QThread;

namespace trajlab {

class ControllerWorker;
class EmulatorWorker;
class LinkForm;
class Project;
class StreamGauges;
class StreamPlot;

class ControllerPanel : public QWidget {
  Q_OBJECT
 public:
  // Where the panel is: the link and a stream on it. Everything shown — the buttons, the link's
  // status, the result line and its colour, the gauges — follows from it (showPhase).
  enum class Phase {
    Idle,        // no link: none opened yet, closed on request, or an open that failed
    Connecting,  // opening the link and waiting for the HELLO
    Connected,   // the link open, ready (the last stream's end shown, if one ran on it)
    Exporting,   // making the job of Export ticks…
    Planning,    // making the job of a stream
    Running,     // streaming
    Stopping,    // streaming, STOP asked: the axes ramp down
    Estopping,   // streaming, ESTOP asked
    LinkLost,    // the link closed unasked (the last stream can be exported as far as it went)
  };
  // The local emulator's own phase (it runs whether or not the link is to it).
  enum class EmulatorPhase {
    Off,          // not running: never started, or stopped (its totals shown)
    Failed,       // not running: its start failed (why, in red)
    Starting,     // the program starting
    Running,      // running on emulatorAddress_
    ClosingLink,  // to stop: our link to it closes first, so that its end is no lost link
    Stopping,     // the program stopping
  };

  // Streams `project`'s scenario (a copy taken when Stream is pressed).
  explicit ControllerPanel(const Project* project, QWidget* parent = nullptr);
  // An E-stop to a running stream, then the link closed and the emulator stopped (waits for the
  // worker threads).
  ~ControllerPanel() override;

  Phase phase() const { return phase_; }
  EmulatorPhase emulatorPhase() const { return emulatorPhase_; }
  bool isConnected() const;
  // A job being made (to stream or export) or streamed.
  bool isStreaming() const;
  bool emulatorRunning() const;
  // The connected controller's HELLO (none when not connected).
  const std::optional<Hello>& hello() const { return hello_; }
  // The last job made (streamed or exported), or null.
  std::shared_ptr<const StreamJob> job() const { return job_; }
  // The last stream's report on this link (none before it ends, and after a new link opened).
  std::optional<StreamReport> report() const;
  // The controller's state from the last progress update (none without a stream on this link,
  // and once the link closed).
  std::optional<ControllerState> state() const;
  // The result line as shown: the report, or why nothing was sent.
  QString resultText() const;
  // The emulator's output as shown (its log, then its totals once stopped).
  QString emulatorLog() const;

  // The parts, for tests and screenshots.
  LinkForm* linkForm() const { return form_; }
  QComboBox* modeBox() const { return mode_; }
  QComboBox* spaceBox() const { return space_; }
  QCheckBox* fastBox() const { return fast_; }
  // What the local controller button starts: the emulator (0) or the simulated board (1).
  QComboBox* localKindBox() const { return local_; }
  QLineEdit* emulatorOptionsField() const { return emulatorOptions_; }
  QPushButton* connectButton() const { return connect_; }
  QPushButton* disconnectButton() const { return disconnect_; }
  QPushButton* streamButton() const { return stream_; }
  QPushButton* stopButton() const { return stop_; }
  QPushButton* estopButton() const { return estop_; }
  QPushButton* emulatorButton() const { return emulator_; }
  QPushButton* exportButton() const { return export_; }
  QLabel* helloLabel() const { return helloLabel_; }
  QLabel* emulatorStatusLabel() const { return emulatorStatus_; }
  QLabel* linkStatusLabel() const { return linkStatus_; }
  QLabel* resultLabel() const { return result_; }
  StreamGauges* gauges() const { return gauges_; }
  StreamPlot* plot() const { return plot_; }

 public slots:
  // Opens the link the form names (its complaint is shown under it when it is malformed).
  void connectToController();
  void disconnectFromController();
  // Starts trajlab-ctl-sim (--fast when ticked, then the options typed) and connects to it.
  void startEmulator();
  void stopEmulator();
  // Streams a copy of the project's scenario now, in the mode chosen.
  void startStream();
  // STOP (controlled deceleration) and ESTOP.
  void stopStream();
  void emergencyStop();
  // Connected: makes the job of the scenario now and asks for a file (exportTicksRequested).
  // Not connected (the link closed or lost): the last stream's ticks the controller
  // acknowledged, all of them or a partial run.
  void exportTicks();

 signals:
  // The link opened (true) or closed (false).
  void connectionChanged(bool connected);
  // A stream ended: its report (also shown).
  void streamFinished(const trajlab::StreamReport& report);
  // makeStreamJob refused the scenario: its message (also shown); nothing was sent.
  void jobRefused(const QString& error);
  // Export ticks…: the window asks for a file and saves the first `ticks` of `job`'s ticks
  // (io/tick_file.h): all of them, or fewer for a partial run (the window says so).
  void exportTicksRequested(std::shared_ptr<const trajlab::StreamJob> job, std::size_t ticks);
  // The emulator started (true) or stopped (false).
  void emulatorChanged(bool running);

 protected:
  // Until the user drags the splitter, the controls get the height they need, the plot the rest.
  void resizeEvent(QResizeEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // The controls' height for their width, and the split (until the user drags it).
  void fitControls();
  void split();
  QWidget* buildLinkGroup();
  QWidget* buildStreamGroup();
  StreamSettings settings() const;
  // How the result line is coloured: plain while it runs and after the user's STOP, green ok,
  // red otherwise.
  enum class Tone { Neutral, Ok, Error };
  // The result line now, and its colour.
  std::pair<QString, Tone> result() const;
  void updateMethod();
  // Shows the phases: every button's enabled state, the status texts and colours, the HELLO, the
  // result line and the gauges. The one place any of them is set.
  void showPhase();
  void wireWorkers();

  // The two workers, each in its own thread.
  const Project* project_;
  std::shared_ptr<std::atomic<int>> stopRequests_;  // 1 STOP, 2 ESTOP (host_loop.h)
  QThread* linkThread_;
  QThread* emulatorThread_;
  ControllerWorker* worker_;
  EmulatorWorker* emulatorWorker_;

  // How a stream ended, for its colour: ok (green), at rest on the user's STOP (neutral), or
  // otherwise — a fault (E-stop's too), a lost link, a timeout (red).
  enum class Ending { Ok, Stopped, Failed };
  struct RunEnd {
    StreamReport report;
    Ending ending;
  };
  // The last stream on this link: its job once made, the ticks the controller acknowledged of
  // it, and its end once it ended.
  struct Run {
    std::shared_ptr<const StreamJob> job;  // null while it is planned
    std::size_t ticksAccepted = 0;         // [periods]
    std::optional<RunEnd> end;
  };

  // What the panel knows.
  Phase phase_ = Phase::Idle;
  EmulatorPhase emulatorPhase_ = EmulatorPhase::Off;
  QString linkAddress_;      // the open link's, or the one being opened
  QString closedWhy_;        // LinkLost: why the link closed
  QString refusal_;          // makeStreamJob's refusal of the last job asked for, until the next
  QString emulatorAddress_;  // the running emulator's, "tcp://127.0.0.1:40123"
  QString emulatorProgram_;  // its program
  QString emulatorNote_;     // Off: its totals when it stopped; Failed: why
  std::optional<Hello> hello_;
  std::shared_ptr<const StreamJob> job_;
  std::optional<Run> run_;
  std::optional<StreamProgress> progress_;  // the last of this link's stream, for the gauges
  qint64 progressMs_ = 0;                   // its time since the stream began [ms]

  // The widgets.
  QSplitter* splitter_ = nullptr;  // controls above, plot below
  QScrollArea* controls_ = nullptr;
  bool userSplit_ = false;   // the user dragged the splitter: the split is theirs
  bool fitPending_ = false;  // fitControls is queued
  LinkForm* form_;
  QPushButton* connect_;
  QPushButton* disconnect_;
  QLabel* linkStatus_;
  QPushButton* emulator_;
  QComboBox* local_;  // the emulator (trajlab-ctl-sim) or the simulated board (trajlab-avr-sim)
  QCheckBox* fast_;
  QLineEdit* emulatorOptions_;
  QPushButton* showLog_;
  QLabel* emulatorStatus_;
  QPlainTextEdit* log_;
  QLabel* helloLabel_;
  QComboBox* mode_;
  QComboBox* space_;
  QLabel* method_;
  QPushButton* stream_;
  QPushButton* stop_;
  QPushButton* estop_;
  QPushButton* export_;
  StreamGauges* gauges_;
  QLabel* result_;
  StreamPlot* plot_;
};

}  // namespace trajlab
