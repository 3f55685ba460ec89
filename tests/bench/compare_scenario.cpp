#include "compare_scenario.h"

#include <cmath>
#include <vector>

namespace trajlab {

Scenario compareScenario(int knots) {
  Scenario s = paperExample();
  if (knots == 0) return s;
  std::vector<Vec2> points;
  for (int k = 0; k < knots; ++k) {
    const double u = static_cast<double>(k) / (knots - 1);
    points.push_back({0.45 + 0.02 * std::sin(40 * kPi * u), 0.25 - 0.5 * u});
  }
  s.path.type = PathSpec::Type::Polyline;
  s.path.points = points;
  s.knots.mode = KnotSpec::Mode::Vertices;
  s.timing.mode = TimingSpec::Mode::Equal;
  s.timing.segmentTime = 0.02;
  return s;
}

}  // namespace trajlab
