#pragma once
// The window's keys whenever no text is being edited: the timeline's Space, Home, End, PageUp and
// PageDown, and Undo / Redo (the platform's keys, and Ctrl+Y and Ctrl+Shift+Z on every platform) of
// the project. A spin box or
// line edit that merely has the focus (its value committed with Enter, or never typed in) and any
// other widget (slider, combo box, table) let the window's shortcut have the key; only a field
// whose text the user is changing keeps it (its own text undo included).

#include <QKeySequence>
#include <QList>
#include <QObject>

class QKeyEvent;

namespace trajlab {

class WindowKeys : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override;
  // Whether the key press is one of the window's keys above.
  static bool isWindowKey(const QKeyEvent& key);
  // Redo's keys: Ctrl+Y and Ctrl+Shift+Z, then the platform's others, each once (a key listed twice
  // is an ambiguous shortcut, which Qt ignores).
  static QList<QKeySequence> redoKeys();
};

}  // namespace trajlab
