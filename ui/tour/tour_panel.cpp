#include "tour/tour_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTextBrowser>
#include <QUndoStack>
#include <QVBoxLayout>

#include "project/project.h"
#include "shared/method_text.h"

namespace trajlab {

TourPanel::TourPanel(Project* project, QWidget* parent)
    : QWidget(parent),
      project_(project),
      counter_(new QLabel),
      title_(new QLabel),
      settings_(new QLabel),
      body_(new QTextBrowser),
      back_(new QPushButton(tr("◀ Back"))),
      next_(new QPushButton(tr("Next ▶"))),
      leave_(new QPushButton(tr("Leave tour"))),
      start_(new QPushButton(tr("Start the tour"))) {
  QFont bold = title_->font();
  bold.setBold(true);
  bold.setPointSizeF(bold.pointSizeF() * 1.15);
  title_->setFont(bold);
  title_->setWordWrap(true);
  body_->setFrameShape(QFrame::NoFrame);
  body_->setMinimumHeight(120);
  settings_->setWordWrap(true);
  back_->setToolTip(tr("The previous step, with its settings"));
  next_->setToolTip(tr("The next step, with its settings"));
  leave_->setToolTip(tr("End the tour; you can return to the scenario you had before it"));

  // Every button in the top row, so that a short dock (1366×768) scrolls the text, never them.
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(back_);
  buttons->addWidget(counter_, 1, Qt::AlignCenter);
  buttons->addWidget(next_);
  buttons->addWidget(leave_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(start_);
  layout->addWidget(title_);
  layout->addWidget(settings_);
  layout->addWidget(body_, 1);

  connect(back_, &QPushButton::clicked, this, &TourPanel::back);
  connect(next_, &QPushButton::clicked, this, &TourPanel::next);
  connect(start_, &QPushButton::clicked, this, &TourPanel::start);
  connect(leave_, &QPushButton::clicked, this, &TourPanel::leaveRequested);
  showState();
}

int TourPanel::stepCount() const {
  return static_cast<int>(guidedTour().size());
}

void TourPanel::start() {
  if (active()) return;
  Scenario paper;
  try {
    paper = tourStartScenario();
  } catch (const std::exception& e) {
    body_->setPlainText(tr("The tour cannot start: %1").arg(e.what()));
    return;
  }
  QUndoStack* undo = project_->undoStack();
  startIndex_ = undo->index();
  startCommand_ = startIndex_ > 0 ? undo->command(startIndex_ - 1) : nullptr;
  before_ = project_->scenario();
  // The first step on the paper example, in one undo step.
  const TourStep& first = guidedTour().front();
  step_ = 0;
  project_->edit(withTourStep(paper, first),
                 tr("Tour 1/%1: %2").arg(stepCount()).arg(QString::fromStdString(first.title)));
  showState();
  emit activeChanged(true);
  emit viewRequested(first.view);
}

void TourPanel::next() {
  if (active() && *step_ + 1 < stepCount()) goTo(*step_ + 1);
}

void TourPanel::back() {
  if (active() && *step_ > 0) goTo(*step_ - 1);
}

void TourPanel::goTo(int step) {
  const TourStep& s = guidedTour()[static_cast<size_t>(step)];
  step_ = step;
  project_->edit(
      withTourStep(project_->scenario(), s),
      tr("Tour %1/%2: %3").arg(step + 1).arg(stepCount()).arg(QString::fromStdString(s.title)));
  showState();
  emit viewRequested(s.view);
}

void TourPanel::leave(bool restore) {
  if (!active()) return;
  step_.reset();
  if (restore) {
    QUndoStack* undo = project_->undoStack();
    const bool historyKept = undo->count() >= startIndex_ &&
                             (startIndex_ == 0 ? startCommand_ == nullptr
                                               : undo->command(startIndex_ - 1) == startCommand_);
    if (historyKept) undo->setIndex(startIndex_);
    // A history replaced meanwhile (File ▸ Open, New): one more edit back.
    if (!(project_->scenario() == before_)) project_->edit(before_, tr("Leave the tour"));
  }
  showState();
  emit activeChanged(false);
}

QString TourPanel::text() const {
  return title_->text() + "\n" + body_->toPlainText();
}

void TourPanel::showState() {
  const bool touring = active();
  back_->setVisible(touring);
  next_->setVisible(touring);
  counter_->setVisible(touring);
  settings_->setVisible(touring);
  leave_->setVisible(touring);
  start_->setVisible(!touring);
  if (!touring) {
    title_->setText(tr("Guided tour of the paper example"));
    body_->setPlainText(
        tr("%1 steps through the paper's Fig. 6 example: linear interpolation and its impulses, "
           "the cubic block, overlapping, the mixed methods and what s does. Each step sets the "
           "method and the knots as you would (Undo takes them back); Leave returns to your "
           "scenario.")
            .arg(stepCount()));
    return;
  }
  const TourStep& s = guidedTour()[static_cast<size_t>(*step_)];
  counter_->setText(tr("step %1 of %2").arg(*step_ + 1).arg(stepCount()));
  title_->setText(QString::fromStdString(s.title));
  settings_->setText(tr("<i>%1 · n = %2 · s = %3</i>")
                         .arg(methodName(s.method).toHtmlEscaped())
                         .arg(s.segments)
                         .arg(s.s));
  body_->setPlainText(QString::fromStdString(s.text));
  back_->setEnabled(*step_ > 0);
  next_->setEnabled(*step_ + 1 < stepCount());
}

}  // namespace trajlab
