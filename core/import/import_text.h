#pragma once
// What every drawing reader shares: a number read from the file's text (finite, or refused with
// where, the text and the rule) and a file point turned into metres within the coordinate bound
// (the bound on how many pieces a file may hold: import/piece_budget.h).

#include <string>
#include <string_view>

#include "common/vec2.h"

namespace trajlab {

// Where a reader is, as its messages begin: "part.ngc:12".
std::string fileLine(const std::string& file, std::size_t line);

// The number `text` spells (all of it), for `name` at `where`. Throws Error "WHERE: NAME = TEXT
// must be a finite number" for NaN, infinities, numbers beyond a double's range (1e400) and text
// that is not a number.
double finiteNumber(std::string_view text, const std::string& where, const std::string& name);

// origin + scale ⊙ p [m] (each axis its own metres per file unit); throws Error "WHERE: NAME = (x,
// y) in the file is (X, Y) m, beyond the ±1000 m TrajLab takes" beyond limits::kMaxCoordinate.
Vec2 fileToMetres(const Vec2& p, const Vec2& scale, const Vec2& origin, const std::string& where,
                  const std::string& name);

}  // namespace trajlab
