#include "window/main_window.h"
#include "shared/method_text.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include "canvas/tool_icons.h"
#include "canvas/workspace_canvas.h"
#include "common/error.h"
#include "common/file_io.h"
#include "compare/comparison_table.h"
#include "compare/ranking_chart.h"
#include "controller/controller_panel.h"
#include "explain/explanation_view.h"
#include "io/comparison_file.h"
#include "io/export_meta.h"
#include "io/tick_file.h"
#include "io/trajectory_file.h"
#include "lookahead/lookahead_strip.h"
#include "metrics/limit_fit.h"
#include "parameters/parameter_panel.h"
#include "plan/method_info.h"
#include "plots/plot_panel.h"
#include "points/points_panel.h"
#include "project/drawing_import.h"
#include "project/examples.h"
#include "project/planning.h"
#include "project/project.h"
#include "project/recovery_keeper.h"
#include "shared/display_units.h"
#include "shared/image_export.h"
#include "sweep/sweep_panel.h"
#include "timeline/timeline.h"
#include "tour/tour_panel.h"
#include "view3d/robot_view.h"
#include "window/dialogs.h"
#include "window/quick_start_dialog.h"
#include "window/recovery_offer.h"
#include "window/window_geometry.h"
#include "window/window_keys.h"
#include "window/workspaces.h"

