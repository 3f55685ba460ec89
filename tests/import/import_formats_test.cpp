// Every shipped example drawing, read through the format list as the CLI and the window read it,
// becomes a scenario that validates and plans, with the start, end and length the file draws
// (computed here by hand from the files' numbers).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.h"
#include "common/resource_dir.h"
#include "import/import_format.h"
#include "import/scenario_from_drawing.h"
#include "path/path.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMm = 1e-3;

struct Expected {
  const char* file;    // under resources/examples
  const char* format;  // the list's format for its extension
  Vec2 origin;         // --origin [m]
  Vec2 start, end;     // [m]
  double length;       // [m]
  double tolerance;    // on the length [m] (a flattened curve is shorter than the curve)
};

// The length of a cubic Bézier, by a dense midpoint sum (independent of the reader's flattening).
double bezierLength(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3) {
  const int n = 200000;
  double length = 0;
  Vec2 previous = p0;
  for (int i = 1; i <= n; ++i) {
    const double t = double(i) / n, u = 1 - t;
    const Vec2 p = u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
    length += (p - previous).norm();
    previous = p;
  }
  return length;
}

std::vector<Expected> examples() {
  const Vec2 page(0.35, -0.05);
  // bracket.svg: M 10 90 H 70 A 20 20 0 0 0 90 70 V 40 C 90 10, 50 30, 30 10 L 10 10 Z in a
  // 100 mm page, y down: lines 60 + 30 + 20 + 80 mm, a quarter circle of 20 mm, the Bézier.
  const double svg = (190 + 10 * kPi + bezierLength({90, 40}, {90, 10}, {50, 30}, {30, 10})) * kMm;
  // bracket.dxf (mm): LINE 60, ARC 20 mm × 90°, LWPOLYLINE 30 + a bulge of tan 15° (60° over a
  // chord of √(60² + 30²), its radius the chord) + 20, LINE 80.
  const double chord = std::hypot(60.0, 30.0);
  const double dxf = (60 + 10 * kPi + 30 + chord * kPi / 3 + 20 + 80) * kMm;
  return {
      // slot.ngc: two 50 mm lines and a half circle of radius 50 mm.
      {"slot.ngc", "gcode", {0, 0}, {0.4, -0.05}, {0.4, 0.05}, 0.1 + 0.05 * kPi, 1e-12},
      {"bracket.svg", "svg", page, page + Vec2(0.01, 0.01), page + Vec2(0.01, 0.01), svg, 1e-5},
      {"bracket.dxf", "dxf", page, page + Vec2(0.01, 0.01), page + Vec2(0.01, 0.01), dxf, 1e-12},
      // taught-points.csv: (400, −50) → (450, −50) → (450, 50) → (400, 50) mm.
      {"taught-points.csv", "csv", {0, 0}, {0.4, -0.05}, {0.4, 0.05}, 0.2, 1e-12},
  };
}

TEST(ImportFormats, EveryExampleImportsThroughItsFormatIntoAScenarioThatValidatesAndPlans) {
  for (const Expected& e : examples()) {
    SCOPED_TRACE(e.file);
    const std::string file = resourceDir() + "/examples/" + e.file;
    const ImportFormat& format = requireImportFormatOf(file);
    EXPECT_STREQ(format.name, e.format);
    ImportOptions options;
    options.origin = e.origin;
    const Scenario s = scenarioFromDrawing(format.read(file, options), {file, 0, 0});
    const Path path = s.path.build();
    EXPECT_NEAR(path.length(), e.length, e.tolerance);
    EXPECT_NEAR((path.pointAt(0) - e.start).norm(), 0, 1e-12);
    EXPECT_NEAR((path.pointAt(path.length()) - e.end).norm(), 0, 1e-12);
    EXPECT_TRUE(checkScenario(s).empty());
    EXPECT_TRUE(planningProblems(s).empty());
    EXPECT_NO_THROW(prepare(s));
  }
}

TEST(ImportFormats, TheListNamesEveryFormatInItsMessage) {
  try {
    importFormatNamed("hpgl");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--format hpgl: the formats are gcode, svg, dxf, csv");
  }
}

}  // namespace
}  // namespace trajlab
