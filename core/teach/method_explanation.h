#pragma once
// A plain-words explanation of every planning method (issue 11, "Teach"): its pieces, boundary
// conditions, continuity, look-ahead, the corrected equations and the paper's misprints that
// concern it, as /work/shared/notes/paper-notes.md gives them. Shown by `trajlab-cli explain`
// (as plain Unicode) and the window's Explain dock (typeset). Every text is in the markup of
// teach/math_markup.h: an equation's text is a formula, the rest prose with formulas in $…$.

#include <string>
#include <vector>

#include "plan/method_id.h"

namespace trajlab {

// One equation a method uses, in its corrected form.
struct Equation {
  std::string name;  // prose: "Start block [quartic, cubic], $a_0 = 0$"
  std::string text;  // a formula: lines ('\n') of cells aligned at '&' (parseEquation)
};

// What a method does, in plain words.
struct MethodExplanation {
  std::string summary;                // one sentence; extensions say they are not in the paper
  std::vector<std::string> segments;  // the degree of each segment kind and where it sits
  std::string boundaryConditions;     // what fixes the pieces: positions, velocities, accelerations
  std::string continuity;             // what is continuous where: C0/C1/C2, velocity jumps
  int lookaheadKnots = 0;             // OnlinePlanner<double>::lookahead() for the method
  std::string lookaheadWhy;           // starts with the number: "1 knot beyond …: why"
  std::vector<Equation> equations;    // the corrected equations the method uses
  std::vector<std::string> misprints;  // the paper's misprints that concern it; empty if none
  std::string paperFinding;            // what the paper's Table 2 shows for it
};

// The explanation of `method` (every method of allMethods() has one). The look-ahead is the
// planner's own, for the method's default settings.
const MethodExplanation& explain(Method method);

}  // namespace trajlab