namespace trajlab {

namespace {

constexpr int kMaxRecentFiles = 8;
const char* kProjectFilter = "TrajLab scenario (*.json);;All files (*)";

// The platform's keys for a standard action plus `extra`, each once (a key listed twice is an
// ambiguous shortcut, which Qt then ignores: Ctrl+Shift+Z is the platform's Redo on Linux).
QList<QKeySequence> keysFor(QKeySequence::StandardKey key, const QString& extra) {
  QList<QKeySequence> keys = QKeySequence::keyBindings(key);
  const QKeySequence mine(extra);
  if (!keys.contains(mine)) keys.prepend(mine);
  return keys;
}

// The dock that shows a tour step's view.
QString dockOf(TourView view) {
  switch (view) {
    case TourView::Plots:
      return "plots";
    case TourView::Explain:
      return "explain";
    case TourView::Table:
      return "comparison";
    case TourView::Ranking:
      return "ranking";
    case TourView::Sweep:
      return "sweep";
  }
  return "plots";
}

}  // namespace

MainWindow::MainWindow(Options options, QWidget* parent)
    : QMainWindow(parent),
      options_(options),
      dialogs_(std::make_unique<Dialogs>()),
      project_(new Project(this)),
      planning_(new Planning(this)),
      canvas_(new WorkspaceCanvas(this)),
      parameters_(new ParameterPanel),
      plots_(new PlotPanel),
      comparison_(new ComparisonTable),
      timeline_(new Timeline),
      robotView_(new RobotView),
      controller_(new ControllerPanel(project_)),
      explanation_(new ExplanationView(project_)),
      sweep_(new SweepPanel(project_)),
      lookahead_(new LookaheadStrip),
      tour_(new TourPanel(project_)),
      points_(new PointsPanel(project_, planning_)),
      cursorLabel_(new QLabel(this)),
      planLabel_(new QLabel(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)) {
  planning_->setTableSimulation(options.simulateTableAlways ? Planning::TableSimulation::Eager
                                                            : Planning::TableSimulation::OnDemand);
  // The canvas with the look-ahead strip under it, both following the time cursor.
  auto* centre = new QWidget(this);
  auto* centreLayout = new QVBoxLayout(centre);
  centreLayout->setContentsMargins(0, 0, 0, 0);
  centreLayout->setSpacing(0);
  centreLayout->addWidget(canvas_, 1);
  centreLayout->addWidget(lookahead_);
  setCentralWidget(centre);
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  buildDocks();
  buildActions();
  statusBar()->addPermanentWidget(cursorLabel_);
  statusBar()->addPermanentWidget(planLabel_);
  // A plan in the background: its progress and Cancel, in the status bar while it runs.
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(160);
  progress_->setFormat(tr("planning %p%"));
  progress_->hide();
  cancel_->setToolTip(tr("Stop planning this scenario; the last valid result stays on screen"));
  cancel_->hide();
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connect(cancel_, &QPushButton::clicked, planning_, &Planning::cancel);
  connect(planning_, &Planning::progress, this,
          [this](double f) { progress_->setValue(static_cast<int>(f * 100)); });
  connect(planning_, &Planning::busyChanged, this, [this](bool busy) {
    progress_->setVisible(busy);
    cancel_->setVisible(busy);
    if (busy) planLabel_->setText(tr("planning in the background…"));
  });
  // Space, Home, End, PageUp/PageDown drive the timeline whenever no text is being edited.
  qApp->installEventFilter(new WindowKeys(this));

  // Data flow: edits → project → re-plan → every view.
  connect(canvas_, &WorkspaceCanvas::edited, project_, &Project::edit);
  connect(parameters_, &ParameterPanel::edited, project_, &Project::edit);
  connect(project_, &Project::scenarioChanged, this, [this] {
    canvas_->setScenario(project_->scenario());
    parameters_->setScenario(project_->scenario());
    replan();
  });
  connect(project_, &Project::fileStateChanged, this, &MainWindow::updateTitle);
  connect(project_, &Project::scenarioChanged, this, &MainWindow::updateTitle);  // its name
  connect(planning_, &Planning::updated, this, &MainWindow::showPlans);
  connect(planning_, &Planning::simulated, this, [this] {
    const auto simulation = planning_->simulation();
    robotView_->setSimulation(simulation);
    plots_->setSimulation(simulation);
    comparison_->setSimulation(simulation);
    if (!simulation->error.isEmpty())
      statusBar()->showMessage(tr("Not simulated: %1").arg(simulation->error), 8000);
  });
  connect(comparison_, &ComparisonTable::trackedValuesShown, planning_,
          &Planning::setTrackedTableWanted);
  connect(comparison_, &ComparisonTable::overlayChanged, this, &MainWindow::replan);
  connect(comparison_, &ComparisonTable::timeScaleRequested, this, [this](double k) {
    Scenario s = project_->scenario();
    s.timing = timeScaledTiming(s.timing, k);
    project_->edit(s, tr("Time-scale to fit ×%1").arg(k, 0, 'f', 4));
  });
  connect(comparison_, &ComparisonTable::methodActivated, this, [this](Method m) {
    Scenario s = project_->scenario();
    s.planner.method = m;
    project_->edit(s, tr("Method %1").arg(methodName(m)));
  });
  // One time cursor for the canvas, the plots, the 3D view and the timeline.
  connect(timeline_, &Timeline::timeChanged, this, [this](double t) {
    canvas_->setTime(t);
    plots_->setTime(t);
    robotView_->setTime(t);
    lookahead_->setTime(t);
  });
  // ← / → in the 3D view: one servo period, paused (MuJoCo's simulate steps one step).
  connect(robotView_, &RobotView::stepRequested, this, [this](int direction) {
    timeline_->setPlaying(false);
    timeline_->setTime(timeline_->time() + direction * project_->scenario().servoPeriod);
  });
  connect(plots_, &PlotPanel::timeRequested, timeline_, &Timeline::setTime);
  // The tour raises the view each step is best seen in, and asks before it ends.
  connect(tour_, &TourPanel::viewRequested, this,
          [this](TourView view) { raiseDock(dockOf(view)); });
  connect(tour_, &TourPanel::leaveRequested, this, &MainWindow::leaveTour);
  // The controller's Export ticks…: a file dialog, then the job's ticks saved (atomically), or
  // the first of them, of a run cut short (the file format has no room for a note: the status
  // bar says it is partial).
  connect(controller_, &ControllerPanel::exportTicksRequested, this,
          [this](std::shared_ptr<const StreamJob> job, std::size_t ticks) {
            const std::size_t all = job->ticks.pulses.size();
            const QString note =
                ticks < all ? tr("a partial run, the %1 of %2 ticks the controller acknowledged")
                                  .arg(ticks)
                                  .arg(all)
                            : QString();
            exportFile(
                tr("ticks"), "ticks.csv", tr("Tick stream (*.csv);;All files (*)"),
                [&](const QString& file) {
                  saveTickStream(job->ticks.first(ticks), file.toStdString());
                },
                note);
          });
  connect(canvas_, &WorkspaceCanvas::cursorMoved, cursorLabel_, &QLabel::setText);
  // The canvas's selected vertex and the points table's current row follow each other.
  connect(canvas_, &WorkspaceCanvas::vertexSelected, points_, &PointsPanel::selectPoint);
  connect(points_, &PointsPanel::pointSelected, canvas_, &WorkspaceCanvas::selectVertex);
  connect(canvas_, &WorkspaceCanvas::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 6000); });

  // A recovery copy of the unsaved work, kept while the project is dirty.
  if (!options_.recoveryDir.isEmpty()) {
    try {
      recovery_ = std::make_unique<RecoveryKeeper>(
          project_, std::make_unique<RecoveryStore>(options_.recoveryDir),
          [this] { return viewStateToJson(viewState()); });
      connect(recovery_.get(), &RecoveryKeeper::failed, this, [this](const QString& m) {
        statusBar()->showMessage(tr("Recovery copy: %1").arg(m), 15000);
      });
    } catch (const std::exception& e) {
      statusBar()->showMessage(tr("No recovery copies: %1").arg(e.what()), 15000);
    }
  }

  // 1440×900, or the screen's room when it has less; then the remembered geometry and each
  // workspace's remembered arrangement, and the workspace last used (the first the first time).
  resize(QSize(1440, 900).boundedTo(screen()->availableGeometry().size()));
  QString workspace = allWorkspaces().front().id;
  if (options_.useSettings) {
    QSettings settings;
    restoreGeometryOnScreen(*this, settings.value("window/geometry").toByteArray());
    for (const WorkspaceInfo& w : allWorkspaces()) {
      settings.beginGroup(QString("workspaces/") + w.id);
      if (settings.contains("state")) {
        WorkspaceLayout layout{settings.value("state").toByteArray(), {}};
        const QVariantMap shares = settings.value("shares").toMap();
        for (auto it = shares.begin(); it != shares.end(); ++it)
          if (const double share = it.value().toDouble(); share > 0 && share < 1)
            layout.shares[it.key()] = share;
        workspaceLayouts_[w.id] = layout;
      }
      settings.endGroup();
    }
    if (findWorkspace(settings.value("workspace").toString()))
      workspace = settings.value("workspace").toString();
    lastDir_ = settings.value("lastDir", QDir::homePath()).toString();
  }
  showWorkspace(workspace);
  if (lastDir_.isEmpty() || isInExamples(lastDir_)) lastDir_ = QDir::homePath();
  canvas_->setScenario(project_->scenario());
  parameters_->setScenario(project_->scenario());
  replan();
  updateTitle();
}

