#pragma once
// A guided tour of the paper's example (issue 11, "Teach"), for a teacher to step through in class:
// linear interpolation and its impulses, the cubic block, overlapping, the mixed methods and what
// s does. Each step is plain data: what to say, which settings to put on the scenario (as a user
// would set them) and which view shows it best. The window's Tour dock steps through them.

#include <string>
#include <vector>

#include "plan/method_id.h"

namespace trajlab {

struct Scenario;

// The view a step is best seen in; the window raises it.
enum class TourView {
  Plots,    // θ, θ̇, θ̈ and path error against time
  Explain,  // the method in plain words
  Table,    // Table 2, every method
  Ranking,  // one Table 2 column as bars
  Sweep,    // a key swept over the methods
};

// One step of the tour.
struct TourStep {
  std::string title;  // a few words: "Linear interpolation: impulses at every knot"
  std::string text;   // a paragraph of plain words; names the method by its paper notation
  Method method{};    // planner.method to set
  double s = 2.97;    // knots.s to set, the end-segment factor (≥ 1)
  int segments = 8;   // knots.segments to set, n (knots.mode = segments)
  TourView view = TourView::Plots;
};

// The steps, in order.
const std::vector<TourStep>& guidedTour();

// The scenario the tour starts from: resources/scenarios/paper-fig6.json (the paper's Fig. 6
// example). Throws Error when the file cannot be read.
Scenario tourStartScenario();

// `scenario` with the step's settings applied: the method, knots in segments mode with the step's
// n and s. Everything else (path, timing, blend ratio, …) is kept.
Scenario withTourStep(Scenario scenario, const TourStep& step);

}  // namespace trajlab
