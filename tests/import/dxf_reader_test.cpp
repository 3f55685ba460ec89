#include "import/dxf_reader.h"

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
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// An ASCII DXF of a header (the $INSUNITS given, none when < 0) and `entities` (group lines).
std::string dxf(const std::string& entities, int insUnits = 4) {
  std::string header = "0\nSECTION\n2\nHEADER\n";
  if (insUnits >= 0) header += "9\n$INSUNITS\n70\n" + std::to_string(insUnits) + "\n";
  return header + "0\nENDSEC\n0\nSECTION\n2\nENTITIES\n" + entities + "0\nENDSEC\n0\nEOF\n";
}

std::string line(const std::string& handle, double x1, double y1, double x2, double y2) {
  std::ostringstream s;
  s.precision(17);
  s << "0\nLINE\n5\n"
    << handle << "\n8\n0\n10\n"
    << x1 << "\n20\n"
    << y1 << "\n30\n0\n11\n"
    << x2 << "\n21\n"
    << y2 << "\n31\n0\n";
  return s.str();
}

// A closed LWPOLYLINE of (0, 0) bulge 1, (10, 0), (10, 10) bulge tan(π/8), in mm.
std::string bulgedPolyline() {
  std::ostringstream s;
  s.precision(17);
  s << "0\nLWPOLYLINE\n5\nA1\n8\n0\n90\n3\n70\n1\n"
    << "10\n0\n20\n0\n42\n1\n"
    << "10\n10\n20\n0\n"
    << "10\n10\n20\n10\n42\n"
    << std::tan(kPi / 8) << "\n";
  return s.str();
}