MainWindow::~MainWindow() {
  // The project (a child) still signals while QWidget destroys the children, when this window's
  // own part is already gone (its undo stack reports "clean" as it dies): stop listening first.
  disconnect(project_, nullptr, this, nullptr);
}

void MainWindow::setDialogs(std::unique_ptr<Dialogs> dialogs) {
  dialogs_ = std::move(dialogs);
}

// --- Layout ---

void MainWindow::buildDocks() {
  // Every dock's content scrolls when the window is smaller than it would like: the window's
  // minimum size is set by no panel (a form stays at its own width and scrolls vertically).
  auto dock = [this](const QString& title, const QString& name, QWidget* content,
                     Qt::DockWidgetArea area, bool scrolls) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    if (scrolls) {
      auto* scroll = new QScrollArea;
      scroll->setWidget(content);
      scroll->setWidgetResizable(true);
      scroll->setFrameShape(QFrame::NoFrame);
      content = scroll;
    }
    d->setWidget(content);
    addDockWidget(area, d);
    d->installEventFilter(this);
    return d;
  };
  QDockWidget* parameters =
      dock(tr("Parameters"), "parameters", parameters_, Qt::LeftDockWidgetArea, true);
  auto* parameterScroll = static_cast<QScrollArea*>(parameters->widget());
  parameterScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  parameterScroll->setMinimumWidth(parameters_->sizeHint().width() + 24);
  dock(tr("Plots"), "plots", plots_, Qt::RightDockWidgetArea, false);
  dock(tr("Comparison: the methods side by side"), "comparison", comparison_,
       Qt::BottomDockWidgetArea, true);
  dock(tr("3D"), "view3d", robotView_, Qt::RightDockWidgetArea, false);
  dock(tr("Controller"), "controller", controller_, Qt::RightDockWidgetArea, true);
  // Table 2 as a ranking chart: one column as bars.
  dock(tr("Ranking"), "ranking", comparison_->ranking(), Qt::RightDockWidgetArea, false);
  dock(tr("Explain"), "explain", explanation_, Qt::RightDockWidgetArea, false);
  dock(tr("Sweep"), "sweep", sweep_, Qt::RightDockWidgetArea, true);
  dock(tr("Points and knots"), "points", points_, Qt::RightDockWidgetArea, false);
  // The guided tour, under the parameters, while it runs; left only by its Leave button (which
  // asks whether to return to the user's scenario).
  QDockWidget* tourDock = dock(tr("Guided tour"), "tour", tour_, Qt::LeftDockWidgetArea, true);
  tourDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  tourDock->hide();

  auto* bar = new QToolBar(tr("Timeline"), this);
  bar->setObjectName("timeline");
  bar->addWidget(timeline_);
  addToolBar(Qt::BottomToolBarArea, bar);
}

// --- Workspaces ---

void MainWindow::showWorkspace(const QString& id) {
  const WorkspaceInfo* next = findWorkspace(id);
  if (!next) return;
  // Remember how the workspace being left was arranged, then arrange the next as it was left (or
  // by its default the first time).
  if (!workspace_.isEmpty()) workspaceLayouts_[workspace_] = {saveState(), shares_};
  workspace_ = next->id;
  if (const auto it = workspaceLayouts_.find(workspace_); it != workspaceLayouts_.end()) {
    shares_ = it->second.shares;
    restoringDocks_ = true;
    restoreState(it->second.state);
    restoringDocks_ = false;
    applyShares();
  } else {
    restoringDocks_ = true;
    shares_ = arrangeDocks(*this, *next);
    restoringDocks_ = false;
    applyShares();
  }
  for (QAction* a : workspaceActions_->actions()) a->setChecked(a->data().toString() == workspace_);
}

void MainWindow::resetLayout() {
  workspaceLayouts_.erase(workspace_);
  const QString id = workspace_;
  workspace_.clear();
  showWorkspace(id);
}

void MainWindow::applyShares() {
  restoringDocks_ = true;
  for (const auto& [name, share] : shares_) {
    auto* d = findChild<QDockWidget*>(name);
    if (!d || !d->isVisible()) continue;
    const bool across = dockWidgetArea(d) == Qt::BottomDockWidgetArea;
    resizeDocks({d}, {static_cast<int>(share * (across ? height() : width()))},
                across ? Qt::Vertical : Qt::Horizontal);
  }
  restoringDocks_ = false;
}

bool MainWindow::raiseDock(const QString& objectName) {
  auto* d = findChild<QDockWidget*>(objectName);
  if (!d) return false;
  d->show();
  d->raise();
  return true;
}

