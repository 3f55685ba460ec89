#include "window/window_keys.h"

#include <QAbstractSpinBox>
#include <QKeyEvent>
#include <QLineEdit>

namespace trajlab {

namespace {

// The line edit whose text the user is changing, if `w` is (or holds) one.
bool isEditingText(QObject* w) {
  const QLineEdit* edit = qobject_cast<QLineEdit*>(w);
  if (!edit)
    if (auto* spin = qobject_cast<QAbstractSpinBox*>(w)) edit = spin->findChild<QLineEdit*>();
  return edit && edit->isModified();
}

}  // namespace

QList<QKeySequence> WindowKeys::redoKeys() {
  QList<QKeySequence> keys = {QKeySequence(Qt::CTRL | Qt::Key_Y),
                              QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)};
  for (const QKeySequence& k : QKeySequence::keyBindings(QKeySequence::Redo))
    if (!keys.contains(k)) keys << k;
  return keys;
}

bool WindowKeys::isWindowKey(const QKeyEvent& key) {
  const auto modifiers = key.modifiers() & ~Qt::KeypadModifier;
  if (key.matches(QKeySequence::Undo) ||
      redoKeys().contains(QKeySequence(QKeyCombination(modifiers, Qt::Key(key.key())))))
    return true;
  return modifiers == Qt::NoModifier &&
         (key.key() == Qt::Key_Space || key.key() == Qt::Key_Home || key.key() == Qt::Key_End ||
          key.key() == Qt::Key_PageUp || key.key() == Qt::Key_PageDown);
}

bool WindowKeys::eventFilter(QObject* watched, QEvent* event) {
  // A widget that accepts ShortcutOverride takes the key from the shortcut; stopping the event
  // here (unaccepted) hands the key to the window's action.
  if (event->type() != QEvent::ShortcutOverride || !watched->isWidgetType()) return false;
  return isWindowKey(*static_cast<QKeyEvent*>(event)) && !isEditingText(watched);
}

}  // namespace trajlab
