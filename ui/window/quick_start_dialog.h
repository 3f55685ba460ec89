#pragma once
// Help ▸ Quick start as a dialog that fits the screen it opens on: the page scrolls, the Close
// button stays on screen (a message box grew to the page's 1171 px and put it off every screen).

#include <QDialog>

class QPushButton;
class QTextBrowser;

namespace trajlab {

class QuickStartDialog : public QDialog {
  Q_OBJECT
 public:
  explicit QuickStartDialog(QWidget* parent = nullptr);

  QTextBrowser* page() const { return page_; }
  QPushButton* closeButton() const { return close_; }

 private:
  QTextBrowser* page_;
  QPushButton* close_;
};

}  // namespace trajlab
