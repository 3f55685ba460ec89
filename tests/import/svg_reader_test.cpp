#include "import/svg_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include "support/error_of.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

constexpr double kPi = std::numbers::pi;

std::string write(const TestFolder& folder, const std::string& name, const std::string& text) {
  const std::string path = folder.file(name);
  std::ofstream(path) << text;
  return path;
}

// The drawing of `body` inside an <svg> 100 mm × 50 mm with a viewBox of 100 × 50 (1 unit = 1 mm).
std::string millimetrePage(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" "
         "height=\"50mm\" viewBox=\"0 0 100 50\">\n" +
         body + "\n</svg>\n";
}

// The points of a sub-path: its start and its pieces' ends.
std::vector<Vec2> pointsOf(const SubPath& path) {
  std::vector<Vec2> points{path.start};
  for (const PathPiece& piece : path.pieces) points.push_back(piece.end);
  return points;
}

double distanceToPolyline(const Vec2& p, const std::vector<Vec2>& polyline) {
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Vec2 a = polyline[i], ab = polyline[i + 1] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

// The cubic Bézier in metres of the test below (user units are mm, y flipped about y = 50).
Vec2 bezierAt(double t) {
  const Vec2 p0(10, 40), p1(10, 10), p2(90, 10), p3(90, 40);
  const double u = 1 - t;
  const Vec2 user = u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
  return Vec2(user.x(), 50 - user.y()) / 1000;
}

TEST(SvgReader, ACubicBezierIsFlattenedWithinTheToleranceAndKeepsItsEndsAndLength) {
  TestFolder folder;
  const std::string file =
      write(folder, "curve.svg",
            millimetrePage("<path id=\"curve\" d=\"M 10 40 C 10 10, 90 10, 90 40\"/>"));
  ImportOptions options;
  options.flattenTolerance = 1e-5;
  const Drawing drawing = readSvg(file, options);
  ASSERT_EQ(drawing.paths.size(), 1u);
  const SubPath& path = drawing.paths[0];
  EXPECT_EQ(path.where, "<path id=\"curve\"> (line 3)");
  // Ends by hand: (10, 40) and (90, 40) mm, y flipped about the viewBox's bottom (50 mm).
  EXPECT_NEAR(path.start.x(), 0.010, 1e-15);
  EXPECT_NEAR(path.start.y(), 0.010, 1e-15);
  EXPECT_NEAR(path.pieces.back().end.x(), 0.090, 1e-15);
  EXPECT_NEAR(path.pieces.back().end.y(), 0.010, 1e-15);
  for (const PathPiece& piece : path.pieces) EXPECT_EQ(piece.kind, PathPiece::Kind::Line);
  // Every point of the curve (sampled densely) within the tolerance of the polyline.
  const std::vector<Vec2> polyline = pointsOf(path);
  double farthest = 0;
  for (int i = 0; i <= 20000; ++i)
    farthest = std::max(farthest, distanceToPolyline(bezierAt(i / 20000.0), polyline));
  EXPECT_LE(farthest, options.flattenTolerance);
  EXPECT_GT(farthest, 0.1 * options.flattenTolerance);  // not much finer than asked
  // The curve's length by Simpson's rule on |B'(t)| (10⁴ intervals): the chords' within 10 µm.
  const auto speed = [](double t) {
    const double h = 1e-7;
    return (bezierAt(std::min(1.0, t + h)) - bezierAt(std::max(0.0, t - h))).norm() /
           (std::min(1.0, t + h) - std::max(0.0, t - h));
  };
  const int n = 10000;
  double length = speed(0) + speed(1);
  for (int i = 1; i < n; ++i) length += (i % 2 ? 4 : 2) * speed(static_cast<double>(i) / n);
  length /= 3 * n;
  EXPECT_NEAR(subPathLength(path), length, 1e-5);
}

TEST(SvgReader, RelativeCommandsRepeatImplicitlyAndNumbersNeedNoSeparators) {
  TestFolder folder;
  // A 10 mm square from (10, 10) drawn relative, then ".5.5" and "-1-2" as two numbers each.
  const std::string file = write(folder, "square.svg",
                                 millimetrePage("<path d=\"m10 10 l10 0 0 10 h-10 z "
                                                "M.5.5L1e1-2\"/>"));
  const Drawing drawing = readSvg(file, {});
  ASSERT_EQ(drawing.paths.size(), 2u);
  const std::vector<Vec2> square = pointsOf(drawing.paths[0]);
  const std::vector<Vec2> expected = {
      {0.010, 0.040}, {0.020, 0.040}, {0.020, 0.030}, {0.010, 0.030}, {0.010, 0.040}};
  ASSERT_EQ(square.size(), expected.size());
  for (std::size_t i = 0; i < square.size(); ++i)
    EXPECT_NEAR((square[i] - expected[i]).norm(), 0, 1e-15) << i;
  EXPECT_EQ(drawing.paths[0].where, "the 1st <path> (line 3)");
  EXPECT_EQ(drawing.paths[1].where, "the 1st <path> (line 3), subpath 2");
  EXPECT_NEAR((drawing.paths[1].start - Vec2(0.0005, 0.0495)).norm(), 0, 1e-15);
  EXPECT_NEAR((drawing.paths[1].pieces[0].end - Vec2(0.010, 0.052)).norm(), 0, 1e-15);
}

TEST(SvgReader, ACircularArcStaysAnArcClockwiseOnceYPointsUp) {
  TestFolder folder;
  // Sweep flag 1 turns towards +y, down the page: over the top, clockwise with y up.
  const std::string file =
      write(folder, "arc.svg", millimetrePage("<path d=\"M 10 30 A 20 20 0 0 1 50 30\"/>"));
  const Drawing drawing = readSvg(file, {});
  ASSERT_EQ(drawing.paths.size(), 1u);
  ASSERT_EQ(drawing.paths[0].pieces.size(), 1u);
  const PathPiece& arc = drawing.paths[0].pieces[0];
  EXPECT_EQ(arc.kind, PathPiece::Kind::Arc);
  EXPECT_FALSE(arc.ccw);
  EXPECT_NEAR((arc.center - Vec2(0.030, 0.020)).norm(), 0, 1e-15);
  EXPECT_NEAR((arc.end - Vec2(0.050, 0.020)).norm(), 0, 1e-15);
  EXPECT_NEAR(subPathLength(drawing.paths[0]), kPi * 0.020, 1e-15);
}

TEST(SvgReader, ANonUniformScaleMakesACircleAnEllipseFlattenedWithinTheTolerance) {
  TestFolder folder;
  const std::string file =
      write(folder, "ellipse.svg",
            millimetrePage("<g transform=\"translate(50 25) scale(2 1)\"><circle r=\"10\"/></g>"));
  ImportOptions options;
  options.flattenTolerance = 1e-6;
  const Drawing drawing = readSvg(file, options);
  ASSERT_EQ(drawing.paths.size(), 1u);
  const std::vector<Vec2> polyline = pointsOf(drawing.paths[0]);
  EXPECT_GT(polyline.size(), 50u);
  double farthest = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double theta = 2 * kPi * i / 20000;
    const Vec2 p(0.050 + 0.020 * std::cos(theta), 0.025 + 0.010 * std::sin(theta));
    farthest = std::max(farthest, distanceToPolyline(p, polyline));
  }
  EXPECT_LE(farthest, options.flattenTolerance);
  EXPECT_NEAR((polyline.front() - Vec2(0.070, 0.025)).norm(), 0, 1e-15);
  EXPECT_NEAR((polyline.back() - Vec2(0.070, 0.025)).norm(), 0, 1e-15);
}

