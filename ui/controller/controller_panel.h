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
  // Streams `project`'s scenario (a copy taken when Stream is pressed).
  explicit ControllerPanel(const Project* project, QWidget* parent = nullptr);
  // An E-stop to a running stream, then the link closed and the emulator stopped (waits for the
  // worker threads).
  ~ControllerPanel() override;

  bool isConnected() const { return connected_; }
  bool isStreaming() const { return busy_; }
  bool emulatorRunning() const { return emulatorRunning_; }
  // The connected controller's HELLO (none when not connected).
  const std::optional<Hello>& hello() const { return hello_; }
  // The last job made (streamed or exported), or null.
  std::shared_ptr<const StreamJob> job() const { return job_; }
  // The last stream's report (none before the first ends).
  const std::optional<StreamReport>& report() const { return report_; }
  // The controller's state from the last progress update.
  std::optional<ControllerState> state() const { return state_; }
  // The result line as shown: the report, or why nothing was sent.
  QString resultText() const;
  // The emulator's output as shown (its log, then its totals once stopped).
  QString emulatorLog() const;

  // The parts, for tests and screenshots.
  LinkForm* linkForm() const { return form_; }
  QComboBox* modeBox() const { return mode_; }
  QComboBox* spaceBox() const { return space_; }
  QCheckBox* fastBox() const { return fast_; }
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
  // Makes the job of the scenario now and asks for a file (exportTicksRequested).
  void exportTicks();

 signals:
  // The link opened (true) or closed (false).
  void connectionChanged(bool connected);
  // A stream ended: its report (also shown).
  void streamFinished(const trajlab::StreamReport& report);
  // makeStreamJob refused the scenario: its message (also shown); nothing was sent.
  void jobRefused(const QString& error);
  // Export ticks…: the window asks for a file and saves `job`'s ticks (io/tick_file.h).
  void exportTicksRequested(std::shared_ptr<const trajlab::StreamJob> job);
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
  // How the result line is coloured: plain while it runs, green ok, red otherwise.
  enum class Tone { Neutral, Ok, Error };
  void showResult(const QString& text, Tone tone);
  void updateMethod();
  void updateControls();
  void wireWorkers();

  // The two workers, each in its own thread.
  const Project* project_;
  std::shared_ptr<std::atomic<int>> stopRequests_;  // 1 STOP, 2 ESTOP (host_loop.h)
  QThread* linkThread_;
  QThread* emulatorThread_;
  ControllerWorker* worker_;
  EmulatorWorker* emulatorWorker_;

  // What the panel knows.
  bool connecting_ = false;
  bool connected_ = false;
  bool busy_ = false;  // a job being made or streamed
  bool exporting_ = false;
  bool emulatorBusy_ = false;  // starting or stopping
  bool emulatorRunning_ = false;
  bool stopEmulatorOnClose_ = false;  // the emulator stops once our link to it is closed
  QString emulatorAddress_;           // the running emulator's, "tcp://127.0.0.1:40123"
  QString linkAddress_;               // the open link's
  std::optional<Hello> hello_;
  std::shared_ptr<const StreamJob> job_;
  std::optional<StreamReport> report_;
  std::optional<ControllerState> state_;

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