void MainWindow::buildActions() {
  auto action = [this](QMenu* menu, const QString& text, const QKeySequence& key, auto slot) {
    QAction* a = menu->addAction(text);
    if (!key.isEmpty()) a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    return a;
  };
  const auto icon = [this](QStyle::StandardPixmap p) { return style()->standardIcon(p); };

  // File.
  QMenu* file = menuBar()->addMenu(tr("&File"));
  action(file, tr("&New"), QKeySequence::New, &MainWindow::newProject)
      ->setIcon(icon(QStyle::SP_FileIcon));
  action(file, tr("&Open…"), QKeySequence::Open, &MainWindow::openDialog)
      ->setIcon(icon(QStyle::SP_DialogOpenButton));
  action(file, tr("&Import…"), QKeySequence(tr("Ctrl+I")), &MainWindow::importDialog);
  file->addMenu(buildRecentMenu());
  QMenu* examples = file->addMenu(tr("Open &example"));
  for (const QFileInfo& f :
       QDir(examplesDir()).entryInfoList({"*.json"}, QDir::Files, QDir::Name)) {
    const QString path = f.absoluteFilePath();
    examples->addAction(f.completeBaseName(), this, [this, path] { openFile(path); });
  }
  action(file, tr("&Save"), QKeySequence::Save, &MainWindow::save)
      ->setIcon(icon(QStyle::SP_DialogSaveButton));
  action(file, tr("Save &as…"), QKeySequence(), &MainWindow::saveAs)
      ->setShortcuts(keysFor(QKeySequence::SaveAs, tr("Ctrl+Shift+S")));
  file->addSeparator();
  action(file, tr("Export &trajectory (CSV/JSON)…"), QKeySequence(tr("Ctrl+E")),
         &MainWindow::exportTrajectory);
  action(file, tr("Export all &shown methods' trajectories (CSV/JSON)…"), QKeySequence(),
         &MainWindow::exportShownTrajectories);
  action(file, tr("Export &comparison table…"), QKeySequence(), &MainWindow::exportComparison);
  action(file, tr("Export &plots (PNG/PDF/SVG)…"), QKeySequence(tr("Ctrl+Shift+E")),
         &MainWindow::exportPlots);
  action(file, tr("Export ca&nvas (PNG/PDF/SVG)…"), QKeySequence(), &MainWindow::exportCanvas);
  file->addSeparator();
  action(file, tr("&Quit"), QKeySequence::Quit, &QWidget::close);

  // Edit.
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = project_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setIcon(icon(QStyle::SP_ArrowBack));
  QAction* redo = project_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcuts(WindowKeys::redoKeys());
  redo->setIcon(icon(QStyle::SP_ArrowForward));
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  action(edit, tr("&Delete vertex"), QKeySequence::Delete, [this] { canvas_->deleteSelection(); });
  QAction* snap = edit->addAction(toolIcon(ToolIcon::Snap), tr("S&nap to grid"));
  snap->setShortcut(QKeySequence(tr("G")));
  snap->setCheckable(true);
  snap->setToolTip(tr("Snap drawn and dragged points to the grid (G)"));
  connect(snap, &QAction::toggled, canvas_, &WorkspaceCanvas::setSnap);

  // Tools.
  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  auto* toolGroup = new QActionGroup(this);
  struct ToolEntry {
    WorkspaceCanvas::Tool tool;
    ToolIcon icon;
    QString text, key, tip;
  };
  const ToolEntry entries[] = {
      {WorkspaceCanvas::Tool::Select, ToolIcon::Select, tr("&Select"), "V",
       tr("Select and drag knots or vertices (V)")},
      {WorkspaceCanvas::Tool::Line, ToolIcon::Line, tr("&Line"), "L",
       tr("Draw a line: drag, or click twice (L)")},
      {WorkspaceCanvas::Tool::Polyline, ToolIcon::Polyline, tr("&Polyline"), "P",
       tr("Draw a polyline: click the points, double-click or Enter to end (P)")},
      {WorkspaceCanvas::Tool::Arc, ToolIcon::Arc, tr("&Arc"), "A",
       tr("Draw an arc: click the centre, the start, then the end (A)")},
      {WorkspaceCanvas::Tool::Freehand, ToolIcon::Freehand, tr("&Freehand"), "D",
       tr("Draw freehand: drag (D)")},
  };
  QToolBar* bar = addToolBar(tr("Tools"));
  bar->setObjectName("tools");
  bar->setIconSize(QSize(22, 22));
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  for (const ToolEntry& e : entries) {
    QAction* a = tools->addAction(toolIcon(e.icon), e.text);
    a->setShortcut(QKeySequence(e.key));
    a->setToolTip(e.tip);
    a->setCheckable(true);
    a->setChecked(e.tool == WorkspaceCanvas::Tool::Select);
    toolGroup->addAction(a);
    bar->addAction(a);
    const auto tool = e.tool;
    connect(a, &QAction::triggered, this, [this, tool] { canvas_->setTool(tool); });
  }
  bar->addSeparator();
  bar->addAction(snap);

  // View.
  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* fit =
      action(view, tr("&Fit path"), QKeySequence(tr("F")), [this] { canvas_->fitToView(); });
  fit->setIcon(toolIcon(ToolIcon::Fit));
  fit->setToolTip(tr("Fit the path and the arm into the canvas (F)"));
  bar->addAction(fit);
  action(view, tr("Fit the whole &workspace"), QKeySequence(tr("Shift+F")),
         [this] { canvas_->fitToWorkspace(); });
  action(view, tr("Zoom &in"), QKeySequence::ZoomIn, [this] { canvas_->zoomBy(1.25); });
  action(view, tr("Zoom &out"), QKeySequence::ZoomOut, [this] { canvas_->zoomBy(0.8); });
  action(view, tr("&Reset plot view"), QKeySequence(tr("R")), [this] { plots_->resetView(); });
  view->addAction(robotView_->resetViewAction());
  view->addAction(robotView_->topViewAction());
  QAction* lookahead = view->addAction(tr("&Look-ahead window"));
  lookahead->setCheckable(true);
  lookahead->setChecked(true);
  lookahead->setToolTip(
      tr("Under the canvas: what the on-line planner has received and holds at the time cursor"));
  connect(lookahead, &QAction::toggled, lookahead_, &QWidget::setVisible);
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>())
    if (d->objectName() != "tour") view->addAction(d->toggleViewAction());

  errorGain_ = new QSpinBox(this);
  errorGain_->setRange(1, 100);
  errorGain_->setValue(static_cast<int>(canvas_->errorGain()));
  errorGain_->setPrefix(tr("path error ×"));
  errorGain_->setToolTip(
      tr("Magnification of the tool's deviation from the desired point on the canvas "
         "(×1 … ×100), so that sub-millimetre errors become visible"));
  connect(errorGain_, &QSpinBox::valueChanged, canvas_, &WorkspaceCanvas::setErrorGain);
  connect(errorGain_, &QSpinBox::valueChanged, robotView_, &RobotView::setErrorGain);
  robotView_->setErrorGain(canvas_->errorGain());
  bar->addSeparator();
  bar->addWidget(errorGain_);

  // Presentation: larger fonts for a projector, and the whole screen.
  QAction* present = view->addAction(tr("&Presentation mode"));
  present->setCheckable(true);
  present->setShortcut(QKeySequence(tr("Ctrl+Shift+P")));
  present->setToolTip(tr("Larger fonts and lines, for a projector"));
  connect(present, &QAction::toggled, this, &MainWindow::setPresentationMode);
  action(view, tr("&Full screen"), QKeySequence(tr("F11")),
         [this] { isFullScreen() ? showNormal() : showFullScreen(); });

  // Workspaces: one per task, Ctrl+1 … Ctrl+5, on their own toolbar too; Reset layout gives the
  // current one its default arrangement back.
  QMenu* workspaces = menuBar()->addMenu(tr("&Workspace"));
  auto* workspaceBar = new QToolBar(tr("Workspaces"), this);
  workspaceBar->setObjectName("workspaces");
  workspaceActions_ = new QActionGroup(this);
  int key = 0;
  for (const WorkspaceInfo& w : allWorkspaces()) {
    QAction* a = workspaces->addAction(tr(w.title));
    a->setCheckable(true);
    a->setData(QString(w.id));
    a->setToolTip(tr(w.summary));
    a->setShortcut(QKeySequence(QString("Ctrl+%1").arg(++key)));
    workspaceActions_->addAction(a);
    workspaceBar->addAction(a);
    const QString id = w.id;
    connect(a, &QAction::triggered, this, [this, id] { showWorkspace(id); });
  }
  workspaces->addSeparator();
  action(workspaces, tr("&Reset layout"), {}, &MainWindow::resetLayout);
  addToolBar(Qt::TopToolBarArea, workspaceBar);

  // Planner: every method, the first nine on Alt+1 … Alt+9.
  QMenu* planner = menuBar()->addMenu(tr("&Planner"));
  methodActions_ = new QActionGroup(this);
  int index = 0;
  for (const MethodInfo& info : allMethods()) {
    QAction* a = planner->addAction(methodName(info.method));
    a->setCheckable(true);
    a->setData(static_cast<int>(info.method));
    a->setToolTip(methodId(info.method));
    if (++index <= 9) a->setShortcut(QKeySequence(QString("Alt+%1").arg(index)));
    methodActions_->addAction(a);
    const Method m = info.method;
    connect(a, &QAction::triggered, this, [this, m] {
      Scenario s = project_->scenario();
      s.planner.method = m;
      project_->edit(s, tr("Method %1").arg(methodName(m)));
    });
  }

  // Playback.
  QMenu* play = menuBar()->addMenu(tr("P&layback"));
  action(play, tr("&Play / pause"), QKeySequence(Qt::Key_Space),
         [this] { timeline_->togglePlaying(); });
  action(play, tr("P&revious knot"), QKeySequence(Qt::Key_PageUp),
         [this] { timeline_->stepKnot(-1); });
  action(play, tr("&Next knot"), QKeySequence(Qt::Key_PageDown),
         [this] { timeline_->stepKnot(+1); });
  action(play, tr("&Start"), QKeySequence(Qt::Key_Home), [this] { timeline_->setTime(-1e300); });
  action(play, tr("&End"), QKeySequence(Qt::Key_End), [this] { timeline_->setTime(1e300); });

  // Help.
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  action(help, tr("&Quick start"), QKeySequence::HelpContents, [this] {
    QuickStartDialog dialog(this);
    dialog.exec();
  });
  action(help, tr("&Guided tour of the paper example"), QKeySequence(), &MainWindow::startTour);
  action(help, tr("&About TrajLab"), QKeySequence(), [this] {
    QMessageBox::about(
        this, tr("About TrajLab"),
        tr("<b>TrajLab %1</b><p>On-line trajectory planners of Cho, Suh, Lim, Yang and Im (1989) "
           "on "
           "a 2-axis SCARA: draw a path, tune the knots, s, block size and blend time, and see the "
           "joint motion and the path error at once.</p>")
            .arg(QApplication::applicationVersion()));
  });
}

