// trajlab-cli sweep --plot: the sweep drawn by the window's sweep plot into a PNG, SVG or PDF
// (valid files of sensible size, written atomically), the table still printed; an unknown
// extension or an unwritable path refused with a message naming it.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/cli_run.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

std::string contents(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A big-endian 32-bit number at `at`.
unsigned bigEndian(const std::string& bytes, size_t at) {
  unsigned v = 0;
  for (size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

CliResult sweepPlot(const std::string& file) {
  return runCli({"sweep", kPaper, "--param", "knots.s", "--from", "1", "--to", "5", "--steps", "5",
                 "--methods", "cubic,lspb,linear+overlapped", "--plot", file});
}

TEST(SweepPlotCli, PngIsTheSweepPlotAtTwiceItsPixels) {
  TestFolder folder;
  const std::string file = folder.file("sweep.png");
  const CliResult r = sweepPlot(file);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("max_path_error_cm at 5 values of knots.s"), std::string::npos);
  const std::string png = contents(file);
  ASSERT_GT(png.size(), 20'000u);  // axes, three lines with markers, the legend
  EXPECT_LT(png.size(), 2'000'000u);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(bigEndian(png, 16), 1800u);                             // width
  EXPECT_EQ(bigEndian(png, 20), 1120u);                             // height
  EXPECT_EQ(folder.names(), (std::set<std::string>{"sweep.png"}));  // no temporary left
}

TEST(SweepPlotCli, SvgAndPdfAreVectorDrawings) {
  TestFolder folder;
  ASSERT_EQ(sweepPlot(folder.file("sweep.svg")).code, 0);
  const std::string svg = contents(folder.file("sweep.svg"));
  EXPECT_GT(svg.size(), 5'000u);
  EXPECT_EQ(svg.substr(0, 5), "<?xml");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 900 560\""), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);

  ASSERT_EQ(sweepPlot(folder.file("sweep.pdf")).code, 0);
  const std::string pdf = contents(folder.file("sweep.pdf"));
  EXPECT_GT(pdf.size(), 5'000u);
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  EXPECT_NE(pdf.rfind("%%EOF"), std::string::npos);
  EXPECT_EQ(folder.names(), (std::set<std::string>{"sweep.svg", "sweep.pdf"}));
}

TEST(SweepPlotCli, AnUnknownExtensionIsRefusedBeforeAnythingIsPlanned) {
  TestFolder folder;
  const std::string file = folder.file("sweep.txt");
  const CliResult r = sweepPlot(file);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--plot " + file + ": unknown image format '.txt' (use .png, .svg or .pdf)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(folder.names().empty());
  const CliResult none = sweepPlot(folder.file("sweep"));
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("unknown image format ''"), std::string::npos) << none.err;
}

TEST(SweepPlotCli, AnUnwritablePathIsRefusedNamingIt) {
  const std::string file = "/nonexistent-trajlab-folder/sweep.png";
  const CliResult r = sweepPlot(file);
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "cannot write " + file + ": No such file or directory\n");
}

}  // namespace
}  // namespace trajlab
