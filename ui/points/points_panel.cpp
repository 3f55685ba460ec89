#include "points/points_panel.h"

#include <QApplication>
#include <QClipboard>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <set>

#include "points/knot_table_model.h"
#include "points/path_points_model.h"
#include "points/table_text.h"
#include "project/planning.h"
#include "project/project.h"
#include "shared/method_text.h"

namespace trajlab {

namespace {

// A compact table of numbers, selected by cells, its header row always shown.
QTableView* numberTable(QAbstractItemModel* model) {
  auto* view = new QTableView;
  view->setModel(model);
  view->setSelectionBehavior(QAbstractItemView::SelectItems);
  view->setSelectionMode(QAbstractItemView::ExtendedSelection);
  view->verticalHeader()->setDefaultSectionSize(view->fontMetrics().height() + 6);
  view->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  view->setWordWrap(false);
  return view;
}

// A caption above a table.
QLabel* caption() {
  auto* label = new QLabel;
  label->setWordWrap(true);
  return label;
}

// A side of the splitter: `top` above `table`, which takes the room, and `under` (if any) below.
QWidget* tableColumn(QLayout* top, QTableView* table, QWidget* under) {
  auto* column = new QWidget;
  auto* layout = new QVBoxLayout(column);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(top);
  layout->addWidget(table, 1);
  if (under) layout->addWidget(under);
  return column;
}

// The rows that have a selected cell in `view`.
std::set<int> selectedRows(const QTableView& view) {
  std::set<int> rows;
  for (const QModelIndex& i : view.selectionModel()->selectedIndexes()) rows.insert(i.row());
  return rows;
}

}  // namespace

PointsPanel::PointsPanel(Project* project, Planning* planning, QWidget* parent)
    : QWidget(parent),
      project_(project),
      planning_(planning),
      points_(new PathPointsModel(this)),
      knots_(new KnotTableModel(this)),
      pointsView_(numberTable(points_)),
      knotsView_(numberTable(knots_)),
      pointsCaption_(caption()),
      knotsCaption_(caption()),
      message_(new QLabel),
      splitter_(new QSplitter(Qt::Vertical)),
      insert_(new QPushButton(tr("Insert point"))),
      delete_(new QPushButton(tr("Delete"))) {
  // The points with their buttons and message line, and the knots, side by side.
  insert_->setToolTip(tr("A point halfway between the current point and the next (Insert)"));
  delete_->setToolTip(tr("Delete the selected points (Delete)"));
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #a0001e");
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(pointsCaption_, 1);
  buttons->addWidget(insert_);
  buttons->addWidget(delete_);
  auto* knotsTop = new QHBoxLayout;
  knotsTop->addWidget(knotsCaption_);
  splitter_->addWidget(tableColumn(buttons, pointsView_, message_));
  splitter_->addWidget(tableColumn(knotsTop, knotsView_, nullptr));
  splitter_->setChildrenCollapsible(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(splitter_);
  pointsView_->installEventFilter(this);
  knotsView_->installEventFilter(this);

  // Edits go to the project as one undoable step each; refusals stay on the message line.
  connect(points_, &PathPointsModel::edited, this, [this](const Scenario& s, const QString& text) {
    showMessage({});
    project_->edit(s, text);
  });
  connect(points_, &PathPointsModel::refused, this, &PointsPanel::showMessage);
  connect(insert_, &QPushButton::clicked, this, &PointsPanel::insertPoint);
  connect(delete_, &QPushButton::clicked, this, &PointsPanel::deleteSelectedPoints);
  connect(project_, &Project::scenarioChanged, this, &PointsPanel::showScenario);
  connect(planning_, &Planning::updated, this, &PointsPanel::showPlans);
  connect(pointsView_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) {
            if (!selecting_) emit pointSelected(current.isValid() ? current.row() : -1);
          });
  // A reset (points inserted or deleted) makes a new selection model's rows.
  connect(points_, &QAbstractItemModel::modelReset, this, [this] {
    if (!selecting_) emit pointSelected(-1);
  });
  showScenario();
  showPlans();
}

QString PointsPanel::message() const {
  return message_->text();
}

void PointsPanel::showMessage(const QString& text) {
  message_->setText(text);
}

void PointsPanel::showScenario() {
  const Scenario& s = project_->scenario();
  points_->setScenario(s);
  const bool points = points_->layout() == PathPointsModel::Layout::Points;
  insert_->setEnabled(points);
  delete_->setEnabled(points);
  const QString hint = tr("double-click a value to edit it; Ctrl+V pastes rows of x, y [cm]");
  switch (points_->layout()) {
    case PathPointsModel::Layout::Points:
      pointsCaption_->setText(tr("<b>Path points</b>: %1 of %2 points (%3)")
                                  .arg(s.path.type == PathSpec::Type::Freehand
                                           ? tr("a freehand stroke")
                                           : tr("a polyline"))
                                  .arg(s.path.points.size())
                                  .arg(hint));
      break;
    case PathPointsModel::Layout::Arc:
      pointsCaption_->setText(tr("<b>Path</b>: an arc (double-click a value to edit it)"));
      break;
    case PathPointsModel::Layout::None:
      pointsCaption_->setText(tr("<b>Path</b>: this kind of path has no points to edit here"));
      break;
  }
}

void PointsPanel::showPlans() {
  const auto plans = planning_->current();
  knots_->setPlans(plans);
  if (!plans) return knotsCaption_->setText(tr("<b>Knots</b>: not planned"));
  const QString method = methodName(plans->prepared.scenario.planner.method);
  const int count = static_cast<int>(plans->prepared.knots.time.size());
  knotsCaption_->setText(planning_->error().isEmpty()
                             ? tr("<b>Knots</b> of %1: %2 knots").arg(method).arg(count)
                             : tr("<b>Knots</b> of the last plan (%1, %2 knots): the current "
                                  "scenario is not planned")
                                   .arg(method)
                                   .arg(count));
}

void PointsPanel::copySelection(QTableView* view) {
  const QString text = selectionAsTsv(*view->model(), view->selectionModel()->selectedIndexes());
  if (!text.isEmpty()) QApplication::clipboard()->setText(text);
}

void PointsPanel::paste() {
  const QString text = QApplication::clipboard()->text();
  const std::set<int> rows = selectedRows(*pointsView_);
  const int all = points_->rowCount();
  if (rows.size() > 1) {
    // Several rows: exactly those (from the first to the last) are replaced.
    return points_->pastePoints(*rows.begin(), *rows.rbegin() - *rows.begin() + 1, text);
  }
  // One row: the pasted rows overwrite from it on (appending past the end); none: appended.
  const int first = rows.empty() ? all : *rows.begin();
  const int pasted = static_cast<int>(parsePastedRows(text).rows.size());
  points_->pastePoints(first, std::min(pasted, all - first), text);
}

void PointsPanel::deleteSelectedPoints() {
  const std::set<int> rows = selectedRows(*pointsView_);
  if (rows.empty()) return showMessage(tr("Select the points to delete"));
  if (static_cast<int>(rows.size()) != *rows.rbegin() - *rows.begin() + 1)
    return showMessage(tr("Select consecutive points to delete"));
  points_->removePoints(*rows.begin(), static_cast<int>(rows.size()));
}

void PointsPanel::insertPoint() {
  const QModelIndex current = pointsView_->currentIndex();
  points_->insertPoint(current.isValid() ? current.row() : points_->rowCount() - 2);
}

void PointsPanel::selectPoint(int index) {
  selecting_ = true;
  if (index < 0 || index >= points_->rowCount() ||
      points_->layout() != PathPointsModel::Layout::Points) {
    pointsView_->clearSelection();
  } else {
    pointsView_->setCurrentIndex(points_->index(index, PathPointsModel::X));
    pointsView_->selectRow(index);
  }
  selecting_ = false;
}

// The tables side by side in a wide dock, one above the other in a tall one.
void PointsPanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  splitter_->setOrientation(width() > 2 * height() ? Qt::Horizontal : Qt::Vertical);
}

// Ctrl+C in either table, Ctrl+V, Delete and Insert in the points: the tables' own, before the
// window's shortcuts (Edit ▸ Delete vertex) and the views' defaults (one cell's text).
bool PointsPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::ShortcutOverride && event->type() != QEvent::KeyPress)
    return QWidget::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  const bool inPoints = watched == pointsView_;
  const bool ours =
      key->matches(QKeySequence::Copy) ||
      (inPoints && (key->matches(QKeySequence::Paste) || key->matches(QKeySequence::Delete) ||
                    key->key() == Qt::Key_Insert));
  if (!ours) return QWidget::eventFilter(watched, event);
  if (event->type() == QEvent::ShortcutOverride) {
    event->accept();
    return true;
  }
  if (key->matches(QKeySequence::Copy))
    copySelection(static_cast<QTableView*>(watched));
  else if (key->matches(QKeySequence::Paste))
    paste();
  else if (key->matches(QKeySequence::Delete))
    deleteSelectedPoints();
  else
    insertPoint();
  return true;
}

}  // namespace trajlab
