#include "shared/image_export.h"

#include <qcustomplot.h>

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>

#include "common/error.h"
#include "common/file_io.h"

namespace trajlab {

namespace {

// The bytes drawn into memory, written to `file` atomically (and through a FIFO or a device).
void writeBytes(const QString& file, const QByteArray& bytes) {
  writeFileAtomically(QFile::encodeName(file).toStdString(), bytes.toStdString());
}

// `image` encoded as a PNG. Throws WriteError when Qt cannot encode it.
QByteArray pngOf(const QString& file, const QImage& image) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG"))
    throw WriteError("cannot write " + QFile::encodeName(file).toStdString() +
                     ": could not encode the PNG image");
  return bytes;
}

}  // namespace

void exportImage(const QString& file, QSize size,
                 const std::function<void(QPaintDevice& device, bool vector)>& paint) {
  const QString ext = QFileInfo(file).suffix().toLower();
  if (ext != "png" && ext != "pdf" && ext != "svg")
    throw Error(QString("%1: unknown image format '.%2' (use .png, .pdf or .svg)")
                    .arg(file, ext)
                    .toStdString());

  // Drawn into memory: the painter's devices report no write errors, so a file is written only
  // by writeBytes, which does.
  if (ext == "png") {
    QImage image(size * 2, QImage::Format_ARGB32_Premultiplied);
    image.setDevicePixelRatio(2);
    image.fill(Qt::white);
    paint(image, false);
    writeBytes(file, pngOf(file, image));
    return;
  }
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (ext == "pdf") {
    QPdfWriter pdf(&buffer);
    pdf.setResolution(72);  // one logical pixel = one point
    pdf.setPageSize(QPageSize(QSizeF(size), QPageSize::Point));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    paint(pdf, true);  // the document is complete when the painter ends
  } else {
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(QFileInfo(file).completeBaseName());
    paint(svg, true);
  }
  writeBytes(file, bytes);
}

void exportPlot(const QString& file, QCustomPlot& plot, QSize size) {
  exportImage(file, size, [&plot, size](QPaintDevice& device, bool vector) {
    QCPPainter painter(&device);
    if (vector) painter.setMode(QCPPainter::pmVectorized);
    // toPainter lays the plot out for the size and back, changing nothing shown.
    plot.toPainter(&painter, size.width(), size.height());
  });
}

void writePngImage(const QString& file, const QImage& image) {
  writeBytes(file, pngOf(file, image));
}

}  // namespace trajlab
