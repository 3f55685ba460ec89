// The bad-input suite: each class of input that crashed, hung, was accepted silently or was told
// unclearly, with the exact message and exit status trajlab-cli gives it now. Tests are named after
// what broke.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "plan/method_info.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"

namespace trajlab {
namespace {

namespace fs = std::filesystem;

// A scratch folder per test, removed afterwards.
class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("trajlab-bad-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }
  std::string paperWith(const std::string& name, const std::string& from, const std::string& to) {
    std::ifstream in(kPaper);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return write(name, text);
  }
  fs::path dir_;
};

// --- numbers and integers ---

TEST_F(BadInput, NumberBeyondDoubleRangeAbortedEverySubcommand) {
  const std::string file = paperWith("big.json", "0.294", "1e400");
  for (const char* command : {"knots", "validate", "compare"}) {
    const CliResult r = runCli({command, file});
    EXPECT_EQ(r.code, 1) << command;
    EXPECT_EQ(r.err, file + ": robot.l1 = 1e400: the number is beyond the range of a double " +
                         "(±1.8e308)\n" +
                         (std::string(command) == "validate" ? "1 problem found\n" : ""))
        << command;
  }
}

TEST_F(BadInput, IntegersWrappedInsteadOfBeingRefused) {
  const struct {
    const char* set;
    const char* message;
  } cases[] = {
      {"knots.segments=4294967304",
       "knots.segments = 4294967304 must be an integer from 1 to 1000000"},
      {"knots.segments=-2147483649",
       "knots.segments = -2147483649 must be an integer from 1 to 1000000"},
      {"knots.segments=18446744073709551615",
       "knots.segments = 18446744073709551615 must be an integer from 1 to 1000000"},
      {"robot.elbow=4294967297", "robot.elbow = 4294967297 must be 1 or -1"},
      {"planner.block_size=9223372036854775807",
       "planner.block_size = 9223372036854775807 must be an integer from 1 to 1000000"},
      {"knots.segments=2.5", "knots.segments = 2.5: must be an integer"},
  };
  for (const auto& c : cases) {
    const CliResult r = runCli({"validate", kPaper, "--set", c.set});
    EXPECT_EQ(r.code, 1) << c.set;
    EXPECT_EQ(r.err, kPaper + ": " + c.message + "\n1 problem found\n") << c.set;
  }
}

TEST_F(BadInput, HugeSmoothingSegfaultedAndHugeCoordinatesMadeNaNKnots) {
  CliResult r =
      runCli({"compare", kPaper, "--set",
              R"(path={"type":"freehand","points":[[0.4,0.1],[0.5,0.1]],"smoothing":1e7})"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper + ": path.smoothing = 1e+07 must be from 0 to 0.1 [m]\n");
  r = runCli({"compare", kPaper, "--set", "path.points.0=[1.7976e308,0.1]"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper + ": path.points[0] = (1.7976e+308, 0.1) must have coordinates within " +
                       "±1000 m\n");
}

// --- structure ---

TEST_F(BadInput, DeepNestingOverflowedTheStack) {
  const std::string deep = std::string(50000, '[') + std::string(50000, ']');
  const std::string file = write("deep.json", R"({"trajlab": 1, "view": )" + deep + "}");
  CliResult r = runCli({"validate", file});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, file + ": nested deeper than 32 levels (line 1, column 55)\n1 problem found\n");
  r = runCli({"validate", kPaper, "--set", "view=" + deep});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "--set view=" + std::string(55, '[') +
                       "…: nested deeper than 32 levels (line 1, column 33)\n1 problem found\n");
  EXPECT_LT(r.err.size(), 200u);  // the value is never printed whole
}

TEST_F(BadInput, DuplicateKeyWasTakenSilently) {
  const std::string file =
      paperWith("dup.json", R"("servo_period")", R"("servo_period": 1, "servo_period")");
  const CliResult r = runCli({"validate", file});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, file + ": servo_period: the key appears twice in one object\n1 problem found\n");
}

TEST_F(BadInput, EmptyMethodMeantTheDefault) {
  const CliResult r = runCli({"validate", kPaper, "--set", R"(planner.method="")"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find(" (known")),
            kPaper + ": planner.method: unknown planner method ''");
}

TEST_F(BadInput, SyntaxErrorShowedLibraryInternals) {
  const std::string file = write("broken.json", "{\"trajlab\": 1,\n  \"name\": \xff}");
  const CliResult r = runCli({"validate", file});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind(file + ": not valid JSON: line 2, column 11: syntax error", 0), 0u)
      << r.err;
}

// --- --set ---