QMenu* MainWindow::buildRecentMenu() {
  auto* menu = new QMenu(tr("Open &recent"), this);
  connect(menu, &QMenu::aboutToShow, this, [this, menu] {
    menu->clear();
    const QStringList files = QSettings().value("recentFiles").toStringList();
    for (const QString& f : files)
      menu->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); })->setToolTip(f);
    if (files.isEmpty()) menu->addAction(tr("(none)"))->setEnabled(false);
  });
  return menu;
}

// --- Planning and views ---

void MainWindow::replan() {
  planning_->request({project_->scenario(), comparison_->overlay()});
}

void MainWindow::showPlans() {
  const auto plans = planning_->current();
  const QString& error = planning_->error();
  canvas_->setPlans(plans, error);
  if (error.isEmpty()) {
    parameters_->clearProblems();
  } else {
    parameters_->showProblem(error);
    statusBar()->showMessage(tr("Not planned: %1").arg(error), 8000);
    planLabel_->setText(planning_->cancelled() ? tr("planning cancelled") : tr("not planned"));
  }
  // Table 2 always shows the newest scenario's methods, or says its values are stale.
  comparison_->setTable(planning_->table(), planning_->tableIsStale() ? error : QString());
  if (plans) parameters_->setKnotSearch(plans->prepared.knotSearch);
  if (!plans || plans.get() == shownPlans_) return;
  shownPlans_ = plans.get();
  plots_->setPlans(plans);
  lookahead_->setPlans(plans);
  robotView_->setPlans(plans);
  const auto& joints = plans->main.metrics.joints;
  parameters_->setSuggestedAlpha(std::max(joints[0].maxAcc, joints[1].maxAcc));
  const KnotSet& knots = plans->prepared.knots;
  timeline_->setKnotTimes(knots.time);
  timeline_->setRange(knots.time.front(), knots.time.back());
  plots_->setTime(timeline_->time());
  canvas_->setTime(timeline_->time());
  robotView_->setTime(timeline_->time());
  lookahead_->setTime(timeline_->time());
  for (QAction* a : methodActions_->actions())
    a->setChecked(a->data().toInt() == static_cast<int>(project_->scenario().planner.method));
  planLabel_->setText(tr("planned in %1 ms").arg(planning_->lastElapsedMs(), 0, 'f', 1));
}

