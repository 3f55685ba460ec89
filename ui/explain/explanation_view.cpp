#include "explain/explanation_view.h"

#include "explain/explanation_html.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "project/project.h"

namespace trajlab {

ExplanationView::ExplanationView(const Project* project, QWidget* parent)
    : QTextBrowser(parent), project_(project) {
  setObjectName("explanation");
  setOpenLinks(false);
  document()->setDocumentMargin(10);
  connect(project_, &Project::scenarioChanged, this,
          [this] { showPlanner(project_->scenario().planner); });
  showPlanner(project_->scenario().planner);
}

QSize ExplanationView::minimumSizeHint() const {
  return {300, 220};
}

QSize ExplanationView::sizeHint() const {
  return {420, 600};
}

void ExplanationView::showPlanner(const PlannerSettings& settings) {
  const bool same =
      !empty_ && settings.method == shown_.method &&
      (!methodInfo(settings.method).tunesBlockSize() || settings.blockSize == shown_.blockSize);
  if (same) return;
  shown_ = settings;
  empty_ = false;
  setHtml(explanationHtml(settings));
}

}  // namespace trajlab
