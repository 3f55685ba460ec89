#pragma once
// Exports of a view as an image file: PNG (twice the logical pixels, for high-DPI), PDF or SVG
// (vector), chosen by the file's extension. Drawn into memory, then written atomically by core's
// writeFileAtomically (common/file_io.h): a failure throws Error naming the file and why ("cannot
// write FILE: No space left on device") and leaves any existing file as it was.

#include <QSize>
#include <QString>
#include <functional>

class QCustomPlot;
class QImage;
class QPaintDevice;

namespace trajlab {

// `paint` draws the view onto the device in logical pixels of `size`; `vector` is true for PDF/SVG.
void exportImage(const QString& file, QSize size,
                 const std::function<void(QPaintDevice& device, bool vector)>& paint);

// A QCustomPlot drawn at `size` (logical pixels) into `file` as exportImage writes it: vector
// graphics in PDF and SVG.
void exportPlot(const QString& file, QCustomPlot& plot, QSize size);

// `image` as it is (its pixels, no scaling) into `file` as a PNG, written as exportImage writes.
void writePngImage(const QString& file, const QImage& image);

inline const char* kImageFilter = "PNG image (*.png);;PDF document (*.pdf);;SVG drawing (*.svg)";

}  // namespace trajlab
