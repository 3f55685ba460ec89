#include "compare/paper_table.h"
#include "shared/method_text.h"

#include <QHeaderView>

#include "metrics/paper_table2.h"
#include "plan/method_info.h"

namespace trajlab {

PaperTable::PaperTable(QWidget* parent) : QTableWidget(parent) {
  setColumnCount(9);
  setHorizontalHeaderLabels({tr("method"), tr("path err\nmax [°]"), tr("Cartesian\nmax [cm]"),
                             tr("path err\nmean [°]"), tr("Cartesian\nmean [cm]"),
                             tr("max |θ̇|\n[°/s]"), tr("mean |θ̇|\n[°/s]"), tr("max |θ̈|\n[°/s²]"),
                             tr("mean |θ̈|\n[°/s²]")});
  verticalHeader()->hide();
  verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionMode(QAbstractItemView::NoSelection);
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  setAlternatingRowColors(true);
  setToolTip(tr("The paper's Table 2 as printed (joint θ2, the Fig. 6 example); δ(t): impulses"));
  for (const MethodInfo& info : allMethods()) {
    const std::optional<PaperRow> row = paperTable2(info.method);
    if (!row) continue;
    const int r = rowCount();
    insertRow(r);
    setItem(r, 0, new QTableWidgetItem(methodName(info.method)));
    const double values[] = {row->maxPathErrorDeg, row->maxPathErrorCm, row->meanPathErrorDeg,
                             row->meanPathErrorCm, row->maxVelDegS,     row->meanVelDegS};
    const auto cell = [&](int column, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      setItem(r, column, item);
    };
    for (int c = 0; c < 6; ++c) cell(c + 1, QString::number(values[c], 'f', c < 4 ? 3 : 1));
    const auto optional = [](const std::optional<double>& v) {
      return v ? QString::number(*v, 'f', 1) : QStringLiteral("δ(t)");
    };
    cell(7, optional(row->maxAccDegS2));
    cell(8, optional(row->meanAccDegS2));
  }
}

}  // namespace trajlab
