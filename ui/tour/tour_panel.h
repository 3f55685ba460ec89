#pragma once
// The Tour dock: the guided tour of the paper's example (core/teach/guided_tour.h), stepped
// forwards and back in class. Each step's settings go on the project as one undoable edit, as a
// user would make it; the first step starts from resources/scenarios/paper-fig6.json. Leaving
// can return to the scenario the user had before the tour: to the same place in the undo history
// (so an unchanged, saved project is clean again) when that history is still there, else by one
// more undoable edit.

#include <QWidget>
#include <optional>

#include "teach/guided_tour.h"
#include "scenario/scenario.h"

class QLabel;
class QPushButton;
class QTextBrowser;
class QUndoCommand;

namespace trajlab {

struct Scenario;

class Project;

class TourPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TourPanel(Project* project, QWidget* parent = nullptr);

  bool active() const { return step_.has_value(); }
  int step() const { return step_.value_or(-1); }  // 0-based; −1 when not touring
  int stepCount() const;

  // Starts the tour at its first step (already touring: stays where it is). Throws nothing: a
  // paper example that cannot be read is shown in the panel and the tour does not start.
  void start();
  void next();  // the following step (none after the last)
  void back();  // the previous step (none before the first)
  // Ends the tour; `restore`: back to the scenario the user had before it.
  void leave(bool restore);

  QString text() const;  // what the panel says: the step's title and paragraph

 signals:
  void viewRequested(trajlab::TourView view);  // the step is best seen there
  void leaveRequested();                       // Leave pressed: the window asks, then leave()
  void activeChanged(bool active);

 private:
  void goTo(int step);  // applies step `step` and shows it
  void showState();

  Project* project_;
  std::optional<int> step_;
  // Where the user was: the undo index, the command just before it, and the scenario.
  int startIndex_ = 0;
  const QUndoCommand* startCommand_ = nullptr;
  Scenario before_;

  QLabel* counter_;
  QLabel* title_;
  QLabel* settings_;
  QTextBrowser* body_;  // scrolls when the dock is short
  QPushButton* back_;
  QPushButton* next_;
  QPushButton* leave_;
  QPushButton* start_;
};

}  // namespace trajlab
