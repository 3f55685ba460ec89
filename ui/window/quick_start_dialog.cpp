#include "window/quick_start_dialog.h"

#include <QDialogButtonBox>
#include <QGuiApplication>
#include <QPushButton>
#include <QScreen>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "window/quick_start.h"

namespace trajlab {

QuickStartDialog::QuickStartDialog(QWidget* parent)
    : QDialog(parent), page_(new QTextBrowser(this)), close_(nullptr) {
  setWindowTitle(tr("TrajLab quick start"));
  page_->setHtml(quickStartHtml());
  page_->setOpenExternalLinks(false);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  close_ = buttons->button(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(page_, 1);
  layout->addWidget(buttons);

  // The page's natural size, at most 85 % of the screen the dialog opens on (the rest scrolls).
  const QScreen* screen = parent ? parent->screen() : QGuiApplication::primaryScreen();
  const QSize room = screen->availableGeometry().size() * 0.85;
  page_->document()->setTextWidth(std::min(760, room.width() - 40));
  const QSize page(static_cast<int>(page_->document()->idealWidth()) + 40,
                   static_cast<int>(page_->document()->size().height()) + 80);
  resize(page.boundedTo(room));
}

}  // namespace trajlab
