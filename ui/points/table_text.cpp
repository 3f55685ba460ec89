#include "points/table_text.h"

#include <QAbstractItemModel>
#include <algorithm>
#include <cmath>
#include <set>

namespace trajlab {

QString shownNumber(double value) {
  return QString::number(value, 'g', 6);
}

QString copiedNumber(double value) {
  return QString::number(value, 'g', 10);
}

std::optional<double> cellValue(const QString& text) {
  bool ok = false;
  const double value = text.trimmed().toDouble(&ok);  // always the C locale: a decimal point
  if (!ok || !std::isfinite(value)) return std::nullopt;
  return value;
}

QString selectionAsTsv(const QAbstractItemModel& model, const QModelIndexList& selected) {
  std::set<int> rows, columns;
  for (const QModelIndex& i : selected) {
    rows.insert(i.row());
    columns.insert(i.column());
  }
  if (rows.empty()) return {};
  // The header, then each row's selected cells in the copied columns.
  QStringList header;
  for (int c : columns) header << model.headerData(c, Qt::Horizontal).toString();
  QStringList lines{header.join('\t')};
  for (int r : rows) {
    QStringList fields;
    for (int c : columns) {
      const QModelIndex i = model.index(r, c);
      fields << (selected.contains(i) ? i.data(Qt::EditRole).toString() : QString());
    }
    lines << fields.join('\t');
  }
  return lines.join('\n') + '\n';
}

PastedRows parsePastedRows(const QString& text) {
  const QStringList lines = text.split('\n');
  const QChar separator = text.contains('\t') ? QChar('\t') : QChar(',');
  PastedRows pasted;
  bool first = true;
  for (int l = 0; l < lines.size(); ++l) {
    const QString line = lines[l].trimmed();  // also a Windows "\r"
    if (line.isEmpty()) continue;
    QStringList fields = line.split(separator);
    for (QString& f : fields) f = f.trimmed();
    const bool header = first && !cellValue(fields.front());
    first = false;
    if (header) continue;
    pasted.rows.push_back(fields);
    pasted.lines.push_back(l + 1);
  }
  return pasted;
}

}  // namespace trajlab
