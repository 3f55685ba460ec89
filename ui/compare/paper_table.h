#pragma once
// The paper's own Table 2 (joint θ2, the Fig. 6 example), as printed, to read beside TrajLab's.

#include <QTableWidget>

namespace trajlab {

class PaperTable : public QTableWidget {
  Q_OBJECT
 public:
  explicit PaperTable(QWidget* parent = nullptr);
};

}  // namespace trajlab