void MainWindow::startTour() {
  raiseDock("tour");
  // Half the left side: the step's text is the lesson.
  if (auto* d = findChild<QDockWidget*>("tour")) resizeDocks({d}, {height() / 2}, Qt::Vertical);
  tour_->start();
}

void MainWindow::leaveTour() {
  switch (dialogs_->askLeaveTour(this)) {
    case Dialogs::TourLeaveChoice::Restore:
      tour_->leave(true);
      break;
    case Dialogs::TourLeaveChoice::Keep:
      tour_->leave(false);
      break;
    case Dialogs::TourLeaveChoice::Cancel:
      return;
  }
  if (auto* d = findChild<QDockWidget*>("tour")) d->hide();
}

bool MainWindow::offerRecovery() {
  return recovery_ && trajlab::offerRecovery(*this, *recovery_, *dialogs_, options_.recoveryAnswer);
}

bool MainWindow::showRobotView() {
  raiseDock("view3d");
  QApplication::processEvents();
  return robotView_->view() != nullptr;
}

void MainWindow::updateTitle() {
  setWindowTitle(QString("%1[*] — TrajLab").arg(project_->displayName()));
  setWindowModified(project_->isDirty());
}

ViewState MainWindow::viewState() const {
  ViewState v;
  v.canvasCenter = canvas_->viewCenter();
  v.canvasScale = canvas_->viewScale();
  v.errorGain = canvas_->errorGain();
  v.overlay = comparison_->overlay();
  v.time = timeline_->time();
  return v;
}

void MainWindow::applyViewState(const ViewState& view) {
  if (view.canvasCenter)
    canvas_->restoreView(*view.canvasCenter, view.canvasScale);
  else
    canvas_->fitToView();
  errorGain_->setValue(static_cast<int>(view.errorGain));
  comparison_->setOverlay(view.overlay);
  replan();
  timeline_->setTime(view.time);
}

