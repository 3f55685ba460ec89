// Knots for a given accuracy (knots.mode = "deviation"): the n the search returns meets the
// tolerance and n − 1 does not, checked by planning both explicitly in Segments mode; the file
// round-trips; every message is exact; every consumer sees the Segments spec found.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/cancel_token.h"
#include "common/file_io.h"
#include "knots/knot_set.h"
#include "pipeline/knots_for_accuracy.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "pipeline/stream_plan.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "scenario/scenario_file.h"
#include "support/cli_run.h"
#include "support/error_of.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

using ErrorKind = KnotSpec::ErrorKind;

// A search bounded 10 and 5 times tighter than TrajLab's limits: the tests that go past the full
// scan or to the last n take seconds, not minutes, under the sanitizers.
constexpr DeviationSearchBudget kSmallBudget{.scanWork = 5e5, .maxSegments = 20000};

// The paper's example with a deviation spec of `toleranceCm`, `kind` and `method` (by --set, as a
// user gives it).
Scenario deviationScenario(double toleranceCm, const std::string& kind, const std::string& method,
                           const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {"knots.mode=deviation", "knots.tolerance_cm=" + fmt(toleranceCm),
                                   "knots.error=" + kind, "planner.method=\"" + method + "\""};
  sets.insert(sets.end(), more.begin(), more.end());
  return loadScenario(kPaper, sets);
}

// The error kind's maximum Cartesian error [m] of the scenario's own method on n segments placed
// as Segments mode places them: planned explicitly, without the search.
double errorOnSegments(const Scenario& scenario, int n) {
  Scenario segments = scenario;
  segments.knots.mode = KnotSpec::Mode::Segments;
  segments.knots.segments = n;
  const Metrics m = planMethod(prepare(segments)).metrics;
  return scenario.knots.error == ErrorKind::Geometric ? m.geometricCartesianError.max
                                                      : m.cartesianError.max;
}

double toleranceM(const Scenario& scenario) {
  return scenario.knots.toleranceCm / 100;
}

// --- The guarantee ---

struct Case {
  const char* method;
  const char* kind;
};

class DeviationSearch : public ::testing::TestWithParam<Case> {};

TEST_P(DeviationSearch, ReturnsTheSmallestNThatMeetsTheTolerance) {
  const Scenario scenario = deviationScenario(0.05, GetParam().kind, GetParam().method);
  const KnotSearch found = knotsForAccuracy(scenario);
  const int smallestN = methodInfo(scenario.planner.method).minSegments;
  EXPECT_EQ(found.smallestN, smallestN);
  ASSERT_GT(found.n, smallestN);
  ASSERT_TRUE(found.smallest());
  EXPECT_GE(found.scannedTo, found.n - 1);

  // n meets it, n − 1 does not: the same values planned explicitly.
  EXPECT_EQ(errorOnSegments(scenario, found.n), found.errorAtN);
  EXPECT_LE(found.errorAtN, toleranceM(scenario));
  ASSERT_TRUE(found.errorBelow.has_value());
  EXPECT_EQ(errorOnSegments(scenario, found.n - 1), *found.errorBelow);
  EXPECT_GT(*found.errorBelow, toleranceM(scenario));
  // Smallest: every n below fails (the error is not monotone in n, so each one is planned).
  for (int n = smallestN; n < found.n; ++n)
    EXPECT_GT(errorOnSegments(scenario, n), toleranceM(scenario)) << "n = " << n;

  // prepare() plans exactly those knots, and says how it found them.
  const PreparedScenario prepared = prepare(scenario);
  EXPECT_EQ(prepared.knots.segments(), found.n);
  EXPECT_EQ(prepared.scenario.knots.mode, KnotSpec::Mode::Segments);
  EXPECT_EQ(prepared.scenario.knots.segments, found.n);
  EXPECT_EQ(prepared.scenario.knots.s, 2.97);
  ASSERT_TRUE(prepared.knotSearch.has_value());
  EXPECT_EQ(prepared.knotSearch->n, found.n);
  const Metrics planned = planMethod(prepared).metrics;
  EXPECT_EQ(scenario.knots.error == ErrorKind::Geometric ? planned.geometricCartesianError.max
                                                         : planned.cartesianError.max,
            found.errorAtN);
}

