#include "import/gcode_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/error.h"
#include "common/resource_dir.h"
#include "support/error_of.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInch = 0.0254;

// The message parseGcode throws for `text` ("" when it reads).
std::string refusal(const std::string& text) {
  return errorOf([&] { parseGcode(text, "f.ngc", {}); });
}

SubPath only(const Drawing& drawing) {
  EXPECT_EQ(drawing.paths.size(), 1u);
  return drawing.paths.at(0);
}

TEST(GcodeReader, TheExampleSlotHasItsHandLengthEndsAndFeed) {
  // Two 50 mm lines and a 50 mm half circle about (450, 0) mm, at 600 mm/min.
  const Drawing drawing = readGcode(resourceDir() + "/examples/slot.ngc", {});
  const SubPath path = only(drawing);
  EXPECT_EQ(path.where, "line 6");
  EXPECT_NEAR((path.start - Vec2(0.4, -0.05)).norm(), 0, 1e-15);
  ASSERT_EQ(path.pieces.size(), 3u);
  EXPECT_EQ(path.pieces[1].kind, PathPiece::Kind::Arc);
  EXPECT_TRUE(path.pieces[1].ccw);
  EXPECT_NEAR((path.pieces[1].center - Vec2(0.45, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((path.pieces.back().end - Vec2(0.4, 0.05)).norm(), 0, 1e-15);
  EXPECT_NEAR(subPathLength(path), 0.1 + 0.05 * kPi, 1e-12);
  EXPECT_NEAR(drawing.speed, 0.01, 1e-15);
}

TEST(GcodeReader, InchesIncrementalAndRArcsGiveTheHandValues) {
  // From (10, 0) in: 2 in along x; a clockwise R2 quarter about (12, −2) to (14, −2); a
  // counter-clockwise R−2 (the longer) three quarters about (14, 0) back to (12, 0).
  const SubPath path = only(parseGcode(
      "N10 G20 G90\nN20 G0 X10 Y0\nN30 G91 G1 X2 F10\nN40 G2 X2 Y-2 R2\nN50 G3 X-2 Y2 R-2\n",
      "f.ngc", {}));
  EXPECT_EQ(path.start, Vec2(10 * kInch, 0));
  ASSERT_EQ(path.pieces.size(), 3u);
  EXPECT_NEAR((path.pieces[1].center - kInch * Vec2(12, -2)).norm(), 0, 1e-12);
  EXPECT_FALSE(path.pieces[1].ccw);
  EXPECT_NEAR((path.pieces[2].center - kInch * Vec2(14, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((path.pieces[2].end - kInch * Vec2(12, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(subPathLength(path), kInch * (2 + kPi + 3 * kPi), 1e-12);
}

TEST(GcodeReader, IJCentresAreRelativeEvenInAbsoluteMode) {
  // A clockwise full circle of radius 5 mm about (105, 0) mm, scaled and moved by the options.
  ImportOptions options;
  options.scale = 0.002;  // 2 mm per unit
  options.origin = Vec2(0.1, 0.2);
  const SubPath path = only(parseGcode("G0 X100 Y0\nG2 X100 Y0 I5 J0\n", "f.ngc", options));
  EXPECT_EQ(path.start, Vec2(0.1 + 0.2, 0.2));
  EXPECT_NEAR((path.pieces[0].center - Vec2(0.1 + 0.21, 0.2)).norm(), 0, 1e-15);
  EXPECT_NEAR(subPathLength(path), 2 * kPi * 0.01, 1e-12);
}

TEST(GcodeReader, RapidsAfterACutStartANewSubPath) {
  const Drawing drawing =
      parseGcode("G0 X0 Y0\nG1 X10\nG0 Z5\nG1 X20\nG0 X50 Y50\nG1 Y60 ; second\n", "f.ngc", {});
  ASSERT_EQ(drawing.paths.size(), 2u);
  EXPECT_EQ(drawing.paths[0].pieces.size(), 2u);  // a rapid in Z only keeps the contour
  EXPECT_EQ(drawing.paths[1].where, "line 6");
  EXPECT_EQ(drawing.paths[1].start, Vec2(0.05, 0.05));
  EXPECT_EQ(drawing.speed, 0);
}

TEST(GcodeReader, EachMalformedInputIsRefusedWithItsLineValueAndRule) {
  EXPECT_EQ(refusal("G1 X1\nG5 X2\n"),
            "f.ngc:2: G5 is not read (the G codes read: G0, G1, G2, G3, G17, G20, G21, G90, G91)");
  EXPECT_EQ(refusal("G1 X1\nM98\n"), "f.ngc:2: M98 is not read (the M codes read: M0–M9, M30)");
  EXPECT_EQ(refusal("G18\n"), "f.ngc:1: G18: only the XY plane (G17) is read");
  EXPECT_EQ(refusal("G0 X0 Y0\nG2 X10 Y0 I3 J0\n"),
            "f.ngc:2: G2: its end is 0.007 m from the centre, its start 0.003 m: an arc's end "
            "must lie on the circle of its start (radii within 1e-06 m or 1e-06 of the radius)");
  EXPECT_EQ(refusal("G2 X10 Y0 R4\n"),
            "f.ngc:1: G2 R4: the end is 10 file units from the start, more than the diameter 8: "
            "no circle of that radius joins them");
  EXPECT_EQ(refusal("G1 X nan\n"), "f.ngc:1: X = NAN must be a finite number");
  EXPECT_EQ(refusal("G1 X1 Y1e400\n"), "f.ngc:1: Y = 1E400 must be a finite number");
  EXPECT_EQ(refusal("G1 X1 (open\n"), "f.ngc:1: a comment opened with ( is not closed on its line");
  EXPECT_EQ(refusal("X1\n"), "f.ngc:1: X or Y before any motion code (G0, G1, G2 or G3)");
  EXPECT_EQ(refusal("G0 X1\n"), "f.ngc: no cut (G1, G2 or G3 moving in X or Y): nothing to follow");
  EXPECT_EQ(refusal("G1 X2e6\n"),
            "f.ngc:1: the end = (2e+06, 0) in the file is (2000, 0) m, beyond the ±1000 m "
            "TrajLab takes");
}

TEST(GcodeReader, TooManyPiecesAreRefusedAtTheFirstBeyondTheLimit) {
  std::string text;
  for (int i = 1; i <= 100001; ++i) text += "G1 X" + std::to_string(i % 2) + "\n";
  EXPECT_EQ(
      refusal(text),
      "f.ngc: line 100001: the drawing needs more than 100000 pieces (lines and arcs, with the "
      "lines curves are flattened into); TrajLab reads at most 100000");
}

TEST(GcodeReader, AMissingFileAndAFolderAreRefused) {
  const TestFolder folder;
  try {
    readGcode(folder.file("none.ngc"), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot read " + folder.file("none.ngc") + ": No such file or directory");
  }
  std::filesystem::create_directory(folder.file("dir.ngc"));
  try {
    readGcode(folder.file("dir.ngc"), {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read " + folder.file("dir.ngc") + ": it is a folder");
  }
}

}  // namespace
}  // namespace trajlab
