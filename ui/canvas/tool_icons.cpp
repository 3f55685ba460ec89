#include "canvas/tool_icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <array>

namespace trajlab {

QIcon toolIcon(ToolIcon which) {
  // Drawn on a 32-unit square, rendered at 64 px so that it stays sharp when scaled.
  QPixmap pixmap(64, 64);
  pixmap.fill(Qt::transparent);
  QPainter p(&pixmap);
  p.setRenderHint(QPainter::Antialiasing);
  p.scale(2, 2);
  const QColor ink(40, 50, 70), accent(0, 110, 220);
  p.setPen(QPen(ink, 2.4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  auto dot = [&](QPointF c) {
    p.save();
    p.setPen(QPen(ink, 1.5));
    p.setBrush(accent);
    p.drawEllipse(c, 3.2, 3.2);
    p.restore();
  };
  switch (which) {
    case ToolIcon::Select: {
      QPainterPath arrow;
      arrow.moveTo(8, 4);
      arrow.lineTo(8, 26);
      arrow.lineTo(13.5, 20.5);
      arrow.lineTo(18, 29);
      arrow.lineTo(21.5, 27);
      arrow.lineTo(17, 19);
      arrow.lineTo(24.5, 19);
      arrow.closeSubpath();
      p.setBrush(Qt::white);
      p.setPen(QPen(ink, 1.8, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
      p.drawPath(arrow);
      break;
    }
    case ToolIcon::Line:
      p.drawLine(QPointF(6, 26), QPointF(26, 6));
      dot({6, 26});
      dot({26, 6});
      break;
    case ToolIcon::Polyline:
      p.drawPolyline(QPolygonF({QPointF(4, 26), QPointF(12, 8), QPointF(20, 22), QPointF(28, 6)}));
      for (QPointF c : {QPointF(4, 26), QPointF(12, 8), QPointF(20, 22), QPointF(28, 6)}) dot(c);
      break;
    case ToolIcon::Arc:
      p.drawArc(QRectF(6, 6, 28, 28), 90 * 16, 90 * 16);
      p.setPen(QPen(ink, 1.2, Qt::DashLine));
      p.drawLine(QPointF(20, 20), QPointF(6, 20));
      p.drawLine(QPointF(20, 20), QPointF(20, 6));
      dot({20, 20});
      dot({6, 20});
      dot({20, 6});
      break;
    case ToolIcon::Freehand: {
      QPainterPath stroke;
      stroke.moveTo(4, 22);
      stroke.cubicTo(8, 4, 14, 30, 18, 14);
      stroke.cubicTo(21, 4, 26, 12, 28, 8);
      p.drawPath(stroke);
      break;
    }
    case ToolIcon::Snap:
      p.setPen(QPen(ink, 1.2));
      for (int k = 6; k <= 26; k += 10) {
        p.drawLine(QPointF(k, 3), QPointF(k, 29));
        p.drawLine(QPointF(3, k), QPointF(29, k));
      }
      dot({16, 16});
      break;
    case ToolIcon::Fit:
      p.setPen(QPen(ink, 2.2, Qt::SolidLine, Qt::RoundCap));
      for (auto [x, y, dx, dy] :
           {std::array<double, 4>{4, 4, 1, 1}, {28, 4, -1, 1}, {4, 28, 1, -1}, {28, 28, -1, -1}}) {
        p.drawLine(QPointF(x, y), QPointF(x + 7 * dx, y));
        p.drawLine(QPointF(x, y), QPointF(x, y + 7 * dy));
      }
      p.setPen(QPen(accent, 2));
      p.drawEllipse(QPointF(16, 16), 7, 7);
      break;
  }
  return QIcon(pixmap);
}

}  // namespace trajlab
