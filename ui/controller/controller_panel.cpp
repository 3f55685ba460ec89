#include "controller/controller_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSplitter>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "controller/controller_text.h"
#include "controller/controller_worker.h"
#include "controller/emulator_worker.h"
#include "controller/link_form.h"
#include "controller/stream_gauges.h"
#include "controller/stream_plot.h"
#include "pipeline/prepared_scenario.h"
#include "project/project.h"
#include "shared/method_text.h"
#include "transport/link_address.h"
#include "transport/local_emulator.h"

namespace trajlab {

namespace {

const char* kOkStyle = "color: #1b7d2b;";
const char* kErrorStyle = "color: #b00020;";
constexpr int kMaxLogChars = 100000;  // the emulator's log shown at most (its end) [chars]

// Sets `widget`'s style sheet when it changes (setting one restyles the widget).
void setSheet(QWidget* widget, const QString& sheet) {
  if (widget->styleSheet() != sheet) widget->setStyleSheet(sheet);
}

// A label for messages: wraps, selectable, plain text.
QLabel* messageLabel() {
  auto* label = new QLabel;
  label->setWordWrap(true);
  label->setTextFormat(Qt::PlainText);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

// The line of `output` that begins with "totals", or "".
QString totalsLine(const QString& output) {
  for (const QString& line : output.split('\n'))
    if (line.startsWith("totals")) return line;
  return {};
}

}  // namespace

ControllerPanel::ControllerPanel(const Project* project, QWidget* parent)
    : QWidget(parent),
      project_(project),
      stopRequests_(std::make_shared<std::atomic<int>>(0)),
      linkThread_(new QThread(this)),
      emulatorThread_(new QThread(this)),
      worker_(new ControllerWorker(stopRequests_)),
      emulatorWorker_(new EmulatorWorker),
      form_(new LinkForm),
      connect_(new QPushButton(tr("Connect"))),
      disconnect_(new QPushButton(tr("Disconnect"))),
      linkStatus_(messageLabel()),
      emulator_(new QPushButton(tr("Start local emulator"))),
      local_(new QComboBox),
      fast_(new QCheckBox(tr("fast"))),
      emulatorOptions_(new QLineEdit),
      showLog_(new QPushButton(tr("Show emulator log"))),
      emulatorStatus_(messageLabel()),
      log_(new QPlainTextEdit),
      helloLabel_(new QLabel),
      mode_(new QComboBox),
      space_(new QComboBox),
      method_(messageLabel()),
      stream_(new QPushButton(tr("Stream"))),
      stop_(new QPushButton(tr("Stop"))),
      estop_(new QPushButton(tr("E-stop"))),
      export_(new QPushButton(tr("Export ticks…"))),
      gauges_(new StreamGauges),
      result_(messageLabel()),
      plot_(new StreamPlot) {
  // The workers live in their threads and are deleted there when the threads end.
  worker_->moveToThread(linkThread_);
  emulatorWorker_->moveToThread(emulatorThread_);
  connect(linkThread_, &QThread::finished, worker_, &QObject::deleteLater);
  connect(emulatorThread_, &QThread::finished, emulatorWorker_, &QObject::deleteLater);
  linkThread_->setObjectName("controller link");
  emulatorThread_->setObjectName("controller emulator");
  linkThread_->start();
  emulatorThread_->start();
  wireWorkers();

  // The controls scroll (nothing is clipped however small the dock is); the plot takes the rest,
  // below a splitter.
  auto* controls = new QWidget;
  auto* column = new QVBoxLayout(controls);
  column->setContentsMargins(4, 2, 4, 2);
  column->setSpacing(4);
  column->addWidget(buildLinkGroup());
  column->addWidget(buildStreamGroup());
  column->addStretch(1);
  controls_ = new QScrollArea;
  controls_->setWidget(controls);
  controls->installEventFilter(this);
  controls_->setWidgetResizable(true);
  controls_->setFrameShape(QFrame::NoFrame);
  splitter_ = new QSplitter(Qt::Vertical);
  splitter_->addWidget(controls_);
  splitter_->addWidget(plot_);
  splitter_->setChildrenCollapsible(false);
  splitter_->setStretchFactor(0, 0);
  splitter_->setStretchFactor(1, 1);
  connect(splitter_, &QSplitter::splitterMoved, this, [this] { userSplit_ = true; });
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter_);