TEST(SvgReader, GroupTransformsAndShapesAreMappedIntoMetres) {
  TestFolder folder;
  // rotate(90) turns the line from (0, 0)–(10, 0) into (0, 0)–(0, 10), translate moves it.
  const std::string file = write(
      folder, "shapes.svg",
      millimetrePage("<g transform=\"translate(20,5)\"><g id=\"inner\" transform=\"rotate(90)\">"
                     "<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/></g></g>\n"
                     "<rect id=\"r\" x=\"10\" y=\"10\" width=\"40\" height=\"20\" rx=\"5\"/>\n"
                     "<defs><circle r=\"3\"/></defs>"));
  const Drawing drawing = readSvg(file, {});
  ASSERT_EQ(drawing.paths.size(), 2u);
  EXPECT_NEAR((drawing.paths[0].start - Vec2(0.020, 0.045)).norm(), 0, 1e-15);
  EXPECT_NEAR((drawing.paths[0].pieces[0].end - Vec2(0.020, 0.035)).norm(), 0, 1e-15);
  // The rounded rectangle: four sides and four quarter circles of 5 mm.
  const SubPath& rect = drawing.paths[1];
  EXPECT_EQ(rect.where, "<rect id=\"r\"> (line 4)");
  int arcs = 0;
  for (const PathPiece& piece : rect.pieces) arcs += piece.kind == PathPiece::Kind::Arc;
  EXPECT_EQ(arcs, 4);
  EXPECT_NEAR(subPathLength(rect), 2 * (0.030 + 0.010) + 2 * kPi * 0.005, 1e-15);
}

