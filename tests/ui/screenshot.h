#pragma once
// Screenshots for a person to look at: the UI tests grab widgets as a user would see them and write
// them to $TRAJLAB_SCREENSHOT_DIR when it is set (nothing is written otherwise).

#include <gtest/gtest.h>
#include <QImage>
#include <QString>
#include <QTest>
#include <QWidget>

namespace trajlab {

// Grabs `widget` once its layouts have settled; the image must not be empty, and when
// $TRAJLAB_SCREENSHOT_DIR is set it is saved there as `fileName` (a PNG name).
inline void saveScreenshot(QWidget* widget, const QString& fileName) {
  QTest::qWait(50);  // the layouts settle (not a condition: nothing is asserted on time)
  const QImage image = widget->grab().toImage();
  EXPECT_FALSE(image.isNull()) << fileName.toStdString();
  const QString dir = qEnvironmentVariable("TRAJLAB_SCREENSHOT_DIR");
  if (!dir.isEmpty()) {
    EXPECT_TRUE(image.save(dir + "/" + fileName)) << fileName.toStdString();
  }
}

}  // namespace trajlab