  if (project_) connect(project_, &Project::scenarioChanged, this, &ControllerPanel::updateMethod);
  updateMethod();
  showPhase();
}

ControllerPanel::~ControllerPanel() {
  // A stream still running ends with an E-stop; the link's thread then closes the link, the
  // emulator's stops the emulator.
  stopRequests_->store(2);
  linkThread_->quit();
  linkThread_->wait();
  emulatorThread_->quit();
  emulatorThread_->wait();
}

// --- Layout ---

void ControllerPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (!userSplit_) split();
}

bool ControllerPanel::eventFilter(QObject* watched, QEvent* event) {
  // The controls grew or shrank (the HELLO came, a message appeared): once every layout has
  // settled, fit them again.
  if (watched == controls_->widget() && !fitPending_ &&
      (event->type() == QEvent::LayoutRequest || event->type() == QEvent::Resize)) {
    fitPending_ = true;
    QTimer::singleShot(0, this, &ControllerPanel::fitControls);
  }
  return QWidget::eventFilter(watched, event);
}

void ControllerPanel::fitControls() {
  fitPending_ = false;
  // The scroll area does not keep the wrapped labels' heights: the controls' minimum height
  // follows their width, so that they scroll rather than overlap.
  QWidget* controls = controls_->widget();
  const int needed =
      std::max(controls->sizeHint().height(), controls->heightForWidth(controls->width()));
  if (needed != controls->minimumHeight()) controls->setMinimumHeight(needed);
  if (!userSplit_) split();
}

void ControllerPanel::split() {
  const int total = splitter_->height() - splitter_->handleWidth();
  QWidget* controls = controls_->widget();
  const int needed = std::max(controls->sizeHint().height(),
                              controls->heightForWidth(controls_->viewport()->width()));
  const int plot = std::max(plot_->minimumHeight(), total - needed);
  splitter_->setSizes({total - plot, plot});
}

QWidget* ControllerPanel::buildLinkGroup() {
  auto* box = new QGroupBox(tr("Link"));
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(6, 2, 6, 4);
  layout->setSpacing(3);

  // Where, Connect / Disconnect, and what the link is.
  auto* linkRow = new QHBoxLayout;
  connect_->setToolTip(tr("Open the link and ask the controller who it is (HELLO)"));
  disconnect_->setToolTip(tr("Close the link"));
  linkRow->addWidget(form_, 1);
  linkRow->addWidget(connect_, 0, Qt::AlignTop);
  linkRow->addWidget(disconnect_, 0, Qt::AlignTop);
  layout->addLayout(linkRow);

  // The local controller: the emulator or the simulated board; start/stop, fast (the emulator's),
  // its own options, its log.
  auto* emulatorRow = new QHBoxLayout;
  local_->addItem(tr("emulator"));
  local_->addItem(tr("simulated board"));
  local_->setToolTip(
      tr("The emulator: trajlab-ctl-sim, TrajLab's controller on TCP.\nThe simulated board: "
         "trajlab-avr-sim, the Mega 2560 firmware in simavr on a pseudo-terminal."));
  connect(local_, &QComboBox::currentIndexChanged, this, [this] { showPhase(); });
  emulatorRow->addWidget(local_);
  emulator_->setToolTip(
      tr("Run trajlab-ctl-sim, the emulated controller, on a free local TCP port and connect"));
  fast_->setToolTip(tr("The emulator's timer runs as fast as it can instead of in real time"));
  emulatorOptions_->setPlaceholderText(tr("options: --drop 0.01 …"));
  emulatorOptions_->setToolTip(
      tr("More trajlab-ctl-sim options (trajlab-ctl-sim --help): "
         "--drop P, --corrupt P, --delay MS, --max-rate R, --buffer N…"));
  emulatorOptions_->setMinimumWidth(80);
  showLog_->setCheckable(true);
  showLog_->setToolTip(tr("Show what the emulator prints: its log, and its totals once stopped"));
  emulatorRow->addWidget(emulator_);
  emulatorRow->addWidget(fast_);
  emulatorRow->addWidget(emulatorOptions_, 1);
  emulatorRow->addWidget(showLog_);
  layout->addLayout(emulatorRow);
  // What the link and the emulator are.
  auto* statusRow = new QHBoxLayout;
  statusRow->addWidget(linkStatus_, 1);
  statusRow->addWidget(emulatorStatus_, 1);
  layout->addLayout(statusRow);
  log_->setReadOnly(true);
  log_->setLineWrapMode(QPlainTextEdit::NoWrap);
  QFont mono("monospace");
  mono.setStyleHint(QFont::TypeWriter);
  mono.setPointSizeF(font().pointSizeF() * 0.9);
  log_->setFont(mono);
  log_->setFixedHeight(9 * QFontMetrics(mono).lineSpacing());  // eight lines and the frame
  log_->setPlaceholderText(tr("the emulator's output"));
  log_->hide();
  layout->addWidget(log_);
  connect(showLog_, &QPushButton::toggled, log_, &QWidget::setVisible);

  // The controller's HELLO.
  helloLabel_->setTextFormat(Qt::RichText);
  helloLabel_->setWordWrap(true);
  helloLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  helloLabel_->setToolTip(tr("What the controller said it is (its HELLO)"));
  helloLabel_->setStyleSheet("QLabel { background: palette(alternate-base); padding: 3px; }");
  helloLabel_->hide();
  layout->addWidget(helloLabel_);

  connect(connect_, &QPushButton::clicked, this, &ControllerPanel::connectToController);
  connect(disconnect_, &QPushButton::clicked, this, &ControllerPanel::disconnectFromController);
  connect(form_, &LinkForm::submitted, this, [this] {
    if (connect_->isEnabled()) connectToController();
  });
  connect(emulator_, &QPushButton::clicked, this, [this] {
    if (emulatorRunning())
      stopEmulator();
    else
      startEmulator();
  });
  return box;
}