TEST(SvgReader, UnitsViewBoxScaleAndOrigin) {
  TestFolder folder;
  // 2 in across a viewBox of 200 units: a unit is 0.254 mm; the viewBox starts at (100, 100).
  const std::string inches = write(folder, "inches.svg",
                                   "<svg width=\"2in\" height=\"1in\" viewBox=\"100 100 200 100\">"
                                   "<line x1=\"100\" y1=\"200\" x2=\"300\" y2=\"100\"/></svg>");
  const Drawing a = readSvg(inches, {});
  EXPECT_NEAR(a.paths[0].start.norm(), 0, 1e-15);
  EXPECT_NEAR((a.paths[0].pieces[0].end - Vec2(0.0508, 0.0254)).norm(), 0, 1e-15);
  // No viewBox: a unit is a px (1/96 in), and the page's height (96 px = 1 in) is the bottom.
  const std::string pixels = write(folder, "pixels.svg",
                                   "<svg width=\"96\" height=\"96px\">"
                                   "<line x1=\"0\" y1=\"96\" x2=\"96\" y2=\"0\"/></svg>");
  const Drawing b = readSvg(pixels, {});
  EXPECT_NEAR((b.paths[0].pieces[0].end - Vec2(0.0254, 0.0254)).norm(), 0, 1e-15);
  // A scale and an origin: metres per unit, the bottom-left corner lands on the origin.
  ImportOptions options;
  options.scale = 0.001;
  options.origin = Vec2(0.4, -0.05);
  const Drawing c = readSvg(inches, options);
  EXPECT_NEAR((c.paths[0].start - Vec2(0.4, -0.05)).norm(), 0, 1e-15);
  EXPECT_NEAR((c.paths[0].pieces[0].end - Vec2(0.6, 0.05)).norm(), 0, 1e-15);
}

