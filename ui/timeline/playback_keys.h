#pragma once
// Space, Home, End, PageUp and PageDown are the timeline's keys whenever no text is being edited:
// a spin box or line edit that merely has the focus (its value committed with Enter, or never
// typed in) and any other widget (slider, combo box, table) let the window's shortcut have the
// key. Only a field whose text the user is changing keeps it.

#include <QObject>

namespace trajlab {

class PlaybackKeys : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override;
  static bool isPlaybackKey(int key);
};

}  // namespace trajlab