QWidget* ControllerPanel::buildStreamGroup() {
  auto* box = new QGroupBox(tr("Stream"));
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(6, 2, 6, 4);
  layout->setSpacing(3);

  // What is streamed: ticks or knots (joint or Cartesian); the method is the scenario's.
  mode_->addItem(tr("ticks"), static_cast<int>(StreamMode::Ticks));
  mode_->addItem(tr("knots"), static_cast<int>(StreamMode::Knots));
  mode_->setToolTip(
      tr("ticks: TrajLab plans and sends the pulses of every timer period; knots: "
         "it sends the knots and the controller plans between them"));
  space_->addItem(tr("joint"), static_cast<int>(KnotSpace::Joint));
  space_->addItem(tr("Cartesian"), static_cast<int>(KnotSpace::Cartesian));
  space_->setToolTip(
      tr("Knot mode: joint angles, or tool points (the controller solves the "
         "inverse kinematics)"));
  auto* modeRow = new QHBoxLayout;
  modeRow->addWidget(new QLabel(tr("mode")));
  modeRow->addWidget(mode_);
  modeRow->addSpacing(6);
  modeRow->addWidget(new QLabel(tr("knot space")));
  modeRow->addWidget(space_);
  modeRow->addSpacing(6);
  modeRow->addWidget(method_, 1);
  layout->addLayout(modeRow);

  // Stream / Stop / E-stop / Export.
  stream_->setToolTip(tr("Plan the scenario as it is now for this controller and stream it"));
  stop_->setToolTip(tr("STOP: the axes ramp down to rest, the rest of the run is dropped"));
  estop_->setToolTip(tr("ESTOP: acted on at once, the same safe ramp down, then Faulted"));
  estop_->setStyleSheet("QPushButton:enabled { color: #b00020; font-weight: bold; }");
  export_->setToolTip(
      tr("Save the ticks this controller would execute (a tick stream file, "
         "trajlab-cli stream --replay reads it)"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(stream_);
  buttons->addWidget(stop_);
  buttons->addWidget(estop_);
  buttons->addStretch(1);
  buttons->addWidget(export_);
  layout->addLayout(buttons);

  // The gauges and the result.
  layout->addWidget(gauges_);
  layout->addWidget(result_);

  connect(mode_, &QComboBox::currentIndexChanged, this, &ControllerPanel::showPhase);
  connect(stream_, &QPushButton::clicked, this, &ControllerPanel::startStream);
  connect(stop_, &QPushButton::clicked, this, &ControllerPanel::stopStream);
  connect(estop_, &QPushButton::clicked, this, &ControllerPanel::emergencyStop);
  connect(export_, &QPushButton::clicked, this, &ControllerPanel::exportTicks);
  return box;
}

// --- The workers' answers: the phases' transitions ---

void ControllerPanel::wireWorkers() {
  // Connecting -> Connected: a new link, nothing of the last one's stream kept.
  connect(worker_, &ControllerWorker::opened, this,
          [this](const QString& address, const Hello& hello) {
            phase_ = Phase::Connected;
            hello_ = hello;
            linkAddress_ = address;
            run_.reset();
            progress_.reset();
            refusal_.clear();
            form_->showProblem({});
            showPhase();
            emit connectionChanged(true);
          });
  // Connecting -> Idle: the open failed (why, under the form); the gauges blank.
  connect(worker_, &ControllerWorker::openFailed, this, [this](const QString& error) {
    phase_ = Phase::Idle;
    progress_.reset();
    form_->showProblem(error);
    showPhase();
  });
  // Any -> Idle (closed on request) or LinkLost (unasked, why): no controller's state is known
  // any more; the last stream stays, to export. An emulator waiting for it stops now.
  connect(worker_, &ControllerWorker::closed, this, [this](const QString& why) {
    phase_ = why.isEmpty() ? Phase::Idle : Phase::LinkLost;
    closedWhy_ = why;
    linkAddress_.clear();
    hello_.reset();
    progress_.reset();
    if (emulatorPhase_ == EmulatorPhase::ClosingLink) {
      emulatorPhase_ = EmulatorPhase::Stopping;
      QMetaObject::invokeMethod(emulatorWorker_, [worker = emulatorWorker_] { worker->stop(); });
    }
    showPhase();
    emit connectionChanged(false);
  });

  // Planning -> Running (a stop asked while planning stays asked); Exporting -> Connected, the
  // job handed to the window.
  connect(worker_, &ControllerWorker::jobReady, this,
          [this](std::shared_ptr<const StreamJob> job, bool streaming) {
            job_ = job;
            if (streaming) {
              run_ = Run{job, 0, std::nullopt};
              plot_->setCommanded(job->ticks);
              if (phase_ == Phase::Planning) phase_ = Phase::Running;
              showPhase();
              return;
            }
            phase_ = Phase::Connected;
            showPhase();
            emit exportTicksRequested(job, job->ticks.pulses.size());
          });
  // Planning, Stopping, Estopping or Exporting -> Connected: the job refused, nothing sent.
  connect(worker_, &ControllerWorker::jobRefused, this, [this](const QString& error) {
    if (phase_ != Phase::Exporting) run_.reset();
    phase_ = Phase::Connected;
    refusal_ = error;
    showPhase();
    emit jobRefused(error);
  });
  connect(worker_, &ControllerWorker::progressed, this,
          [this](const StreamProgress& progress, qint64 elapsedMs) {
            progress_ = progress;
            progressMs_ = elapsedMs;
            if (run_) run_->ticksAccepted = progress.ticksAccepted;
            plot_->addReported(progress);
            showPhase();
          });
  // Running, Stopping or Estopping -> Connected: the end, coloured by how it came (a STOP the
  // controller came to rest on, with no fault, is the user's, not a fault).
  connect(worker_, &ControllerWorker::finished, this, [this](const StreamReport& report) {
    const bool restedOnStop = phase_ == Phase::Stopping && report.faults.empty() && progress_ &&
                              progress_->state == ControllerState::Stopped;
    const Ending ending = report.ok ? Ending::Ok : restedOnStop ? Ending::Stopped : Ending::Failed;
    if (run_) run_->end = RunEnd{report, ending};
    phase_ = Phase::Connected;
    showPhase();
    emit streamFinished(report);
  });

  // The emulator. Starting -> Running, and connected to unless a link is open or opening.
  connect(emulatorWorker_, &EmulatorWorker::started, this,
          [this](const QString& address, const QString& program) {
            emulatorPhase_ = EmulatorPhase::Running;
            emulatorAddress_ = address;
            emulatorProgram_ = program;
            log_->clear();
            // The form shows the address (a TCP port, or the board's pseudo-terminal).
            const LinkAddress at = parseLinkAddress(address.toStdString());
            if (at.kind == LinkKind::Serial)
              form_->setSerial(QString::fromStdString(at.device), at.baud);
            else
              form_->setTcp(address);
            showPhase();
            emit emulatorChanged(true);
            if (phase_ == Phase::Idle || phase_ == Phase::LinkLost) connectToController();
          });
  // Starting -> Failed: why.
  connect(emulatorWorker_, &EmulatorWorker::startFailed, this, [this](const QString& error) {
    emulatorPhase_ = EmulatorPhase::Failed;
    emulatorNote_ = error;
    showPhase();
  });
  connect(emulatorWorker_, &EmulatorWorker::output, this, [this](const QString& text) {
    log_->setPlainText(text.right(kMaxLogChars));
    log_->verticalScrollBar()->setValue(log_->verticalScrollBar()->maximum());
  });
  // Any -> Off: its totals.
  connect(emulatorWorker_, &EmulatorWorker::stopped, this, [this](const QString& text) {
    emulatorPhase_ = EmulatorPhase::Off;
    log_->setPlainText(text.right(kMaxLogChars));
    log_->verticalScrollBar()->setValue(log_->verticalScrollBar()->maximum());
    const QString totals = totalsLine(text);
    emulatorNote_ =
        totals.isEmpty() ? tr("emulator stopped") : tr("emulator stopped; %1").arg(totals);
    showPhase();
    emit emulatorChanged(false);
  });
}

// --- Actions: the user's transitions ---

void ControllerPanel::connectToController() {
  // Idle or LinkLost -> Connecting.
  if (phase_ != Phase::Idle && phase_ != Phase::LinkLost) return;
  const std::optional<std::string> address = form_->address();
  if (!address) return;  // the form shows why
  phase_ = Phase::Connecting;
  linkAddress_ = QString::fromStdString(*address);
  showPhase();
  QMetaObject::invokeMethod(worker_, [worker = worker_, a = *address] { worker->open(a); });
}

void ControllerPanel::disconnectFromController() {
  // Connected, until the worker says it closed.
  if (phase_ != Phase::Connected) return;
  QMetaObject::invokeMethod(worker_, [worker = worker_] { worker->close(); });
}

void ControllerPanel::startEmulator() {
  // Off or Failed -> Starting.
  if (emulatorPhase_ != EmulatorPhase::Off && emulatorPhase_ != EmulatorPhase::Failed) return;
  const bool board = local_->currentIndex() == 1;
  std::vector<std::string> arguments;
  if (fast_->isChecked() && !board) arguments.push_back("--fast");
  for (const QString& option : QProcess::splitCommand(emulatorOptions_->text()))
    arguments.push_back(option.toStdString());
  emulatorPhase_ = EmulatorPhase::Starting;
  showPhase();
  const LocalProgram* kind = board ? &kBoardSimProgram : &kEmulatorProgram;
  QMetaObject::invokeMethod(emulatorWorker_, [worker = emulatorWorker_, kind, arguments] {
    worker->start(*kind, arguments);
  });
}

void ControllerPanel::stopEmulator() {
  // Running -> ClosingLink when our link is to it (closed first, so that its end is not reported
  // as a lost link), else Stopping; never under a stream.
  if (emulatorPhase_ != EmulatorPhase::Running || isStreaming()) return;
  if (isConnected() && linkAddress_ == emulatorAddress_) {
    emulatorPhase_ = EmulatorPhase::ClosingLink;
    QMetaObject::invokeMethod(worker_, [worker = worker_] { worker->close(); });
  } else {
    emulatorPhase_ = EmulatorPhase::Stopping;
    QMetaObject::invokeMethod(emulatorWorker_, [worker = emulatorWorker_] { worker->stop(); });
  }
  showPhase();
}

StreamSettings ControllerPanel::settings() const {
  StreamSettings s;
  s.mode = static_cast<StreamMode>(mode_->currentData().toInt());
  s.space = static_cast<KnotSpace>(space_->currentData().toInt());
  return s;  // the scenario's own method
}

void ControllerPanel::startStream() {
  // Connected -> Planning: a new stream, nothing of the last one kept but its curves' axes.
  if (phase_ != Phase::Connected || !project_) return;
  // A copy: later edits do not reach this stream.
  const Scenario scenario = project_->scenario();
  const StreamSettings chosen = settings();
  stopRequests_->store(0);
  phase_ = Phase::Planning;
  run_ = Run{};
  progress_.reset();
  refusal_.clear();
  plot_->clear();
  showPhase();
  QMetaObject::invokeMethod(
      worker_, [worker = worker_, scenario, chosen] { worker->stream(scenario, chosen); });
}

void ControllerPanel::stopStream() {
  // Planning or Running -> Stopping.
  if (phase_ != Phase::Planning && phase_ != Phase::Running) return;
  int none = 0;
  stopRequests_->compare_exchange_strong(none, 1);
  phase_ = Phase::Stopping;
  showPhase();
}

void ControllerPanel::emergencyStop() {
  // Planning, Running or Stopping -> Estopping.
  if (phase_ != Phase::Planning && phase_ != Phase::Running && phase_ != Phase::Stopping) return;
  stopRequests_->store(2);
  phase_ = Phase::Estopping;
  showPhase();
}

void ControllerPanel::exportTicks() {
  // Not connected: the last stream's acknowledged ticks, at once (no phase changes).
  if ((phase_ == Phase::Idle || phase_ == Phase::LinkLost) && run_ && run_->job) {
    emit exportTicksRequested(run_->job, run_->ticksAccepted);
    return;
  }
  // Connected -> Exporting: the job of the scenario now.
  if (phase_ != Phase::Connected || !project_) return;
  const Scenario scenario = project_->scenario();
  const StreamSettings chosen = settings();
  phase_ = Phase::Exporting;
  refusal_.clear();
  showPhase();
  QMetaObject::invokeMethod(
      worker_, [worker = worker_, scenario, chosen] { worker->prepare(scenario, chosen); });
}

// --- What is shown ---

bool ControllerPanel::isConnected() const {
  return phase_ != Phase::Idle && phase_ != Phase::Connecting && phase_ != Phase::LinkLost;
}

bool ControllerPanel::isStreaming() const {
  return isConnected() && phase_ != Phase::Connected;
}

bool ControllerPanel::emulatorRunning() const {
  return emulatorPhase_ == EmulatorPhase::Running || emulatorPhase_ == EmulatorPhase::ClosingLink ||
         emulatorPhase_ == EmulatorPhase::Stopping;
}

std::optional<StreamReport> ControllerPanel::report() const {
  if (!run_ || !run_->end) return std::nullopt;
  return run_->end->report;
}

std::optional<ControllerState> ControllerPanel::state() const {
  if (!progress_) return std::nullopt;
  return progress_->state;
}

QString ControllerPanel::resultText() const {
  return result_->text();
}

QString ControllerPanel::emulatorLog() const {
  return log_->toPlainText();
}

std::pair<QString, ControllerPanel::Tone> ControllerPanel::result() const {
  // While a stream is planned or runs: what it does.
  const bool streaming =
      phase_ == Phase::Running || phase_ == Phase::Stopping || phase_ == Phase::Estopping;
  if (phase_ == Phase::Planning || (streaming && !(run_ && run_->job)))
    return {tr("planning the job for this controller…"), Tone::Neutral};
  if (streaming) {
    QString text = tr("streaming %1 entries (%2 ticks)…")
                       .arg(run_->job->entries())
                       .arg(run_->job->ticks.pulses.size());
    if (phase_ == Phase::Stopping) text += "\n" + tr("STOP asked: the axes ramp down to rest…");
    if (phase_ == Phase::Estopping) text += "\n" + tr("E-stop asked: the axes stop at once…");
    return {text, Tone::Neutral};
  }
  // Otherwise the last refusal, or the last stream's end.
  if (!refusal_.isEmpty())
    return {refusal_ + "\n" + tr("Nothing was sent to the controller."), Tone::Error};
  if (!run_ || !run_->end || !run_->job) return {};
  const StreamJob& job = *run_->job;
  const std::size_t ticks = job.ticks.pulses.size();
  QString text = reportText(run_->end->report, ticks, job.ticks.timerPeriodUs);
  // Without a link, what Export ticks… saves of a run cut short.
  if (!isConnected() && phase_ != Phase::Connecting && run_->ticksAccepted < ticks)
    text += "\n" + tr("Export ticks… saves the %1 of %2 ticks the controller acknowledged: a "
                      "partial run.")
                       .arg(run_->ticksAccepted)
                       .arg(ticks);
  const Ending ending = run_->end->ending;
  return {text, ending == Ending::Ok        ? Tone::Ok
                : ending == Ending::Stopped ? Tone::Neutral
                                            : Tone::Error};
}

void ControllerPanel::updateMethod() {
  if (!project_) return method_->setText({});
  const Method method = project_->scenario().planner.method;
  method_->setText(tr("method: %1 (the scenario's)").arg(methodName(method)));
  method_->setToolTip(tr("The scenario's own method, %1: %2 (Parameters, or the Planner menu)")
                          .arg(methodId(method), methodSummary(method)));
}

void ControllerPanel::showPhase() {
  const bool busy = isStreaming();
  const bool unlinked = phase_ == Phase::Idle || phase_ == Phase::LinkLost;
  const bool streaming = phase_ == Phase::Planning || phase_ == Phase::Running;
  const bool emulatorOff =
      emulatorPhase_ == EmulatorPhase::Off || emulatorPhase_ == EmulatorPhase::Failed;

  // The link: the form and Connect without one, Disconnect between streams.
  form_->setEditable(unlinked);
  connect_->setEnabled(unlinked);
  disconnect_->setEnabled(phase_ == Phase::Connected);
  switch (phase_) {
    case Phase::Idle:
      linkStatus_->setText(tr("not connected"));
      break;
    case Phase::Connecting:
      linkStatus_->setText(tr("connecting to %1…").arg(linkAddress_));
      break;
    case Phase::LinkLost:
      linkStatus_->setText(tr("disconnected: %1").arg(closedWhy_));
      break;
    default:
      linkStatus_->setText(tr("connected to %1").arg(linkAddress_));
  }
  if (hello_) helloLabel_->setText(helloText(*hello_, project_->scenario().robot.rateLimits()));
  if (!hello_) helloLabel_->clear();
  helloLabel_->setVisible(hello_.has_value());

  // The emulator: started without a link, stopped when no stream runs.
  const bool board = local_->currentIndex() == 1;
  const QString local = board ? tr("simulated board") : tr("emulator");
  emulator_->setText(emulatorRunning()
                         ? tr("Stop %1").arg(local)
                         : (board ? tr("Start simulated board") : tr("Start local emulator")));
  emulator_->setEnabled((emulatorPhase_ == EmulatorPhase::Running && !busy) ||
                        (emulatorOff && unlinked));
  local_->setEnabled(emulatorOff);
  fast_->setEnabled(emulatorOff && !board);
  emulatorOptions_->setEnabled(emulatorOff);
  const bool failed = emulatorPhase_ == EmulatorPhase::Failed;
  setSheet(emulatorStatus_, failed ? kErrorStyle : "");
  emulatorStatus_->setToolTip(emulatorPhase_ == EmulatorPhase::Running ? emulatorProgram_
                                                                       : QString());
  switch (emulatorPhase_) {
    case EmulatorPhase::Off:
      emulatorStatus_->setText(emulatorNote_.isEmpty() ? tr("no emulator running") : emulatorNote_);
      break;
    case EmulatorPhase::Failed:
      emulatorStatus_->setText(emulatorNote_);
      break;
    case EmulatorPhase::Starting:
      emulatorStatus_->setText(tr("starting the %1…").arg(local));
      break;
    case EmulatorPhase::Running:
      emulatorStatus_->setText(tr("%1 running on %2").arg(local, emulatorAddress_));
      break;
    case EmulatorPhase::ClosingLink:
    case EmulatorPhase::Stopping:
      emulatorStatus_->setText(tr("stopping the %1…").arg(local));
  }

  // The stream: Stream and Export between streams (Export also without a link, for the last
  // stream), Stop while it runs, E-stop until it is asked.
  mode_->setEnabled(!busy);
  space_->setEnabled(!busy && mode_->currentData().toInt() == static_cast<int>(StreamMode::Knots));
  stream_->setEnabled(phase_ == Phase::Connected);
  stop_->setEnabled(streaming);
  estop_->setEnabled(streaming || phase_ == Phase::Stopping);
  export_->setEnabled(phase_ == Phase::Connected || (unlinked && run_ && run_->job));

  // The result line, and the gauges of this link's stream (blank without one).
  const auto [text, tone] = result();
  result_->setText(text);
  setSheet(result_, tone == Tone::Ok ? kOkStyle : tone == Tone::Error ? kErrorStyle : "");
  if (progress_)
    gauges_->show(*progress_, progressMs_);
  else
    gauges_->reset();
}

}  // namespace trajlab