// Each malformed input, with its exact message.
TEST(SvgReader, MalformedFilesAreRefusedNamingTheElementTheValueAndTheRule) {
  TestFolder folder;
  const auto error = [&](const std::string& body) {
    const std::string file = write(folder, "bad.svg", body);
    const std::string message = errorOf([&] { readSvg(file, {}); });
    return message.substr(std::min(message.size(), file.size() + 2));
  };
  EXPECT_EQ(error(millimetrePage("<path id=\"a\" d=\"M 0 0 L 1 x\"/>")),
            "<path id=\"a\"> (line 3): d: \"x\" at character 11 is not a number");
  EXPECT_EQ(error(millimetrePage("<path d=\"M 0 0 L 1 1e400\"/>")),
            "the 1st <path> (line 3): d: \"1e400\" at character 11 is not a finite number");
  EXPECT_EQ(error(millimetrePage("<path/><path d=\"M 0 0 X 1 1\"/>")),
            "the 2nd <path> (line 3): d: unknown command 'X' at character 7");
  EXPECT_EQ(error(millimetrePage("<path d=\"L 1 1\"/>")),
            "the 1st <path> (line 3): d: it must begin with M or m, not 'L'");
  EXPECT_EQ(error(millimetrePage("<path d=\"M 0 0 A 1 1 0 2 1 5 5\"/>")),
            "the 1st <path> (line 3): d: the arc flag at character 15 must be 0 or 1, not \"2\"");
  EXPECT_EQ(error(millimetrePage("<g transform=\"spin(3)\"><line/></g>")),
            "the 1st <g> (line 3): transform: unknown transform \"spin\" at character 1");
  EXPECT_EQ(error(millimetrePage("<circle r=\"-1\"/>")),
            "the 1st <circle> (line 3): r: \"-1\" must not be negative");
  EXPECT_EQ(error(millimetrePage("<polyline points=\"0 0 1\"/>")),
            "the 1st <polyline> (line 3): points: it holds an odd count of numbers (3)");
  EXPECT_EQ(error("<svg>\n<g>\n<path d=\"M 0 0 L 1 1\"/>\n</svg>"),
            "line 4: </svg> closes <g> (line 2)");
  EXPECT_EQ(error("<svg>\n<g>\n<path d=\"M 0 0 L 1 1\"/>"), "line 2: <g> is never closed");
  EXPECT_EQ(error("<svg>\n<path d=\"M 0 0 L 1 1\""), "line 2: the tag <path> has no \">\"");
  EXPECT_EQ(error("<svg><path d=M/></svg>"), "line 1: the value of d in <path> must be in quotes");
  EXPECT_EQ(error("<svg><path d=\"&foo;\"/></svg>"), "line 1: unknown entity \"&foo;\"");
  std::string deep = "<svg>";
  for (int i = 0; i < 70; ++i) deep += "<g>";
  EXPECT_EQ(error(deep), "line 1: <g> lies 65 elements deep, deeper than the 64 TrajLab reads");
  EXPECT_EQ(error("<html><path d=\"M 0 0 L 1 1\"/></html>"),
            "the 1st <html> (line 1): the root element must be <svg>");
  EXPECT_EQ(error(millimetrePage("<defs><path d=\"M 0 0 L 1 1\"/></defs>")),
            "it draws nothing TrajLab follows (a <path>, <line>, <polyline>, <polygon>, <rect>, "
            "<circle> or <ellipse> outside <defs>)");
  EXPECT_EQ(error("<svg width=\"5em\"/>"),
            "the 1st <svg> (line 1): width: \"5em\": em is not a unit TrajLab reads (px, mm, cm, "
            "in, pt, pc, or none)");
  EXPECT_EQ(error("<svg viewBox=\"0 0 0 10\"/>"),
            "the 1st <svg> (line 1): viewBox: its width and height must be positive, not 0 and 10");
}

TEST(SvgReader, TooManyPiecesMissingFilesAndFoldersAreRefused) {
  TestFolder folder;
  // A 10 cm curve flattened to 1 nm: far more than 100 000 lines.
  const std::string file =
      write(folder, "fine.svg", millimetrePage("<path d=\"M 0 0 C 0 100 100 100 100 0\"/>"));
  ImportOptions fine;
  fine.flattenTolerance = 1e-12;
  EXPECT_EQ(errorOf([&] { readSvg(file, fine); }),
            file +
                ": the 1st <path> (line 3): the drawing needs more than 100000 pieces (lines "
                "and arcs, with the lines curves are flattened into); TrajLab reads at most "
                "100000");
  const std::string missing = folder.file("missing.svg");
  EXPECT_EQ(errorOf([&] { readSvg(missing, {}); }),
            "cannot read " + missing + ": No such file or directory");
  EXPECT_EQ(errorOf([&] { readSvg(folder.file(""), {}); }),
            "cannot read " + folder.file("") + ": it is a folder");
  ImportOptions zero;
  zero.flattenTolerance = 0;
  EXPECT_EQ(errorOf([&] { readSvg(file, zero); }),
            file + ": the flattening tolerance 0 m must be a positive number");
}

}  // namespace
}  // namespace trajlab