// --- Files ---

void MainWindow::showError(const QString& title, const QString& text) {
  statusBar()->showMessage(title, 8000);
  dialogs_->error(this, title, text);
}

bool MainWindow::maybeSave() {
  if (!project_->isDirty()) return true;
  switch (dialogs_->askSaveChanges(this, project_->displayName())) {
    case Dialogs::SaveChoice::Save:
      return save();
    case Dialogs::SaveChoice::Discard:
      return true;
    case Dialogs::SaveChoice::Cancel:
      break;
  }
  return false;
}

void MainWindow::newProject() {
  if (!maybeSave()) return;
  project_->reset(paperExample());
  applyViewState(ViewState{});
}

void MainWindow::openDialog() {
  const QString file =
      dialogs_->openFileName(this, tr("Open scenario"), lastDir(), tr(kProjectFilter));
  if (!file.isEmpty()) openFile(file);
}

void MainWindow::importDialog() {
  const QString file =
      dialogs_->openFileName(this, tr("Import a drawing"), lastDir(), drawingFileFilter());
  if (!file.isEmpty()) importFile(file);
}

bool MainWindow::importFile(const QString& file) {
  QString note;
  Scenario imported;
  try {
    imported = importedScenario(file, project_->scenario(), &note);
  } catch (const std::exception& e) {  // ScenarioError lists every problem, one a line
    showError(tr("Cannot import %1").arg(QFileInfo(file).fileName()), inDisplayUnits(e.what()));
    return false;
  }
  project_->edit(imported, tr("Import %1").arg(QFileInfo(file).fileName()));
  rememberDir(file);
  statusBar()->showMessage(
      note.isEmpty() ? tr("Imported %1").arg(QFileInfo(file).fileName()) : note, 8000);
  return true;
}

bool MainWindow::openFile(const QString& file) {
  if (!maybeSave()) return false;
  ViewState view;
  try {
    view = project_->load(file);
  } catch (const std::exception& e) {  // ScenarioError lists every problem, one a line
    showError(tr("Cannot open %1").arg(QFileInfo(file).fileName()), inDisplayUnits(e.what()));
    return false;
  }
  applyViewState(view);
  addRecentFile(project_->fileName());
  rememberDir(file);
  statusBar()->showMessage(
      project_->isReadOnly()
          ? tr("Opened %1, a built-in example: Save asks where to keep your copy")
                .arg(project_->fileName())
          : tr("Opened %1").arg(project_->fileName()),
      4000);
  return true;
}

bool MainWindow::save() {
  // A built-in example is read-only: Save is Save as….
  const bool ask = project_->fileName().isEmpty() || project_->isReadOnly();
  return ask ? saveAs() : saveTo(project_->fileName());
}

bool MainWindow::saveAs() {
  // A copy of an example is offered in the user's folder, never in the examples'.
  const QString name = QFileInfo(project_->fileName()).fileName();
  const QString suggestion = project_->fileName().isEmpty()
                                 ? QDir(lastDir()).filePath("scenario.json")
                             : project_->isReadOnly() ? QDir(lastDir()).filePath(name)
                                                      : project_->fileName();
  const QString file =
      dialogs_->saveFileName(this, tr("Save scenario"), suggestion, tr(kProjectFilter));
  return !file.isEmpty() && saveTo(file);
}

bool MainWindow::saveTo(const QString& file) {
  try {
    project_->save(file, viewStateToJson(viewState()));
  } catch (const std::exception& e) {
    showError(tr("Cannot save %1").arg(QFileInfo(file).fileName()), inDisplayUnits(e.what()));
    return false;
  }
  addRecentFile(project_->fileName());
  rememberDir(file);
  statusBar()->showMessage(tr("Saved %1").arg(project_->fileName()), 4000);
  return true;
}

// --- Exports ---

// Asks for a file name, writes it with `write`, then remembers the folder and reports ("Exported
// FILE", and `note` after it when there is one); a failed write says why and leaves nothing
// half-written (the writers are atomic).
void MainWindow::exportFile(const QString& what, const QString& suggestion, const QString& filter,
                            const std::function<void(const QString&)>& write, const QString& note) {
  const QString file = dialogs_->saveFileName(this, tr("Export %1").arg(what),
                                              QDir(lastDir()).filePath(suggestion), filter);
  if (file.isEmpty()) return;
  try {
    write(file);
    rememberDir(file);
    statusBar()->showMessage(
        note.isEmpty() ? tr("Exported %1").arg(file) : tr("Exported %1: %2").arg(file, note),
        note.isEmpty() ? 4000 : 15000);
  } catch (const std::exception& e) {
    showError(tr("Cannot export the %1").arg(what), inDisplayUnits(e.what()));
  }
}

// The current plans, or an error to the user when there are none to export.
std::shared_ptr<const PlanSet> MainWindow::plansToExport() {
  const auto plans = planning_->current();
  if (plans && planning_->error().isEmpty()) return plans;
  showError(tr("Nothing to export"),
            tr("The current scenario is not planned: %1").arg(planning_->error()));
  return nullptr;
}

