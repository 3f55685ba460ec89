#pragma once
// The 3D view's legend, a line above the view: which method each arm and trace is, in its colour
// (the method descriptor's, methodInfo(m).color): the current method's solid arm and trace, and a
// translucent ghost arm per overlay method. Wraps when the dock is narrow.

#include <QColor>
#include <QLabel>
#include <QString>
#include <vector>

#include "plan/method.h"

namespace trajlab {

class OverlayLegend : public QLabel {
  Q_OBJECT
 public:
  struct Entry {
    Method method;
    QColor color;
    bool ghost;  // an overlay's ghost arm, else the current method's arm
  };

  explicit OverlayLegend(QWidget* parent = nullptr);

  // The current method and the overlay methods shown (ghosts), in this order; hidden when empty.
  void setMethods(Method current, const std::vector<Method>& ghosts);
  void clear();
  // What it lists, for tests.
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace trajlab
