#include "window/window_geometry.h"

#include <QGuiApplication>
#include <QScreen>
#include <QStyle>
#include <QWidget>
#include <QWindow>
#include <algorithm>

namespace trajlab {

QRect fitIntoScreen(const QRect& frame, const QRect& available, int titleHeight) {
  const QRect room = available.adjusted(0, titleHeight, 0, 0);
  const QSize size = frame.size().boundedTo(room.size());
  const int x = std::clamp(frame.x(), room.left(), room.left() + room.width() - size.width());
  const int y = std::clamp(frame.y(), room.top(), room.top() + room.height() - size.height());
  return {QPoint(x, y), size};
}

void restoreGeometryOnScreen(QWidget& window, const QByteArray& saved) {
  if (!saved.isEmpty()) window.restoreGeometry(saved);
  const Qt::WindowStates state = window.windowState();
  const bool enlarged = state & (Qt::WindowMaximized | Qt::WindowFullScreen);
  const QRect normal = enlarged ? window.normalGeometry() : window.geometry();
  QScreen* screen = QGuiApplication::screenAt(normal.center());
  if (!screen) screen = QGuiApplication::primaryScreen();
  if (!screen) return;
  // Before the window is shown its frame is unknown: a title bar's height is kept free above it.
  const int title = window.isVisible() ? window.geometry().top() - window.frameGeometry().top()
                                       : window.style()->pixelMetric(QStyle::PM_TitleBarHeight);
  const QRect fitted = fitIntoScreen(normal, screen->availableGeometry(), title);
  // The normal geometry set as a normal window's, then the state again (which keeps it as the
  // geometry to return to). restoreGeometry made the native window already: it is told too, else
  // it returns from maximised to the saved size (as a huge normal window).
  if (enlarged) window.setWindowState(state & ~(Qt::WindowMaximized | Qt::WindowFullScreen));
  window.setGeometry(fitted);
  if (QWindow* native = window.windowHandle(); native && !window.isVisible())
    native->setGeometry(fitted);
  if (enlarged) window.setWindowState(state);
}

}  // namespace trajlab