void MainWindow::exportTrajectory() {
  const auto plans = plansToExport();
  if (!plans) return;
  exportFile(tr("trajectory"), "trajectory.csv",
             tr("CSV samples (*.csv);;JSON pieces and samples (*.json)"), [&](const QString& file) {
               saveTrajectory(file.toStdString(), plans->prepared, plans->main);
             });
}

// The own method and every overlaid one that plans, in one file with its metadata header.
void MainWindow::exportShownTrajectories() {
  const auto plans = plansToExport();
  if (!plans) return;
  std::vector<const PlanResult*> shown{&plans->main};
  std::vector<Method> methods{plans->main.settings.method};
  for (const MethodOutcome& o : plans->overlays)
    if (o.result) shown.push_back(&*o.result), methods.push_back(o.method);
  exportFile(tr("trajectories"), "trajectories.csv",
             tr("CSV, a row per method and sample (*.csv);;JSON per method (*.json)"),
             [&](const QString& file) {
               saveTrajectories(
                   file.toStdString(),
                   exportMeta(plans->prepared.scenario, project_->displayName().toStdString(),
                              methods, "trajectory"),
                   plans->prepared, shown);
             });
}

void MainWindow::exportComparison() {
  const auto plans = plansToExport();
  if (!plans) return;
  exportFile(
      tr("comparison"), "comparison.csv",
      tr("CSV table (*.csv);;JSON (*.json);;Markdown table (*.md)"), [this](const QString& file) {
        const std::string name = file.toStdString(), ext = fileExtension(name);
        if (ext == ".md")
          writeFileAtomically(name, comparison_->markdown());
        else if (ext == ".csv" || ext == ".json")
          saveComparison(name, planning_->table()->outcomes);
        else
          throw Error(name + ": unknown comparison format '" + ext + "' (use .csv, .json or .md)");
      });
}

void MainWindow::exportPlots() {
  exportFile(tr("plots"), "plots.png", tr(kImageFilter),
             [this](const QString& file) { plots_->exportTo(file); });
}

void MainWindow::exportCanvas() {
  exportFile(tr("canvas"), "workspace.png", tr(kImageFilter), [this](const QString& file) {
    exportImage(file, canvas_->size(), [this](QPaintDevice& device, bool) {
      QPainter painter(&device);
      canvas_->render(&painter);
    });
  });
}

// --- Settings ---

void MainWindow::addRecentFile(const QString& file) {
  if (!options_.useSettings) return;
  QSettings settings;
  QStringList files = settings.value("recentFiles").toStringList();
  files.removeAll(file);
  files.prepend(file);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings.setValue("recentFiles", files);
}

QString MainWindow::lastDir() const {
  return lastDir_;
}

void MainWindow::rememberDir(const QString& file) {
  const QString dir = QFileInfo(file).absolutePath();
  if (isInExamples(dir)) return;
  lastDir_ = dir;
  if (options_.useSettings) QSettings().setValue("lastDir", dir);
}

// --- Presentation mode ---

void MainWindow::setPresentationMode(bool on) {
  // The application's font, 1.5 times larger (every view follows it), and thicker plot lines.
  if (!normalFont_) normalFont_ = QApplication::font();
  QFont font = *normalFont_;
  if (on) font.setPointSizeF(font.pointSizeF() * 1.5);
  QApplication::setFont(font);
  plots_->setPresentationScale(on ? 2.0 : 1.0);
}

// --- Window events ---

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) return event->ignore();
  if (recovery_) recovery_->finish();  // a clean exit: saved, or discarded by the user
  if (options_.useSettings) {
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    workspaceLayouts_[workspace_] = {saveState(), shares_};
    for (const auto& [id, layout] : workspaceLayouts_) {
      settings.beginGroup("workspaces/" + id);
      settings.setValue("state", layout.state);
      QVariantMap shares;
      for (const auto& [name, share] : layout.shares) shares[name] = share;
      settings.setValue("shares", shares);
      settings.endGroup();
    }
    settings.setValue("workspace", workspace_);
  }
  event->accept();
}

void MainWindow::resizeEvent(QResizeEvent* event) {
  QMainWindow::resizeEvent(event);
  lastWindowSize_ = event->size();
  // Give the docks their share back (a small window squeezed them to their minimum).
  if (isVisible()) applyShares();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  // The shares set before the window was shown (a workspace arranged at start) take effect now.
  applyShares();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  // A dock resized by a separator the user drags (a mouse button held, the window keeping its
  // size) sets its share; one resized by the layout or the window's own resize does not.
  if (event->type() == QEvent::Resize && !restoringDocks_ && size() == lastWindowSize_ &&
      QApplication::mouseButtons() != Qt::NoButton)
    if (auto* d = qobject_cast<QDockWidget*>(watched); d && shares_.count(d->objectName())) {
      const bool across = dockWidgetArea(d) == Qt::BottomDockWidgetArea;
      shares_[d->objectName()] = across ? static_cast<double>(d->height()) / height()
                                        : static_cast<double>(d->width()) / width();
    }
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  event->acceptProposedAction();
  const QString file = urls.first().toLocalFile();
  if (isDrawingFile(file))
    importFile(file);
  else
    openFile(file);
}

}  // namespace trajlab
