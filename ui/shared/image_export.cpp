#include "shared/image_export.h"

#include <qcustomplot.h>

#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>

#include "common/error.h"

namespace trajlab {

void exportImage(const QString& file, QSize size,
                 const std::function<void(QPaintDevice& device, bool vector)>& paint) {
  const QString ext = QFileInfo(file).suffix().toLower();
  auto fail = [&](const QString& why) {
    throw Error(QString("%1: %2").arg(file, why).toStdString());
  };
  if (ext != "png" && ext != "pdf" && ext != "svg")
    fail(QString("unknown image format '.%1' (use .png, .pdf or .svg)").arg(ext));

  QSaveFile out(file);
  if (!out.open(QIODevice::WriteOnly)) fail(out.errorString());
  if (ext == "png") {
    QImage image(size * 2, QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(2);
    image.fill(Qt::white);
    paint(image, false);
    if (!image.save(&out, "PNG")) fail("could not encode the PNG image");
  } else if (ext == "pdf") {
    QPdfWriter pdf(&out);
    pdf.setResolution(72);  // one logical pixel = one point
    pdf.setPageSize(QPageSize(QSizeF(size), QPageSize::Point));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    paint(pdf, true);
  } else {
    QSvgGenerator svg;
    svg.setOutputDevice(&out);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(QFileInfo(file).completeBaseName());
    paint(svg, true);
  }
  if (!out.commit()) fail(out.errorString());
}

void exportPlot(const QString& file, QCustomPlot& plot, QSize size) {
  exportImage(file, size, [&plot, size](QPaintDevice& device, bool vector) {
    QCPPainter painter(&device);
    if (vector) painter.setMode(QCPPainter::pmVectorized);
    // toPainter lays the plot out for the size and back, changing nothing shown.
    plot.toPainter(&painter, size.width(), size.height());
  });
}

}  // namespace trajlab