TEST_F(BadInput, SetIndexBeyondUnsignedLongAborted) {
  const CliResult r = runCli({"validate", kPaper, "--set", "path.points.99999999999999999999=1"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "--set path.points.99999999999999999999=1: index 99999999999999999999 is past the end "
            "(size 2)\n1 problem found\n");
}

TEST_F(BadInput, SetValueOrKeyWithByteFFAborted) {
  CliResult r = runCli({"validate", kPaper, "--set", "name=ab\xff"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "--set name=ab\\xFF: the value is not valid UTF-8 text\n1 problem found\n");
  r = runCli({"validate", kPaper, "--set", "na\xffme=1"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "--set na\\xFFme=1: the key is not valid UTF-8 text\n1 problem found\n");
  r = runCli({"validate", kPaper, "--set", "robot.l1=1e400"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "--set robot.l1=1e400: the value = 1e400: the number is beyond the range of a double "
            "(±1.8e308)\n1 problem found\n");
}

// --- files ---

TEST_F(BadInput, DevicesFifosAndHugeFilesReadForeverOrBlocked) {
  const std::string fifo = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string huge = (dir_ / "huge.json").string();
  { std::ofstream(huge) << " "; }
  fs::resize_file(huge, (16u << 20) + 1);  // sparse: no disk used
  const struct {
    std::string file, why;
  } cases[] = {{"/dev/zero", "it is not a regular file"},
               {"/dev/urandom", "it is not a regular file"},
               {fifo, "it is not a regular file"},
               {dir_.string(), "it is a folder"},
               {huge, "it has 16777217 bytes, more than the 16777216 TrajLab reads"},
               {(dir_ / "missing.json").string(), "No such file or directory"}};
  for (const auto& c : cases) {
    const CliResult r = runCli({"validate", c.file});
    EXPECT_EQ(r.code, 1) << c.file;
    EXPECT_EQ(r.err, "cannot read " + c.file + ": " + c.why + "\n1 problem found\n");
  }
}

// --- work bounds ---

TEST_F(BadInput, TenMillionKnotsTookMinutesAndGigabytes) {
  const CliResult r = runCli({"compare", kPaper, "--set", "knots.segments=10000000"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper + ": knots.segments = 10000000 must be an integer from 1 to 1000000\n");
}

// compare measures on-line: a million knots take seconds and no memory per knot; the per-knot
// lists give way to counts, and the one method that holds the path says so.
TEST_F(BadInput, AMillionKnotsAreComparedOnLineWithCountsInsteadOfLists) {
  const CliResult r =
      runCli({"compare", kPaper, "--json", "--methods", "linear,lspb+cubic,global-spline", "--set",
              "knots.segments=1000000", "--set", "knots.s=1", "--set", "timing.speed=0.01"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto methods = nlohmann::json::parse(r.out)["methods"];
  ASSERT_EQ(methods.size(), 3u);
  for (int i = 0; i < 2; ++i) {
    const auto& m = methods[i];
    EXPECT_TRUE(m["continuity"].is_null()) << m["id"];
    const auto& counts = m["continuity_counts"];
    EXPECT_EQ(counts["C0"].get<long>() + counts["C1"].get<long>() + counts["C2"].get<long>(),
              1000001);
  }
  EXPECT_EQ(methods[0]["continuity_counts"]["C0"], 1000001);  // linear: a jump at every knot
  EXPECT_EQ(methods[0]["joints"][1]["impulse_count"], 1000001);
  EXPECT_EQ(methods[2]["error"],
            "knots.segments = 1000000: method 'global-spline' plans the whole path as one block "
            "and holds "
            "it, so it takes at most 100000 segments");
}

TEST_F(BadInput, TooManyPointsAreRefusedBeforeTheyAreRead) {
  std::string points;
  for (int i = 0; i <= 100000; ++i) points += std::string(i ? "," : "") + "[0.4,0.1]";
  const std::string file = write(
      "many.json", R"({"trajlab": 1, "path": {"type": "polyline", "points": [)" + points + "]}}");
  const CliResult r = runCli({"validate", file});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, file + ": path.points = an array of 100001: TrajLab takes at most 100000 " +
                       "points\n1 problem found\n");
}

TEST_F(BadInput, LongFreehandStrokeTookMinutes) {
  // A stroke zig-zagging 2 000 times across the workspace: about 400 m, 200 000 resampled points.
  std::string points;
  for (int i = 0; i < 2000; ++i)
    points += std::string(i ? "," : "") + (i % 2 ? "[0.5,0.1]" : "[0.3,0.1]");
  const CliResult r = runCli(
      {"validate", kPaper, "--set", R"(path={"type":"freehand","points":[)" + points + "]}"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            kPaper + ": path: the freehand stroke is 399.8 m long; resampled every 2 mm " +
                "that is 199901 points, more than the 100000 TrajLab takes\n1 problem found\n");
}

TEST_F(BadInput, TinyEndSegmentsFromAHugeSWouldOverflowThePlanner) {
  CliResult r = runCli({"compare", kPaper, "--set", "knots.s=1e300"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper + ": knots.s = 1e+300 must be at most 1e+06\n");
  // Within every bound, the end segments would still last picoseconds: refused, not planned.
  r = runCli({"compare", kPaper, "--set", "knots.s=1e6", "--set", "timing.speed=1e4"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find(" s, less")),
            kPaper + ": knots: segment 1 (P0 to P1) would last 9.56666e-12");
}

TEST_F(BadInput, HugeAlphaWasCalledTooSmall) {
  const CliResult r = runCli({"validate", kPaper, "--set", "planner.alpha=1e300"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper + ": planner.alpha = 1e+300 must be positive and at most 1e+06 " +
                       "[rad/s^2]\n1 problem found\n");
}

// --- validate means it plans ---

TEST_F(BadInput, ZeroSpeedWasReportedTwice) {
  const CliResult r = runCli({"validate", kPaper, "--set", "timing.speed=0"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper + ": timing.speed = 0 must be positive [m/s]\n1 problem found\n");
}

TEST_F(BadInput, ValidatePassedAPathLeavingTheWorkspaceBetweenKnots) {
  // Both knots reachable, the chord through the base is not.
  const CliResult r = runCli({"validate", kPaper, "--set", "path.points=[[0.3,0.01],[-0.3,0.01]]",
                              "--set", "knots.segments=1"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper + ": path at s = 0.232739 m of 0.6 m: leaves the reachable annulus " +
                       "0.068 m ≤ r ≤ 0.656 m at point (0.0672607, 0.01) m\n1 problem found\n");
}

TEST_F(BadInput, ValidatePassedMoreSamplesThanPlanStores) {
  const CliResult r = runCli({"validate", kPaper, "--set", "servo_period=1e-7"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            kPaper + ": servo_period = 1e-07 s over a 3.17127 s path gives 31712709 " +
                "samples per method, more than the 1000000 TrajLab stores (raise the servo " +
                "period, or stream: trajlab-cli plan --stream)\n1 problem found\n");
  EXPECT_EQ(
      runCli({"plan", kPaper, "--set", "servo_period=1e-7", "--out", (dir_ / "x.csv").string()})
          .err,
      r.err.substr(0, r.err.find("\n1 problem")) + "\n");
}

TEST_F(BadInput, CompareRefusedEverythingWhenTheScenariosOwnMethodCannotRun) {
  const std::vector<std::string> sets = {"--set", R"(planner.method="block-434")", "--set",
                                         "knots.segments=2"};
  std::vector<std::string> compare = {"compare", kPaper, "--json"};
  compare.insert(compare.end(), sets.begin(), sets.end());
  const CliResult r = runCli(compare);
  ASSERT_EQ(r.code, 0) << r.err;
  int planned = 0;
  std::vector<std::string> refused;
  const nlohmann::json comparison = nlohmann::json::parse(r.out);
  for (const auto& method : comparison["methods"]) {
    if (method.contains("error"))
      refused.push_back(method["id"].get<std::string>() + ": " +
                        method["error"].get<std::string>());
    else
      planned += method.contains("duration_s");
  }
  // Every method that needs more than 2 segments refused (its descriptor's fewest), the others
  // planned.
  std::vector<std::string> needMore;
  for (const MethodInfo& info : allMethods())
    if (info.minSegments > 2)
      needMore.push_back(std::string(info.id) + ": method '" + std::string(info.id) +
                         "' needs at least " + std::to_string(info.minSegments) +
                         " knot segments, got 2");
  EXPECT_EQ(refused, needMore);
  EXPECT_EQ(planned, static_cast<int>(allMethods().size() - needMore.size()));
  // validate and plan still refuse the scenario's own method.
  std::vector<std::string> validate = {"validate", kPaper};
  validate.insert(validate.end(), sets.begin(), sets.end());
  EXPECT_EQ(
      runCli(validate).err,
      kPaper + ": method 'block-434' needs at least 3 knot segments, got 2\n1 problem found\n");
}

TEST_F(BadInput, MethodsListRepeatedWithoutBoundPlannedEachRepeat) {
  std::string list = "linear";
  for (int i = 0; i < 1000; ++i) list += ",linear";
  const CliResult r = runCli({"compare", kPaper, "--methods", list});
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "trajlab-cli compare: --methods '" + list.substr(0, 60) + "…': linear is listed twice");
}

TEST_F(BadInput, SaveWroteNaNAsNullAndTheFileNeverReadBack) {
  Scenario s = paperExample();
  s.timing.duration = std::nan("");
  const std::string file = (dir_ / "nan.json").string();
  try {
    saveScenario(file, s);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cannot save: timing.duration = nan is not a finite number");
  }
  EXPECT_FALSE(fs::exists(file));
  s = paperExample();
  s.name = "bad \xff name";
  EXPECT_THROW(saveScenario(file, s), Error);
  EXPECT_FALSE(fs::exists(file));
}

}  // namespace
}  // namespace trajlab
