// plan --stream is bounded and refuses before its first row: the sample cap, and for standard
// output every check (the whole stream planned once without writing).

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "common/error.h"
#include "io/streamed_csv.h"
#include "pipeline/prepared_scenario.h"
#include "pipeline/stream_plan.h"
#include "plan/method.h"
#include "support/cli_run.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

// At 1e-9 m/s the stream wrote 300 MB/s forever (one run filled a disk with 78 GB).
TEST(StreamOutput, StreamRefusesSpeed1eMinus9BeforeWriting) {
  const TestFolder folder;
  const std::string file = folder.file("slow.csv");
  const CliResult r =
      runCli({"plan", kPaper, "--stream", "--out", file, "--set", "timing.speed=1e-9"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper + ": cannot stream to " + file +
                       ": servo_period = 0.001 s over a 5.74e+08 s motion gives 574000000002 "
                       "samples, more than the limit of 10000000 samples per stream (raise the "
                       "servo period, or shorten the motion)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(folder.names().empty());
  // Just over the limit the counts are exact (not "1e+07 samples, more than the limit of 1e+07").
  const CliResult over =
      runCli({"plan", kPaper, "--stream", "--out", file, "--set", "timing.speed=0.0000574"});
  EXPECT_EQ(over.code, 1);
  EXPECT_EQ(over.err, kPaper + ": cannot stream to " + file +
                          ": servo_period = 0.001 s over a 10000 s motion gives 10000002 "
                          "samples, more than the limit of 10000000 samples per stream (raise "
                          "the servo period, or shorten the motion)\n");
}

TEST(StreamOutput, StandardOutputGetsNothingWhenTheStreamIsRefused) {
  const CliResult capped =
      runCli({"plan", kPaper, "--stream", "--out", "-", "--set", "timing.speed=1e-9"});
  EXPECT_EQ(capped.code, 1);
  EXPECT_EQ(capped.out, "");
  EXPECT_EQ(
      capped.err.rfind(kPaper + ": cannot stream to standard output: servo_period = 0.001 s", 0),
      0u)
      << capped.err;
  // The CSV header used to come out before the refusal.
  const CliResult planner = runCli(
      {"plan", kPaper, "--stream", "--out", "-", "--method", "4-3-4", "--set", "knots.segments=2"});
  EXPECT_EQ(planner.code, 1);
  EXPECT_EQ(planner.out, "");
  EXPECT_NE(planner.err, "");
}

// Standard output cannot be withdrawn: a knot the robot cannot reach (between the points where
// the path is checked before planning) is found before the first byte.
TEST(StreamOutput, StandardOutputGetsNothingWhenAKnotIsRefusedMidway) {
  Scenario s = paperExample();
  // Vertex 3 is 0.05 mm out of reach: rows for the first three segments would come out first.
  s.path.points = {{0.3, -0.3}, {0.4, -0.2}, {0.5, -0.1}, {0.65605, 0.0}, {0.3, 0.2}};
  s.knots.mode = KnotSpec::Mode::Vertices;
  const auto stream = [&](StreamOutput output, std::ostream& out) {
    try {
      streamTrajectoryCsv(s, Method::Linear, out, "standard output", output);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // The case refuses midway: a withdrawable output has rows by then.
  std::ostringstream withdrawable;
  const std::string midway = stream(StreamOutput::Withdrawable, withdrawable);
  ASSERT_EQ(midway.rfind("knot 3: ", 0), 0u) << midway;
  const std::string rows = withdrawable.str();
  ASSERT_GT(std::count(rows.begin(), rows.end(), '\n'), 100);
  // The final one gets nothing, and the same refusal as the stored pipeline's.
  std::ostringstream final;
  EXPECT_EQ(stream(StreamOutput::Final, final), midway);
  EXPECT_EQ(final.str(), "");
  try {
    planMethod(prepare(s), Method::Linear);
    ADD_FAILURE() << "the stored pipeline planned it";
  } catch (const Error& e) {
    EXPECT_EQ(e.what(), midway);
  }
}

TEST(StreamOutput, CheckStreamCountsTheSamplesOfTheStream) {
  const StreamSize size = checkStream(paperExample(), std::nullopt, "a test");
  EXPECT_EQ(size.segments, 8);
  EXPECT_NEAR(size.duration, 0.574 / 0.181, 1e-12);
  EXPECT_EQ(size.samples, 3173);  // 0, 1, …, 3171 ms and t_n (the bound floor(t_n/dt) + 2)
  long streamed = 0;
  streamPlan(paperExample(), std::nullopt, "a test", [&](const Sample&) { ++streamed; });
  EXPECT_EQ(streamed, 3173);
}

}  // namespace
}  // namespace trajlab
