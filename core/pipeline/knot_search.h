#pragma once
// What the deviation knot search (knots.mode = "deviation") found: the segment count it chose and
// the path errors it measured there and one below. Plain values; pipeline/knots_for_accuracy.h
// computes them.

#include <optional>

#include "knots/knot_spec.h"
#include "plan/method_id.h"

namespace trajlab {

struct KnotSearch {
  KnotSpec spec;                     // the deviation spec searched for (tolerance, s, error kind)
  Method method{};                   // the scenario's own method, whose error was measured
  int n = 0;                         // the segment count chosen
  double errorAtN = 0;               // the error kind's maximum Cartesian path error at n [m]
  std::optional<double> errorBelow;  // the same at n − 1 [m]; none when n is smallestN
  int smallestN = 1;                 // the fewest segments the method takes
  int scannedTo = 0;  // every n from smallestN to scannedTo was planned (the most such)
  int plans = 0;      // segment counts planned in all
  double work = 0;    // servo samples and knots planned in all

  // Whether n is the smallest n ≥ smallestN that meets the tolerance: every smaller n was planned
  // and fails. Otherwise n meets it and n − 1 does not, and an n from scannedTo + 1 to n − 2 may
  // meet it too.
  bool smallest() const { return n - 1 <= scannedTo; }
};

}  // namespace trajlab