INSTANTIATE_TEST_SUITE_P(
    ThreeMethodsBothErrors, DeviationSearch,
    ::testing::Values(Case{"linear+overlapped", "time-synchronous"},
                      Case{"linear+overlapped", "geometric"}, Case{"lspb", "time-synchronous"},
                      Case{"lspb", "geometric"}, Case{"block-434", "time-synchronous"},
                      Case{"block-434", "geometric"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string name = std::string(info.param.method) + "_" + info.param.kind;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(Deviation, TheErrorIsNotMonotoneInNAndTheSmallestNIsStillFound) {
  // 4-3-4… at 0.1 cm: n = 11 meets it, n = 10 is far off (its first and last segments are linear
  // only when (n − 2) mod 3 = 0), so the scan, not a bisection, must decide.
  const Scenario scenario = deviationScenario(0.1, "time-synchronous", "block-434");
  const KnotSearch found = knotsForAccuracy(scenario);
  EXPECT_EQ(found.n, 11);
  EXPECT_TRUE(found.smallest());
  EXPECT_GT(*found.errorBelow, 5 * found.errorAtN);
}

TEST(Deviation, BeyondTheFullScanNMeetsTheToleranceAndNMinus1DoesNot) {
  // 3-3…3 within 0.001 cm needs more segments than the (small) full scan's budget reaches: doubling
  // and bisection find an n that meets it whose n − 1 does not.
  const Scenario scenario = deviationScenario(0.001, "time-synchronous", "cubic");
  const KnotSearch found = knotsForAccuracy(scenario, nullptr, kSmallBudget);
  EXPECT_FALSE(found.smallest());
  EXPECT_LT(found.scannedTo, found.n - 1);
  EXPECT_EQ(errorOnSegments(scenario, found.n), found.errorAtN);
  EXPECT_LE(found.errorAtN, toleranceM(scenario));
  EXPECT_EQ(errorOnSegments(scenario, found.n - 1), *found.errorBelow);
  EXPECT_GT(*found.errorBelow, toleranceM(scenario));
  EXPECT_GT(errorOnSegments(scenario, found.scannedTo), toleranceM(scenario));
  // Bounded: the scan, then at most 2·log2(20000) + 2 more plans.
  EXPECT_LE(found.plans, found.scannedTo + 31);
}

TEST(Deviation, AToleranceTheFewestSegmentsMeetGivesThem) {
  const Scenario scenario = deviationScenario(100, "geometric", "linear+overlapped");
  const KnotSearch found = knotsForAccuracy(scenario);
  EXPECT_EQ(found.n, 3);
  EXPECT_TRUE(found.smallest());
  EXPECT_FALSE(found.errorBelow.has_value());
  EXPECT_EQ(found.plans, 1);
}

// --- Every consumer sees ordinary knots ---

TEST(Deviation, ValidateStreamingAndCancellationTakeTheResolvedKnots) {
  const Scenario scenario = deviationScenario(0.05, "time-synchronous", "linear+overlapped");
  const int n = knotsForAccuracy(scenario).n;
  EXPECT_TRUE(planningProblems(scenario).empty());
  EXPECT_EQ(checkStream(scenario, std::nullopt, "memory").segments, n);
  long samples = 0;
  EXPECT_EQ(
      streamPlan(scenario, Method::Lspb, "memory", [&](const Sample&) { ++samples; }).segments, n);
  EXPECT_EQ(static_cast<size_t>(samples), prepare(scenario).reference.t.size());
  // resolveKnots leaves any other spec alone, without planning.
  const ResolvedKnots plain = resolveKnots(paperExample());
  EXPECT_FALSE(plain.search.has_value());
  EXPECT_TRUE(plain.scenario == paperExample());
  CancelToken token;
  token.cancel();
  EXPECT_THROW(prepare(scenario, &token), Cancelled);
}

// --- The file ---

TEST(Deviation, TheFileRoundTripsAndKeepsTheSpecNotTheN) {
  TestFolder folder;
  const Scenario scenario = deviationScenario(0.5, "geometric", "lspb");
  EXPECT_EQ(scenario.knots.mode, KnotSpec::Mode::Deviation);
  EXPECT_EQ(scenario.knots.toleranceCm, 0.5);
  EXPECT_EQ(scenario.knots.error, ErrorKind::Geometric);
  EXPECT_EQ(scenario.knots.s, 2.97);
  const std::string file = folder.file("deviation.json");
  saveScenario(file, scenario);
  const nlohmann::ordered_json knots = nlohmann::ordered_json::parse(readFile(file))["knots"];
  EXPECT_EQ(knots.dump(),
            R"({"mode":"deviation","tolerance_cm":0.5,"s":2.97,"error":"geometric"})");
  EXPECT_TRUE(loadScenario(file) == scenario);
  EXPECT_EQ(readFile(folder.file("deviation.json")), scenarioToJson(loadScenario(file)));

  // The error defaults to the time-synchronous one; the two --set of the README work.
  const Scenario plain = loadScenario(kPaper, {"knots.mode=deviation", "knots.tolerance_cm=0.5"});
  EXPECT_EQ(plain.knots.error, ErrorKind::TimeSynchronous);
  EXPECT_EQ(plain.knots.toleranceCm, 0.5);
  // Back to segments, the deviation keys are read and not written.
  const Scenario back = loadScenario(file, {"knots.mode=segments", "knots.segments=8"});
  EXPECT_EQ(nlohmann::ordered_json::parse(scenarioToJson(back))["knots"].dump(),
            R"({"mode":"segments","segments":8,"s":2.97})");
}

struct BadCase {
  const char* what;
  std::vector<std::string> sets;  // applied to the paper example's file after mode=deviation
  std::string message;            // the exact first problem
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.what;
}

class BadDeviation : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadDeviation, IsRefusedWithItsExactMessage) {
  std::vector<std::string> sets = {"knots.mode=deviation"};
  sets.insert(sets.end(), GetParam().sets.begin(), GetParam().sets.end());
  try {
    loadScenario(kPaper, sets);
    FAIL() << "accepted: " << GetParam().what;
  } catch (const ScenarioError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems().front(), GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, BadDeviation,
    ::testing::Values(
        BadCase{"zero",
                {"knots.tolerance_cm=0"},
                kPaper + ": knots.tolerance_cm = 0 must be positive [cm]"},
        BadCase{"negative",
                {"knots.tolerance_cm=-1"},
                kPaper + ": knots.tolerance_cm = -1 must be positive [cm]"},
        BadCase{"NaN",
                {"knots.tolerance_cm=NaN"},
                "--set knots.tolerance_cm=NaN: the value is not JSON (a number, true, false, "
                "null, [ … ], { … } or \"text\" in quotes; bare text is a string only for "
                "knots.error, knots.mode, name, path.type, planner.method, timing.mode)"},
        BadCase{"beyond a double",
                {"knots.tolerance_cm=1e400"},
                "--set knots.tolerance_cm=1e400: the value = 1e400: the number is beyond the "
                "range of a double (±1.8e308)"},
        BadCase{"above the bound",
                {"knots.tolerance_cm=100.5"},
                kPaper + ": knots.tolerance_cm = 100.5 must be at most 100 [cm]"},
        BadCase{"missing",
                {},
                kPaper + ": knots.tolerance_cm (the path error knots.mode = \"deviation\" keeps "
                         "within [cm]) is missing"},
        BadCase{"bad error word",
                {"knots.tolerance_cm=0.1", "knots.error=max"},
                kPaper + ": knots.error = \"max\": must be one of \"time-synchronous\", "
                         "\"geometric\""},
        BadCase{"error not a word",
                {"knots.tolerance_cm=0.1", "knots.error=1"},
                kPaper + ": knots.error = 1: must be one of \"time-synchronous\", \"geometric\""},
        BadCase{"s below 1",
                {"knots.tolerance_cm=0.1", "knots.s=0.5"},
                kPaper + ": knots.s = 0.5 must be at least 1"},
        BadCase{"s beyond its limit",
                {"knots.tolerance_cm=0.1", "knots.s=2e6"},
                kPaper + ": knots.s = 2e+06 must be at most 1e+06"},
        BadCase{"unknown key",
                {"knots.tolerance=0.1"},
                kPaper + ": knots.tolerance: unknown key (known: error, mode, s, segments, "
                         "tolerance_cm)"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name = info.param.what;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(Deviation, ATextBeyondADoubleAndValuesOnlyCodeCanSetAreRefused) {
  std::string text = scenarioToJson(deviationScenario(0.5, "geometric", "lspb"));
  const std::string tolerance = "\"tolerance_cm\": 0.5";
  text.replace(text.find(tolerance), tolerance.size(), "\"tolerance_cm\": 1e400");
  EXPECT_EQ(errorOf([&] { parseScenario(text, "big.json"); }),
            "big.json: knots.tolerance_cm = 1e400: the number is beyond the range of a double "
            "(±1.8e308)");
  // NaN and infinity have no JSON form; the window or code may still set them.
  Scenario s = deviationScenario(0.5, "geometric", "lspb");
  s.knots.toleranceCm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(checkScenario(s),
            std::vector<std::string>{"knots.tolerance_cm = nan must be positive [cm]"});
  s.knots.toleranceCm = std::numeric_limits<double>::infinity();
  EXPECT_EQ(checkScenario(s),
            std::vector<std::string>{"knots.tolerance_cm = inf must be positive [cm]"});
  EXPECT_EQ(errorOf([&] { knotsForAccuracy(s); }),
            "knots.tolerance_cm = inf must be positive [cm]");
  // A spec not yet resolved has no placement of its own.
  s.knots.toleranceCm = 0.5;
  EXPECT_EQ(errorOf([&] { knotArcLengths(s.path.build(), s.knots); }),
            "knots.mode = \"deviation\" (knots.tolerance_cm = 0.5) is placed only once planning "
            "has found its n (resolveKnots)");
}

// --- A tolerance that cannot be met ---

TEST(Deviation, AnUnreachableToleranceNamesTheBestErrorAndWhere) {
  const Scenario scenario = deviationScenario(1e-10, "time-synchronous", "linear");
  const std::string message =
      "knots.tolerance_cm = 1e-10 cannot be met: the time-synchronous Cartesian error of method "
      "'linear' stays above it at every n tried up to the limit of 20000 segments (the smallest "
      "reached: 3.22095e-08 cm, at n = 20000)";
  EXPECT_EQ(errorOf([&] { knotsForAccuracy(scenario, nullptr, kSmallBudget); }), message);
}

TEST(Deviation, ACandidateThatCannotBePlannedIsNamedWithTheBestSoFar) {
  // At 10⁴ m/s the end segments of more than 20 segments last less than 1 µs.
  const Scenario scenario = deviationScenario(1e-12, "time-synchronous", "linear+overlapped",
                                              {"timing.speed=10000", "servo_period=1e-6"});
  EXPECT_EQ(errorOf([&] { knotsForAccuracy(scenario); }),
            "knots.tolerance_cm = 1e-12 (time-synchronous): not met by the n tried so far (the "
            "smallest reached: 0.00828808 cm, at n = 20), and n = 21 cannot be planned: knots: "
            "segment 1 (P0 to P1) would last 9.82372e-07 s, less than the 1e-06 s TrajLab plans "
            "(fewer segments, a smaller knots.s or a lower speed)");
}

TEST(Deviation, ValidateReportsAFailedSearchAsTheScenariosProblem) {
  // The file itself is fine; the search it asks for fails. (A search that fails only at the
  // 10⁵-segment limit takes over a minute under the sanitizers: this one fails at n = 21.)
  const CliResult r = runCli({"validate", kPaper, "--set", "knots.mode=deviation", "--set",
                              "knots.tolerance_cm=1e-12", "--set", "knots.error=time-synchronous",
                              "--set", "planner.method=\"linear+overlapped\"", "--set",
                              "timing.speed=10000", "--set", "servo_period=1e-6"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, kPaper +
                       ": knots.tolerance_cm = 1e-12 (time-synchronous): not met by the n tried so "
                       "far (the smallest reached: 0.00828808 cm, at n = 20), and n = 21 cannot be "
                       "planned: knots: segment 1 (P0 to P1) would last 9.82372e-07 s, less than "
                       "the 1e-06 s TrajLab plans (fewer segments, a smaller knots.s or a lower "
                       "speed)\n1 problem found\n");
}

// --- trajlab-cli knots ---

TEST(Deviation, KnotsReportsTheNAndTheErrorsAtNAndNMinus1) {
  const std::vector<std::string> sets = {"--set", "knots.mode=deviation", "--set",
                                         "knots.tolerance_cm=0.05"};
  std::vector<std::string> json = {"knots", kPaper, "--json"};
  json.insert(json.end(), sets.begin(), sets.end());
  const CliResult r = runCli(json);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const KnotSearch found = knotsForAccuracy(loadScenario(kPaper, {sets[1], sets[3]}));
  const auto& d = j["deviation"];
  EXPECT_EQ(d["tolerance_cm"].get<double>(), 0.05);
  EXPECT_EQ(d["error"], "time-synchronous");
  EXPECT_EQ(d["method"], "linear+overlapped");
  EXPECT_EQ(d["n"].get<int>(), found.n);
  EXPECT_EQ(d["error_at_n_cm"].get<double>(), found.errorAtN * 100);
  EXPECT_EQ(d["error_at_n_minus_1_cm"].get<double>(), *found.errorBelow * 100);
  EXPECT_EQ(d["smallest"], true);
  EXPECT_EQ(d["scanned_to"].get<int>(), found.scannedTo);
  EXPECT_EQ(d["plans"].get<int>(), found.plans);
  EXPECT_EQ(d.size(), 9u);
  EXPECT_EQ(j["knots"].size(), static_cast<size_t>(found.n + 1));
  EXPECT_EQ(j["segments"].size(), static_cast<size_t>(found.n));

  std::vector<std::string> text = {"knots", kPaper};
  text.insert(text.end(), sets.begin(), sets.end());
  const CliResult t = runCli(text);
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string n = std::to_string(found.n);
  EXPECT_NE(t.out.find(": " + std::to_string(found.n + 1) + " knots, " + n + " segments"),
            std::string::npos)
      << t.out;
  EXPECT_NE(t.out.find("deviation: Linear + 3-2(3)…3 keeps its time-synchronous Cartesian error "
                       "within 0.05 cm at n = " +
                       n + " segments (" + fmt(found.errorAtN * 100) +
                       " cm); n − 1 = " + std::to_string(found.n - 1) + " gives " +
                       fmt(*found.errorBelow * 100) + " cm.\nEvery n from 3 to " + n +
                       " was planned: " + n + " is the smallest n that meets the tolerance"),
            std::string::npos)
      << t.out;

  // Without a deviation spec nothing is added.
  EXPECT_FALSE(
      nlohmann::json::parse(runCli({"knots", kPaper, "--json"}).out).contains("deviation"));
}

}  // namespace
}  // namespace trajlab
