#include "window/dialogs.h"

#include <cstdio>

#include <QDateTime>
#include <QFileDialog>
#include <QLocale>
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

Dialogs::RecoveryChoice Dialogs::askRestore(QWidget* parent, const QString& what,
                                            const QDateTime& savedAt) {
  QMessageBox box(
      QMessageBox::Question, QObject::tr("Restore unsaved work"),
      QObject::tr("TrajLab did not exit cleanly. Its unsaved work on %1, as it was at %2, "
                  "was kept.\n\nRestore it into this window (as unsaved changes), discard it, "
                  "or keep it for the next start?")
          .arg(what, QLocale().toString(savedAt.toLocalTime(), QLocale::ShortFormat)),
      QMessageBox::NoButton, parent);
  QPushButton* restore = box.addButton(QObject::tr("Restore"), QMessageBox::AcceptRole);
  QPushButton* discard = box.addButton(QObject::tr("Discard"), QMessageBox::DestructiveRole);
  QPushButton* later = box.addButton(QObject::tr("Later"), QMessageBox::RejectRole);
  restore->setToolTip(QObject::tr("Open the kept work in this window"));
  discard->setToolTip(QObject::tr("Delete the kept work"));
  later->setToolTip(QObject::tr("Keep it and ask again at the next start"));
  box.setDefaultButton(restore);
  box.setEscapeButton(later);
  box.exec();
  if (box.clickedButton() == restore) return RecoveryChoice::Restore;
  if (box.clickedButton() == discard) return RecoveryChoice::Discard;
  return RecoveryChoice::Later;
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
