#pragma once
// Help ▸ Quick start: the tools, the keys and what the plots and Table 2 show, on one page.

#include <QString>

namespace trajlab {

QString quickStartHtml();

}  // namespace trajlab
