#include "view3d/overlay_legend.h"

#include "shared/method_text.h"
#include "shared/palette.h"

namespace trajlab {

OverlayLegend::OverlayLegend(QWidget* parent) : QLabel(parent) {
  setWordWrap(true);
  setTextFormat(Qt::RichText);
  setContentsMargins(6, 2, 6, 2);
  hide();
}

void OverlayLegend::clear() {
  entries_.clear();
  QLabel::clear();
  hide();
}

void OverlayLegend::setMethods(Method current, const std::vector<Method>& ghosts) {
  entries_ = {{current, methodColor(current), false}};
  for (Method m : ghosts) entries_.push_back({m, methodColor(m), true});
  // A square in the method's colour, the name and what it draws.
  QStringList parts;
  for (const Entry& e : entries_) {
    parts << QString("<span style=\"color:%1\">%2</span>&nbsp;%3")
                 .arg(e.color.name(), "■",
                      (methodName(e.method) +
                       (e.ghost ? tr(" (ghost)") : tr(" (current; darker trace: simulated)")))
                          .toHtmlEscaped());
  }
  setText(parts.join("&nbsp;&nbsp;&nbsp; "));
  show();
}

}  // namespace trajlab
