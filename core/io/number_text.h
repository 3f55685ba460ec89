#pragma once
// Doubles as text for files: the shortest form that reads back to the same bits.

#include <string>

namespace trajlab {

std::string exactNumber(double value);

}  // namespace trajlab
