#pragma once
// The Explain dock: the current method of the project's scenario in plain words (core/teach) —
// its pieces, continuity, look-ahead, corrected equations, the paper's misprints and what Table 2
// shows — following every change of the method.

#include <QTextBrowser>

#include "plan/planner_settings.h"

namespace trajlab {

class Project;

class ExplanationView : public QTextBrowser {
  Q_OBJECT
 public:
  // Shows `project`'s current method and follows its scenario.
  explicit ExplanationView(const Project* project, QWidget* parent = nullptr);

  // The method shown.
  Method method() const { return shown_.method; }

  QSize minimumSizeHint() const override;
  QSize sizeHint() const override;

 private:
  // Shows the explanation of `settings`' method, unless it is already shown.
  void showPlanner(const PlannerSettings& settings);

  const Project* project_;
  PlannerSettings shown_;
  bool empty_ = true;  // nothing shown yet
};

}  // namespace trajlab
