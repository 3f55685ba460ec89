#pragma once
// The window's geometry as the last session left it (QWidget::saveGeometry), restored inside the
// screen it opens on: a window closed maximised opens maximised, and its normal size and place (or
// a default size larger than the screen, at the first start) are fitted into the screen's
// available geometry, so that the status bar and the timeline are never below the screen.

#include <QByteArray>
#include <QRect>

class QWidget;

namespace trajlab {

// `frame` (a window's geometry without its frame, `titleHeight` of frame above it) moved and, when
// larger, shrunk into `available`.
QRect fitIntoScreen(const QRect& frame, const QRect& available, int titleHeight);

// Restores `saved` (empty: keeps the window's own geometry) on the top-level `window`, then fits
// its normal geometry into the available geometry of the screen its centre is on (else the
// primary screen); a maximised or full-screen state stays so.
void restoreGeometryOnScreen(QWidget& window, const QByteArray& saved);

}  // namespace trajlab
