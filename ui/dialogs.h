#pragma once
// Every modal question the main window asks, behind one interface so that tests can answer them
// (and record error messages) without a person at the screen.

#include <QString>

class QWidget;

namespace trajlab {

class Dialogs {
 public:
  enum class SaveChoice { Save, Discard, Cancel };

  virtual ~Dialogs() = default;
  virtual void error(QWidget* parent, const QString& title, const QString& text);
  // "Save changes to NAME?" before the project is replaced or the window closes.
  virtual SaveChoice askSaveChanges(QWidget* parent, const QString& name);
  // File choosers; an empty string means cancelled.
  virtual QString openFileName(QWidget* parent, const QString& title, const QString& dir,
                               const QString& filter);
  virtual QString saveFileName(QWidget* parent, const QString& title, const QString& suggestion,
                               const QString& filter);
};

}  // namespace trajlab
