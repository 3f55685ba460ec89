#include "window/dialogs.h"

#include <cstdio>

#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>

namespace trajlab {

void Dialogs::error(QWidget* parent, const QString& title, const QString& text) {
  QMessageBox box(QMessageBox::Critical, title, text, QMessageBox::Ok, parent);
  box.setTextInteractionFlags(Qt::TextSelectableByMouse);
  box.exec();
}

Dialogs::SaveChoice Dialogs::askSaveChanges(QWidget* parent, const QString& name) {
  const auto answer = QMessageBox::warning(
      parent, QObject::tr("Unsaved changes"),
      QObject::tr("The project \"%1\" has unsaved changes.\nSave them first?").arg(name),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Save) return SaveChoice::Save;
  if (answer == QMessageBox::Discard) return SaveChoice::Discard;
  return SaveChoice::Cancel;
}

Dialogs::TourLeaveChoice Dialogs::askLeaveTour(QWidget* parent) {
  QMessageBox box(QMessageBox::Question, QObject::tr("Leave the guided tour"),
                  QObject::tr("Return to the scenario you had before the tour?\nThe tour's steps "
                              "stay in the undo history."),
                  QMessageBox::Cancel, parent);
  QPushButton* restore =
      box.addButton(QObject::tr("Return to my scenario"), QMessageBox::AcceptRole);
  QPushButton* keep = box.addButton(QObject::tr("Keep the tour's"), QMessageBox::DestructiveRole);
  box.setDefaultButton(restore);
  box.exec();
  if (box.clickedButton() == restore) return TourLeaveChoice::Restore;
  if (box.clickedButton() == keep) return TourLeaveChoice::Keep;
  return TourLeaveChoice::Cancel;
}

QString Dialogs::openFileName(QWidget* parent, const QString& title, const QString& dir,
                              const QString& filter) {
  return QFileDialog::getOpenFileName(parent, title, dir, filter);
}

QString Dialogs::saveFileName(QWidget* parent, const QString& title, const QString& suggestion,
                              const QString& filter) {
  return QFileDialog::getSaveFileName(parent, title, suggestion, filter);
}

void UnattendedDialogs::error(QWidget*, const QString& title, const QString& text) {
  std::fprintf(stderr, "trajlab: %s: %s\n", qPrintable(title), qPrintable(text));
}

}  // namespace trajlab
