// trajlab-cli sweep --plot: the sweep drawn by the window's sweep plot into a PNG, SVG or PDF
// (valid files of sensible size, written atomically), the table still printed; an unknown
// extension or an unwritable path refused with a message naming it.

#include <gtest/gtest.h>

#include <algorithm>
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

// --- Two keys: the heat map ---

CliResult heatMap(const std::vector<std::string>& more) {
  std::vector<std::string> args{"sweep",    kPaper,           "--param", "knots.s",   "--from",
                                "1",        "--to",           "5",       "--steps",   "3",
                                "--param2", "knots.segments", "--from2", "6",         "--to2",
                                "10",       "--steps2",       "3",       "--methods", "cubic,lspb"};
  args.insert(args.end(), more.begin(), more.end());
  return runCli(args);
}

TEST(SweepPlotCli, TwoKeysDrawAHeatMapPanelPerMethodAtomically) {
  TestFolder folder;
  const std::string file = folder.file("heat.png");
  const CliResult r = heatMap({"--plot", file});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("max_path_error_cm at 3 × 3 values of knots.s and knots.segments"),
            std::string::npos)
      << r.out;
  const std::string png = contents(file);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_GT(png.size(), 20'000u);
  // Two panels side by side (2 columns × 560 + the scale's 110) by one row of 420, twice.
  EXPECT_EQ(bigEndian(png, 16), 2u * (2 * 560 + 110));
  EXPECT_EQ(bigEndian(png, 20), 2u * 420);
  EXPECT_EQ(folder.names(), (std::set<std::string>{"heat.png"}));  // no temporary left
  ASSERT_EQ(
      heatMap({"--plot", folder.file("heat.svg"), "--metric", "joints.1.max_acc_deg_s2"}).code, 0);
  const std::string svg = contents(folder.file("heat.svg"));
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(SweepPlotCli, BadSecondKeysAreRefusedWithTheMessageAndNoFile) {
  TestFolder folder;
  const std::string file = folder.file("heat.png");
  const auto refusal = [&](std::vector<std::string> args, int code) {
    args.insert(args.end(), {"--plot", file});
    const CliResult r = runCli(args);
    EXPECT_EQ(r.code, code) << r.out;
    EXPECT_EQ(r.out, "");
    return r.err.substr(0, r.err.find('\n'));
  };
  const std::vector<std::string> one{"sweep", kPaper, "--param", "knots.s", "--from",
                                     "1",     "--to", "5",       "--steps", "3"};
  const auto with = [&](std::vector<std::string> more) {
    std::vector<std::string> args = one;
    args.insert(args.end(), more.begin(), more.end());
    return args;
  };
  EXPECT_EQ(
      refusal(with({"--param2", "knots.s", "--from2", "1", "--to2", "2", "--steps2", "2"}), 1),
      "knots.s is swept twice: --param2 must name another key than --param");
  EXPECT_EQ(
      refusal(with({"--param2", "knots.segments", "--from2", "1", "--to2", "2", "--steps2", "0"}),
              2),
      "trajlab-cli sweep: --steps2 0 is out of range: 2 to 1001");
  EXPECT_EQ(refusal(with({"--param2", "knots.segments", "--from2", "1", "--to2", "2"}), 2),
            "trajlab-cli sweep: missing --steps2 M (with --param2)");
  EXPECT_EQ(refusal(with({"--param2", "knots.segments", "--to2", "2", "--steps2", "2"}), 2),
            "trajlab-cli sweep: missing --from2");
  EXPECT_EQ(refusal(with({"--steps2", "2"}), 2),
            "trajlab-cli sweep: --steps2 needs --param2 KEY (the second swept key)");
  EXPECT_EQ(
      refusal(with({"--param2", "planner.method", "--from2", "1", "--to2", "2", "--steps2", "2"}),
              1),
      "planner.method = \"linear+overlapped\": the swept key must be a number");
  EXPECT_TRUE(folder.names().empty());
}

TEST(SweepPlotCli, TwoKeysTableAndCsvHaveALinePerPoint) {
  const CliResult csv = heatMap({"--csv"});
  ASSERT_EQ(csv.code, 0) << csv.err;
  EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')), "knots.s,knots.segments,cubic,lspb");
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 10);
  EXPECT_EQ(csv.out.substr(csv.out.find('\n') + 1, 6), "1,6,1.");
}

// A one-key sweep prints what it printed before two-key sweeps, byte for byte.
TEST(SweepPlotCli, OneKeyTableAndCsvAreAsBefore) {
  const std::string golden = TRAJLAB_TUNE_GOLDEN_DIR;
  const std::vector<std::string> s{"sweep",   kPaper, "--param",   "knots.s",
                                   "--from",  "1",    "--to",      "5",
                                   "--steps", "3",    "--methods", "cubic,lspb,block-434"};
  EXPECT_EQ(runCli(s).out, contents(golden + "/sweep_s.txt"));
  std::vector<std::string> csv = s;
  csv.push_back("--csv");
  EXPECT_EQ(runCli(csv).out, contents(golden + "/sweep_s.csv"));
  EXPECT_EQ(runCli({"sweep", kPaper, "--param", "knots.segments", "--from", "2", "--to", "4",
                    "--steps", "3", "--methods", "block-434,linear"})
                .out,
            contents(golden + "/sweep_segments.txt"));
}

}  // namespace
}  // namespace trajlab