TEST(DxfReader, ABulgedPolylineBecomesArcsAroundTheHandComputedCentres) {
  TestFolder folder;
  const Drawing drawing = readDxf(write(folder, "part.dxf", dxf(bulgedPolyline())), {});
  ASSERT_EQ(drawing.paths.size(), 1u);
  const SubPath& path = drawing.paths[0];
  EXPECT_EQ(path.where, "LWPOLYLINE (handle A1, line 16)");
  ASSERT_EQ(path.pieces.size(), 3u);
  // Bulge 1: a half circle counter-clockwise around the chord's midpoint (5, 0) mm.
  EXPECT_EQ(path.pieces[0].kind, PathPiece::Kind::Arc);
  EXPECT_TRUE(path.pieces[0].ccw);
  EXPECT_NEAR((path.pieces[0].center - Vec2(0.005, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(path.pieces[1].kind, PathPiece::Kind::Line);
  // Bulge tan(π/8): a quarter circle from (10, 10) to (0, 0) of radius 10 mm around (10, 0).
  EXPECT_EQ(path.pieces[2].kind, PathPiece::Kind::Arc);
  EXPECT_NEAR((path.pieces[2].center - Vec2(0.010, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((path.pieces[2].end - Vec2(0, 0)).norm(), 0, 1e-15);
  // 5π + 10 + 5π mm.
  EXPECT_NEAR(subPathLength(path), (10 * kPi + 10) / 1000, 1e-14);
}

TEST(DxfReader, LinesAndArcsWhoseEndsMeetJoinTurningRoundWhereNeeded) {
  TestFolder folder;
  // (0,0)–(10,0), the arc around (10, 5) from −90° to 90° up to (10, 10), then a line drawn from
  // (0, 10) to (10, 10) (it joins turned round), and a line apart.
  const std::string entities =
      line("10", 0, 0, 10, 0) +
      "0\nARC\n5\n11\n8\n0\n10\n10\n20\n5\n30\n0\n40\n5\n50\n270\n51\n90\n" +
      line("12", 0, 10, 10, 10) + line("13", 50, 50, 60, 50);
  ImportOptions options;
  options.origin = Vec2(0.4, 0);
  const Drawing drawing = readDxf(write(folder, "chain.dxf", dxf(entities, -1)), options);
  ASSERT_EQ(drawing.paths.size(), 2u);
  const SubPath& chain = drawing.paths[0];
  EXPECT_EQ(chain.where, "LINE (handle 10, line 12)");
  ASSERT_EQ(chain.pieces.size(), 3u);
  EXPECT_NEAR((chain.start - Vec2(0.4, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(chain.pieces[1].kind, PathPiece::Kind::Arc);
  EXPECT_TRUE(chain.pieces[1].ccw);
  EXPECT_NEAR((chain.pieces[1].center - Vec2(0.41, 0.005)).norm(), 0, 1e-15);
  EXPECT_NEAR((chain.pieces[2].end - Vec2(0.4, 0.01)).norm(), 0, 1e-15);
  EXPECT_NEAR(subPathLength(chain), (10 + 5 * kPi + 10) / 1000, 1e-14);
  EXPECT_EQ(drawing.paths[1].where, "LINE (handle 13, line 66)");
}

TEST(DxfReader, InsUnitsAndAScaleSayWhatAUnitIs) {
  TestFolder folder;
  const Drawing inches = readDxf(write(folder, "in.dxf", dxf(line("1", 0, 0, 1, 0), 1)), {});
  EXPECT_NEAR(inches.paths[0].pieces[0].end.x(), 0.0254, 1e-15);
  ImportOptions options;
  options.scale = 0.5;
  const Drawing scaled = readDxf(write(folder, "s.dxf", dxf(line("1", 0, 0, 1, 0), 1)), options);
  EXPECT_NEAR(scaled.paths[0].pieces[0].end.x(), 0.5, 1e-15);
}

TEST(DxfReader, MalformedFilesAreRefusedNamingTheLineTheEntityAndTheRule) {
  TestFolder folder;
  const auto error = [&](const std::string& text) {
    const std::string file = write(folder, "bad.dxf", text);
    const std::string message = errorOf([&] { readDxf(file, {}); });
    return message.substr(std::min(message.size(), file.size() + 2));
  };
  const std::string good = dxf(line("1", 0, 0, 1, 0));
  EXPECT_EQ(error(good.substr(0, good.size() - 12)),
            "it ends at line 34 without the 0/EOF group that ends a DXF (a truncated file?)");
  EXPECT_EQ(error(good.substr(0, good.find("11\n1\n"))),
            "it ends at line 26 without the 0/EOF group that ends a DXF (a truncated file?)");
  EXPECT_EQ(error(good.substr(0, good.find("11\n1\n") + 3)),
            "line 27: the group code 11 has no value (a truncated file?)");
  EXPECT_EQ(error(std::string("AutoCAD Binary DXF\r\n\x1a\0\x01\x02", 25)),
            "line 1: it holds a NUL byte or the binary DXF sentinel: a binary DXF, which TrajLab "
            "does not read (save the drawing as ASCII DXF)");
  std::string badNumber = good;
  badNumber.replace(badNumber.find("11\n1\n"), 5, "11\nabc\n");
  EXPECT_EQ(error(badNumber), "line 28: LINE group 11 = \"abc\" must be a finite number");
  std::string huge = good;
  huge.replace(huge.find("11\n1\n"), 5, "11\n1e400\n");
  EXPECT_EQ(error(huge), "line 28: LINE group 11 = \"1e400\" must be a finite number");
  EXPECT_EQ(error("0\nSECTION\nx\nENTITIES\n0\nEOF\n"),
            "line 3: the group code \"x\" must be an integer from 0 to 1071");
  EXPECT_EQ(error(dxf("0\nLWPOLYLINE\n90\n2000000000\n")),
            "line 18: LWPOLYLINE group 90 = \"2000000000\" must be an integer from 0 to 100000");
  EXPECT_EQ(error(dxf("0\nLWPOLYLINE\n90\n2\n10\n0\n20\n0\n0\nLINE\n")),
            "line 16: LWPOLYLINE has 1 vertices (group 10), not the 2 its group 90 says");
  EXPECT_EQ(error(dxf("999\n" + std::string(2000, 'x') + "\n")),
            "line 16: it has 2000 characters, more than the 1021 dxflib reads in a line");
  EXPECT_EQ(error(dxf("0\nTEXT\n1\nhello\n")),
            "it draws nothing TrajLab follows (a LINE, ARC, CIRCLE, LWPOLYLINE or POLYLINE in the "
            "ENTITIES section)");
  EXPECT_EQ(error("999\ndxflib\n" + good),
            "dxflib cannot read it (basic_string::substr: __pos (which is 7) > this->size() "
            "(which is 6))");
  EXPECT_EQ(error(dxf(line("1", 0, 0, 1, 0), 99)),
            "$INSUNITS = 99 is not a unit TrajLab reads (0 to 16)");
  EXPECT_EQ(error(dxf(line("1", 0, 0, 1e7, 0))),
            "LINE (handle 1, line 16): it reaches (10000, 0) m, beyond the ±1000 m TrajLab takes");
}

TEST(DxfReader, TooManyEntitiesMissingFilesAndFoldersAreRefused) {
  TestFolder folder;
  std::string many;
  for (int i = 0; i <= 100000; ++i) many += "0\nPOINT\n";
  const std::string file = write(folder, "many.dxf", dxf(many));
  EXPECT_EQ(errorOf([&] { readDxf(file, {}); }),
            file +
                ": line 200016: the ENTITIES section holds more than 100000 entities; TrajLab "
                "reads at most 100000");
  const std::string missing = folder.file("missing.dxf");
  EXPECT_EQ(errorOf([&] { readDxf(missing, {}); }),
            "cannot read " + missing + ": No such file or directory");
  EXPECT_EQ(errorOf([&] { readDxf(folder.file(""), {}); }),
            "cannot read " + folder.file("") + ": it is a folder");
}

}  // namespace
}  // namespace trajlab
