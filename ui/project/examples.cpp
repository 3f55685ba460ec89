#include "project/examples.h"

#include <QDir>
#include <QFileInfo>

#include "common/resource_dir.h"

namespace trajlab {

QString examplesDir() {
  return QString::fromStdString(resourceDir() + "/scenarios");
}

bool isInExamples(const QString& path) {
  const QFileInfo info(path);
  // A folder itself; a file (or a file name not written yet) by the folder it is in.
  const QString dir = info.isDir() ? info.absoluteFilePath() : info.absolutePath();
  const QString canonical = QDir(dir).canonicalPath();
  return !canonical.isEmpty() && canonical == QDir(examplesDir()).canonicalPath();
}

}  // namespace trajlab
