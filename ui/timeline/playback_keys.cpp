#include "timeline/playback_keys.h"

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

bool PlaybackKeys::isPlaybackKey(int key) {
  return key == Qt::Key_Space || key == Qt::Key_Home || key == Qt::Key_End ||
         key == Qt::Key_PageUp || key == Qt::Key_PageDown;
}

bool PlaybackKeys::eventFilter(QObject* watched, QEvent* event) {
  // A widget that accepts ShortcutOverride takes the key from the shortcut; stopping the event
  // here (unaccepted) hands the key to the window's playback action.
  if (event->type() != QEvent::ShortcutOverride || !watched->isWidgetType()) return false;
  const auto* key = static_cast<QKeyEvent*>(event);
  if (key->modifiers() != Qt::NoModifier || !isPlaybackKey(key->key())) return false;
  return !isEditingText(watched);
}

}  // namespace trajlab
