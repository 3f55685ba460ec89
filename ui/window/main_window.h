#pragma once
// The TrajLab window: the workspace canvas in the middle (the look-ahead strip under it), the
// parameters on the left (the guided tour under them while it runs), the live
// plots on the right with the 3D view, the controller and the method's explanation as tabs
// beside them, Table 2 below and the timeline at the bottom. It owns the project and the
// re-planning and wires every view to it.

#include <QFont>
#include <QMainWindow>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "scenario/view_state.h"
#include "window/dialogs.h"

class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace trajlab {

class ComparisonTable;
class ControllerPanel;
class Dialogs;
class ExplanationView;
class LookaheadStrip;
class ParameterPanel;
class Planning;
struct PlanSet;
class PlotPanel;
class PointsPanel;
class Project;
class RecoveryKeeper;
class RobotView;
class SweepPanel;
class Timeline;
class TourPanel;
class WorkspaceCanvas;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  struct Options {
    bool useSettings = true;  // restore and remember layout, recent files, last directory
    // Recovery copies of unsaved work are kept there (RecoveryStore::defaultDir(); "" = none).
    QString recoveryDir{};
    // offerRecovery's answer for every copy (--recovery); none: ask through the dialogs.
    std::optional<Dialogs::RecoveryChoice> recoveryAnswer{};
    // Table 2's tracked values simulated with every plan (true), or only while Table 2 shows them
    // (Planning::TableSimulation).
    bool simulateTableAlways = true;
  };
  explicit MainWindow(Options options, QWidget* parent = nullptr);
  MainWindow() : MainWindow(Options{}) {}
  ~MainWindow() override;

  // Replaces the dialogs (tests answer them without a person).
  void setDialogs(std::unique_ptr<Dialogs> dialogs);

  // File operations; each returns false when cancelled or failed (after telling the user why).
  bool openFile(const QString& file);  // asks to save unsaved changes first
  // Replaces the path by a drawing's first sub-path (an undoable edit; G-code, CSV of points).
  bool importFile(const QString& file);
  bool saveTo(const QString& file);
  void newProject();

  Project* project() const { return project_; }
  Planning* planning() const { return planning_; }
  WorkspaceCanvas* canvas() const { return canvas_; }
  ParameterPanel* parameters() const { return parameters_; }
  PlotPanel* plots() const { return plots_; }
  ComparisonTable* comparison() const { return comparison_; }
  Timeline* timeline() const { return timeline_; }
  RobotView* robotView() const { return robotView_; }
  ControllerPanel* controller() const { return controller_; }
  ExplanationView* explanation() const { return explanation_; }
  SweepPanel* sweep() const { return sweep_; }
  LookaheadStrip* lookahead() const { return lookahead_; }
  TourPanel* tour() const { return tour_; }
  PointsPanel* points() const { return points_; }
  // The recovery copy of this window's unsaved work; null without Options::recoveryDir (or when
  // its folder cannot be used: the status bar says why).
  RecoveryKeeper* recovery() const { return recovery_.get(); }
  // At start: offers the recovery copies instances that did not exit cleanly left (window/
  // recovery_offer.h); true when one was restored.
  bool offerRecovery();
  // Help ▸ Guided tour: shows the Tour dock and starts the tour (touring: stays where it is).
  void startTour();
  // Brings the 3D dock to the front; false when it has no 3D view (no OpenGL here).
  bool showRobotView();
  // Raises the dock named `objectName` ("ranking", "controller", …); false when there is none.
  bool raiseDock(const QString& objectName);

  // The workspaces (window/workspaces.h): shows the one with this id, arranged as the user left it
  // (the first time: its default); ids other than the workspaces' are ignored.
  void showWorkspace(const QString& id);
  QString workspace() const { return workspace_; }
  // Gives the current workspace its default arrangement back.
  void resetLayout();
  // View ▸ Presentation mode: the application's font 1.5 times larger, plot lines twice as thick.
  void setPresentationMode(bool on);

  QString lastDir() const;  // where the next file dialog opens
  ViewState viewState() const;
  void applyViewState(const ViewState& view);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildActions();
  void buildDocks();
  QMenu* buildRecentMenu();
  void replan();
  void showPlans();
  void updateTitle();
  bool maybeSave();
  bool save();
  bool saveAs();
  void openDialog();
  void importDialog();
  void exportTrajectory();
  void exportShownTrajectories();
  void exportComparison();
  void exportPlots();
  void exportCanvas();
  void leaveTour();
  void exportFile(const QString& what, const QString& suggestion, const QString& filter,
                  const std::function<void(const QString&)>& write, const QString& note = {});
  std::shared_ptr<const PlanSet> plansToExport();
  void addRecentFile(const QString& file);
  void rememberDir(const QString& file);
  void showError(const QString& title, const QString& text);

  Options options_;
  std::unique_ptr<Dialogs> dialogs_;
  Project* project_;
  Planning* planning_;
  WorkspaceCanvas* canvas_;
  ParameterPanel* parameters_;
  PlotPanel* plots_;
  ComparisonTable* comparison_;
  Timeline* timeline_;
  RobotView* robotView_;
  ControllerPanel* controller_;
  ExplanationView* explanation_;
  SweepPanel* sweep_;
  LookaheadStrip* lookahead_;
  TourPanel* tour_;
  PointsPanel* points_;
  std::unique_ptr<RecoveryKeeper> recovery_;  // destroyed before the project it watches
  QSpinBox* errorGain_ = nullptr;
  QActionGroup* methodActions_ = nullptr;
  QLabel* cursorLabel_;
  QLabel* planLabel_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  QString lastDir_;
  // The current workspace, and how each one was left: its docks' state and their shares of the
  // window (kept while the window is squeezed and given back when it grows; a separator the user
  // drags sets them).
  struct WorkspaceLayout {
    QByteArray state;
    std::map<QString, double> shares;
  };
  void applyShares();
  QString workspace_;
  std::map<QString, WorkspaceLayout> workspaceLayouts_;
  std::map<QString, double> shares_;
  QActionGroup* workspaceActions_ = nullptr;
  std::optional<QFont> normalFont_;  // the font before presentation mode
  bool restoringDocks_ = false;
  QSize lastWindowSize_;  // where file dialogs open (never the built-in examples' folder)
  const void* shownPlans_ = nullptr;  // the plan set the views show, to skip redundant redraws
};

}  // namespace trajlab
