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

namespace trajlab {

namespace {

const char* kOkStyle = "color: #1b7d2b;";
const char* kErrorStyle = "color: #b00020;";
constexpr int kMaxLogChars = 100000;  // the emulator's log shown at most (its end) [chars]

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
  updateControls();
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
  linkStatus_->setText(tr("not connected"));

  // The local emulator: start/stop, fast, its own options, its log.
  auto* emulatorRow = new QHBoxLayout;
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
  emulatorStatus_->setText(tr("no emulator running"));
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
    if (emulatorRunning_)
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

  connect(mode_, &QComboBox::currentIndexChanged, this, &ControllerPanel::updateControls);
  connect(stream_, &QPushButton::clicked, this, &ControllerPanel::startStream);
  connect(stop_, &QPushButton::clicked, this, &ControllerPanel::stopStream);
  connect(estop_, &QPushButton::clicked, this, &ControllerPanel::emergencyStop);
  connect(export_, &QPushButton::clicked, this, &ControllerPanel::exportTicks);
  return box;
}

// --- The workers' answers ---

void ControllerPanel::wireWorkers() {
  // The link.
  connect(worker_, &ControllerWorker::opened, this,
          [this](const QString& address, const Hello& hello) {
            connecting_ = false;
            connected_ = true;
            hello_ = hello;
            form_->showProblem({});
            linkAddress_ = address;
            linkStatus_->setText(tr("connected to %1").arg(address));
            helloLabel_->setText(helloText(hello));
            helloLabel_->show();
            updateControls();
            emit connectionChanged(true);
          });
  connect(worker_, &ControllerWorker::openFailed, this, [this](const QString& error) {
    connecting_ = false;
    form_->showProblem(error);
    linkStatus_->setText(tr("not connected"));
    updateControls();
  });
  connect(worker_, &ControllerWorker::closed, this, [this](const QString& why) {
    connecting_ = false;
    connected_ = false;
    linkAddress_.clear();
    hello_.reset();
    linkStatus_->setText(why.isEmpty() ? tr("not connected") : tr("disconnected: %1").arg(why));
    helloLabel_->clear();
    helloLabel_->hide();
    updateControls();
    emit connectionChanged(false);
    if (stopEmulatorOnClose_) {
      stopEmulatorOnClose_ = false;
      QMetaObject::invokeMethod(emulatorWorker_, [worker = emulatorWorker_] { worker->stop(); });
    }
  });

  // The job and the stream.
  connect(worker_, &ControllerWorker::jobReady, this,
          [this](std::shared_ptr<const StreamJob> job, bool streaming) {
            job_ = job;
            if (streaming) {
              plot_->setCommanded(job->ticks);
              showResult(tr("streaming %1 entries (%2 ticks)…")
                             .arg(job->entries())
                             .arg(job->ticks.pulses.size()),
                         Tone::Neutral);
              return;
            }
            exporting_ = false;
            busy_ = false;
            updateControls();
            emit exportTicksRequested(job);
          });
  connect(worker_, &ControllerWorker::jobRefused, this, [this](const QString& error) {
    busy_ = false;
    exporting_ = false;
    showResult(error + "\n" + tr("Nothing was sent to the controller."), Tone::Error);
    updateControls();
    emit jobRefused(error);
  });
  connect(worker_, &ControllerWorker::progressed, this,
          [this](const StreamProgress& progress, qint64 elapsedMs) {
            state_ = progress.state;
            gauges_->show(progress, elapsedMs);
            plot_->addReported(progress);
          });
  connect(worker_, &ControllerWorker::finished, this, [this](const StreamReport& report) {
    busy_ = false;
    report_ = report;
    const std::size_t ticks = job_ ? job_->ticks.pulses.size() : 0;
    const std::uint32_t period = job_ ? job_->ticks.timerPeriodUs : 0;
    showResult(reportText(report, ticks, period), report.ok ? Tone::Ok : Tone::Error);
    updateControls();
    emit streamFinished(report);
  });

  // The emulator.
  connect(emulatorWorker_, &EmulatorWorker::started, this,
          [this](const QString& address, const QString& program) {
            emulatorBusy_ = false;
            emulatorRunning_ = true;
            emulatorAddress_ = address;
            emulatorStatus_->setStyleSheet({});
            emulatorStatus_->setText(tr("emulator running on %1").arg(address));
            emulatorStatus_->setToolTip(program);
            log_->clear();
            form_->setTcp(address);
            updateControls();
            emit emulatorChanged(true);
            if (!connected_ && !connecting_) connectToController();
          });
  connect(emulatorWorker_, &EmulatorWorker::startFailed, this, [this](const QString& error) {
    emulatorBusy_ = false;
    emulatorStatus_->setStyleSheet(kErrorStyle);
    emulatorStatus_->setText(error);
    updateControls();
  });
  connect(emulatorWorker_, &EmulatorWorker::output, this, [this](const QString& text) {
    log_->setPlainText(text.right(kMaxLogChars));
    log_->verticalScrollBar()->setValue(log_->verticalScrollBar()->maximum());
  });
  connect(emulatorWorker_, &EmulatorWorker::stopped, this, [this](const QString& text) {
    emulatorBusy_ = false;
    emulatorRunning_ = false;
    log_->setPlainText(text.right(kMaxLogChars));
    log_->verticalScrollBar()->setValue(log_->verticalScrollBar()->maximum());
    const QString totals = totalsLine(text);
    emulatorStatus_->setText(totals.isEmpty() ? tr("emulator stopped")
                                              : tr("emulator stopped; %1").arg(totals));
    updateControls();
    emit emulatorChanged(false);
  });
}

// --- Actions ---

void ControllerPanel::connectToController() {
  if (connected_ || connecting_) return;
  const std::optional<std::string> address = form_->address();
  if (!address) return;  // the form shows why
  connecting_ = true;
  linkStatus_->setText(tr("connecting to %1…").arg(QString::fromStdString(*address)));
  updateControls();
  QMetaObject::invokeMethod(worker_, [worker = worker_, a = *address] { worker->open(a); });
}

void ControllerPanel::disconnectFromController() {
  if (!connected_ || busy_) return;
  QMetaObject::invokeMethod(worker_, [worker = worker_] { worker->close(); });
}

void ControllerPanel::startEmulator() {
  if (emulatorRunning_ || emulatorBusy_) return;
  std::vector<std::string> arguments;
  if (fast_->isChecked()) arguments.push_back("--fast");
  for (const QString& option : QProcess::splitCommand(emulatorOptions_->text()))
    arguments.push_back(option.toStdString());
  emulatorBusy_ = true;
  emulatorStatus_->setStyleSheet({});
  emulatorStatus_->setText(tr("starting the emulator…"));
  updateControls();
  QMetaObject::invokeMethod(emulatorWorker_,
                            [worker = emulatorWorker_, arguments] { worker->start(arguments); });
}

void ControllerPanel::stopEmulator() {
  if (!emulatorRunning_ || emulatorBusy_ || busy_) return;
  emulatorBusy_ = true;
  emulatorStatus_->setText(tr("stopping the emulator…"));
  updateControls();
  // Our link to it is closed first, so that its end is not reported as a lost link.
  if (connected_ && linkAddress_ == emulatorAddress_) {
    stopEmulatorOnClose_ = true;
    QMetaObject::invokeMethod(worker_, [worker = worker_] { worker->close(); });
    return;
  }
  QMetaObject::invokeMethod(emulatorWorker_, [worker = emulatorWorker_] { worker->stop(); });
}

StreamSettings ControllerPanel::settings() const {
  StreamSettings s;
  s.mode = static_cast<StreamMode>(mode_->currentData().toInt());
  s.space = static_cast<KnotSpace>(space_->currentData().toInt());
  return s;  // the scenario's own method
}

void ControllerPanel::startStream() {
  if (!connected_ || busy_ || !project_) return;
  // A copy: later edits do not reach this stream.
  const Scenario scenario = project_->scenario();
  const StreamSettings chosen = settings();
  stopRequests_->store(0);
  busy_ = true;
  report_.reset();
  state_.reset();
  gauges_->reset();
  plot_->clear();
  showResult(tr("planning the job for this controller…"), Tone::Neutral);
  updateControls();
  QMetaObject::invokeMethod(
      worker_, [worker = worker_, scenario, chosen] { worker->stream(scenario, chosen); });
}

void ControllerPanel::stopStream() {
  if (!busy_ || exporting_) return;
  int none = 0;
  stopRequests_->compare_exchange_strong(none, 1);
}

void ControllerPanel::emergencyStop() {
  if (!busy_ || exporting_) return;
  stopRequests_->store(2);
}

void ControllerPanel::exportTicks() {
  if (!connected_ || busy_ || !project_) return;
  const Scenario scenario = project_->scenario();
  const StreamSettings chosen = settings();
  busy_ = true;
  exporting_ = true;
  updateControls();
  QMetaObject::invokeMethod(
      worker_, [worker = worker_, scenario, chosen] { worker->prepare(scenario, chosen); });
}

// --- What is shown ---

QString ControllerPanel::resultText() const {
  return result_->text();
}

QString ControllerPanel::emulatorLog() const {
  return log_->toPlainText();
}

void ControllerPanel::showResult(const QString& text, Tone tone) {
  result_->setText(text);
  result_->setStyleSheet(tone == Tone::Ok ? kOkStyle : tone == Tone::Error ? kErrorStyle : "");
}

void ControllerPanel::updateMethod() {
  if (!project_) return method_->setText({});
  const Method method = project_->scenario().planner.method;
  method_->setText(tr("method: %1 (the scenario's)").arg(methodName(method)));
  method_->setToolTip(tr("The scenario's own method, %1: %2 (Parameters, or the Planner menu)")
                          .arg(methodId(method), methodSummary(method)));
}

void ControllerPanel::updateControls() {
  const bool streaming = busy_ && !exporting_;
  form_->setEditable(!connected_ && !connecting_);
  connect_->setEnabled(!connected_ && !connecting_);
  disconnect_->setEnabled(connected_ && !busy_);
  emulator_->setText(emulatorRunning_ ? tr("Stop emulator") : tr("Start local emulator"));
  emulator_->setEnabled(!emulatorBusy_ && !(emulatorRunning_ && busy_) &&
                        (emulatorRunning_ || (!connected_ && !connecting_)));
  fast_->setEnabled(!emulatorRunning_ && !emulatorBusy_);
  emulatorOptions_->setEnabled(!emulatorRunning_ && !emulatorBusy_);
  mode_->setEnabled(!busy_);
  space_->setEnabled(!busy_ && mode_->currentData().toInt() == static_cast<int>(StreamMode::Knots));
  stream_->setEnabled(connected_ && !busy_);
  stop_->setEnabled(streaming);
  estop_->setEnabled(streaming);
  export_->setEnabled(connected_ && !busy_);
}

}  // namespace trajlab
