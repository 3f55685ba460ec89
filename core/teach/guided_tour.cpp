#include "teach/guided_tour.h"

#include "common/resource_dir.h"
#include "plan/method.h"
#include "scenario/scenario_file.h"
#include "teach/method_explanation.h"
#include "scenario/scenario.h"

namespace trajlab {

namespace {

constexpr double kPaperS = 2.97;  // the paper's end-segment factor on Fig. 6

// "needs 1 knot beyond a block's last knot", from the planner (as the Explain dock says it).
std::string lookaheadOf(Method method) {
  const int knots = explain(method).lookaheadKnots;
  return std::to_string(knots) + (knots == 1 ? " knot" : " knots");
}

std::vector<TourStep> buildTour() {
  using M = Method;
  using V = TourView;
  return {
      {"The paper's example, planned by linear interpolation",
       "The straight line of the paper's Fig. 6, x = 0.496 m, crossed at 0.181 m/s through 9 knots "
       "P0…P8; the two end segments are s = 2.97 times shorter than the six inside. Linear "
       "interpolation joins the knots by straight lines in joint space: on each segment the joint "
       "velocity is constant, and at every knot it jumps. A velocity jump is an acceleration "
       "impulse δ(t): the plots mark all 9 of them (start and stop included), and a real arm feels "
       "each as a knock. Its largest path error is 0.238 cm.",
       M::Linear, kPaperS, 8, V::Plots},
      {"The cubic block 3-3…3",
       "3-3…3 plans blocks of two segments, (P0P2), (P2P4), …, each segment a cubic. The velocity "
       "at a block's end is the average of the slopes on both sides of its last knot (eq. 11), "
       "the one at its middle knot keeps the acceleration continuous (eq. 10). So the motion has "
       "no impulses: it is C2 inside a block, and only the acceleration jumps, at P2, P4, P6. The "
       "planner needs " +
           lookaheadOf(M::Cubic) +
           " beyond a block's last knot: watch the look-ahead strip under the canvas while it "
           "plays. The price of starting from rest on a short end segment: 673 deg/s² on θ2, and "
           "a path error of 0.523 cm, twice linear interpolation's.",
       M::Cubic, kPaperS, 8, V::Plots},
      {"Overlapping: 3-2(3)…3",
       "3-2(3)…3 slides a window of a cubic and a quadratic over the knots, one knot at a time. "
       "The velocity at each knot is the one that keeps the acceleration continuous into the "
       "quadratic look-ahead segment (eq. 14, with its time factors squared), and only the cubic "
       "is kept. The planner needs " +
           lookaheadOf(M::Overlapped) +
           " beyond its window, the shortest look-ahead of the smooth methods. The velocity is "
           "continuous everywhere (C1), the acceleration jumps at every knot; its largest path "
           "error is 0.643 cm. The Explain tab shows the corrected equations.",
       M::Overlapped, kPaperS, 8, V::Explain},
      {"Mixed: Linear + 3-3…3",
       "The paper's own idea (section 3.1): plan the first and the last segment as lines, so "
       "that the robot leaves and reaches the path's ends at constant velocity, and the inside "
       "by cubic blocks starting at P1. Impulses remain only at the start and the stop, and the "
       "short end segments now help instead of forcing a hard start: Linear + 3-3…3 has a "
       "largest path error of 0.068 cm.",
       M::LinearCubic, kPaperS, 8, V::Plots},
      {"Mixed: Linear + 3-2(3)…3, the paper's winner",
       "Linear + 3-2(3)…3 does the same with the overlapped rule inside. Table 2 shows it with "
       "the smallest path error of every method: 0.181° on θ2 and 0.067 cm (the paper prints "
       "0.178° and 0.063 cm). Tick other rows to overlay them on the canvas and the plots.",
       M::LinearOverlapped, kPaperS, 8, V::Table},
      {"Mixed: LSPB + 3-2(3)…3",
       "LSPB + 3-2(3)…3 starts and stops with parabolic blends from rest instead of lines (section "
       "3.2): no impulse at all, the velocity is continuous from rest to rest. The blends cost "
       "path error, 0.311 cm at its largest, and acceleration, 949 deg/s² on θ2. The ranking "
       "shows where it stands among all methods.",
       M::LspbOverlapped, kPaperS, 8, V::Ranking},
      {"What s does: s = 1",
       "Back to Linear + 3-2(3)…3, now with s = 1: every segment has the same length. The linear "
       "end segments are where its path error is largest, and at full length they give the "
       "error of linear interpolation: 0.180 cm, almost three times the 0.067 cm at s = 2.97.",
       M::LinearOverlapped, 1.0, 8, V::Plots},
      {"What s does: s = 5",
       "With s = 5 the end segments are five times shorter than the inside ones, and Linear + "
       "3-2(3)…3's largest path error falls to 0.044 cm. Shorter end segments keep the straight "
       "pieces short, where straight joint motion strays most from the straight line.",
       M::LinearOverlapped, 5.0, 8, V::Plots},
      {"What s does to 3-3…3",
       "s is no free lunch: 3-3…3 starts from rest, and the shorter its first segment, the harder "
       "it must accelerate. At s = 5 θ2 needs 1077 deg/s² (274 at s = 1, 673 at s = 2.97). To see "
       "any method against every s at once, use the Sweep tab: key knots.s from 1 to 5, Run.",
       M::Cubic, 5.0, 8, V::Sweep},
  };
}

}  // namespace

const std::vector<TourStep>& guidedTour() {
  static const std::vector<TourStep> tour = buildTour();
  return tour;
}

Scenario tourStartScenario() {
  return loadScenario(paperExampleFile());
}

Scenario withTourStep(Scenario scenario, const TourStep& step) {
  scenario.planner.method = step.method;
  scenario.knots.mode = KnotSpec::Mode::Segments;
  scenario.knots.segments = step.segments;
  scenario.knots.s = step.s;
  return scenario;
}

}  // namespace trajlab
