#pragma once
// The `transform` attribute of SVG: a list of translate, scale, rotate, skewX, skewY and matrix,
// applied right to left (the last to the point first), as one affine map.

#include <string_view>

#include "import/affine.h"

namespace trajlab {

// Throws Error "unknown transform \"foo\" at character 1", "rotate takes 1 or 3 numbers, not 2",
// or a bad number (see SvgNumbers).
Affine parseTransform(std::string_view text);

}  // namespace trajlab
