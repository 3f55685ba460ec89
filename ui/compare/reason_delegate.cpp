#include "compare/reason_delegate.h"

#include <QApplication>
#include <QPainter>
#include <QTableView>

namespace trajlab {

ReasonDelegate::ReasonDelegate(QTableView* view, int reasonRole, int first, int last)
    : QStyledItemDelegate(view), view_(view), reasonRole_(reasonRole), first_(first), last_(last) {}

bool ReasonDelegate::inReason(const QModelIndex& index) const {
  return index.column() >= first_ && index.column() <= last_ &&
         !index.data(reasonRole_).toString().isEmpty();
}

void ReasonDelegate::initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const {
  QStyledItemDelegate::initStyleOption(option, index);
  if (inReason(index)) option->text.clear();
}

void ReasonDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option,
                           const QModelIndex& index) const {
  QStyledItemDelegate::paint(painter, option, index);  // the background, selection, focus
  if (!inReason(index)) return;

  // The whole range on the screen, and the part of the text that falls on this cell.
  QRect span;
  for (int c = first_; c <= last_; ++c) span |= view_->visualRect(index.siblingAtColumn(c));
  QStyleOptionViewItem cell = option;
  initStyleOption(&cell, index);
  const QStyle* style = cell.widget ? cell.widget->style() : QApplication::style();
  const int margin = style->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, cell.widget) + 1;
  const QRect text = span.adjusted(margin, 0, -margin, 0);
  const QString reason = index.data(reasonRole_).toString();
  const bool selected = cell.state & QStyle::State_Selected;
  const QVariant foreground = index.siblingAtColumn(first_).data(Qt::ForegroundRole);
  painter->save();
  painter->setClipRect(option.rect);
  painter->setFont(cell.font);
  painter->setPen(selected || !foreground.isValid()
                      ? cell.palette.color(selected ? QPalette::HighlightedText : QPalette::Text)
                      : foreground.value<QBrush>().color());
  painter->drawText(text, Qt::AlignLeft | Qt::AlignVCenter,
                    cell.fontMetrics.elidedText(reason, Qt::ElideRight, text.width()));
  painter->restore();
}

}  // namespace trajlab
