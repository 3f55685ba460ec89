// Operation counts: the counting number type, hand counts of the planner and evaluator code,
// exact linearity in n and h, determinism, the paper's Table 1 as printed, and `cost --json`.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cost/counted.h"
#include "cost/method_cost.h"
#include "eval/evaluate_piece.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "support/cli_run.h"

namespace trajlab {
namespace {

OpCounts ops(std::int64_t add, std::int64_t mul, std::int64_t div, std::int64_t cmp = 0,
             std::int64_t sqrt = 0) {
  OpCounts c;
  c.add = add, c.mul = mul, c.div = div, c.sqrt = sqrt, c.cmp = cmp;
  return c;
}

// The paper example's joint knots with n segments (as trajlab-cli cost makes them).
std::vector<JointKnot<double>> paperKnots(int segments) {
  Scenario s = paperExample();
  s.knots.segments = segments;
  const Path path = s.path.build();
  return jointKnotsOf(buildKnots(path, s.knots, s.timing, Scara(s.robot.params())));
}

PlannerSettings settingsFor(Method method) {
  PlannerSettings s = paperExample().planner;
  s.method = method;
  return s;
}

// --- The counter ---
TEST(Counted, CountsEachOperationOnce) {
  const Counted a(3), b(2);
  EXPECT_EQ(countOperations([&] { (void)(a + b); }), ops(1, 0, 0));
  EXPECT_EQ(countOperations([&] { (void)(a - b); }), ops(1, 0, 0));
  EXPECT_EQ(countOperations([&] { (void)(-a); }), ops(1, 0, 0));
  EXPECT_EQ(countOperations([&] { (void)(a * b); }), ops(0, 1, 0));
  EXPECT_EQ(countOperations([&] { (void)(a / b); }), ops(0, 0, 1));
  EXPECT_EQ(countOperations([&] { (void)sqrt(a); }), ops(0, 0, 0, 0, 1));
  EXPECT_EQ(countOperations([&] { (void)(a < b), (void)(a <= b), (void)(a == b); }),
            ops(0, 0, 0, 3));
  EXPECT_EQ(countOperations([&] { (void)(a > b), (void)(a >= b), (void)(a != b); }),
            ops(0, 0, 0, 3));
  EXPECT_EQ(countOperations([&] { (void)abs(a); }), ops(0, 0, 0, 1));
  Counted c = a;
  EXPECT_EQ(countOperations([&] { c += b, c -= b, c *= b, c /= b; }), ops(2, 1, 1));
  // Constants, copies and conversions are free; the values are the double results.
  EXPECT_EQ(countOperations([&] {
              Counted d(1.5), e = d;
              (void)static_cast<double>(e);
            }),
            OpCounts{});
  EXPECT_EQ((a * b + a / b).value(), 3.0 * 2.0 + 3.0 / 2.0);
}

// --- Evaluation: Horner's rule, d mul + d add per joint plus the shared local time ---
TEST(CostByHand, HornerEvaluationOfEveryDegree) {
  for (int degree = 0; degree <= kMaxDegree; ++degree) {
    Piece<Counted> piece;
    piece.t0 = 0.25, piece.duration = 0.5, piece.degree = degree;
    for (int j = 0; j < kJoints; ++j)
      for (int k = 0; k <= degree; ++k) piece.c[j][k] = 1.0 + k + j;
    const Counted t = 0.5;
    const OpCounts positions =
        countOperations([&] { evaluatePiece<Counted, 0>(piece, t - piece.t0); });
    EXPECT_EQ(positions, ops(1 + 2 * degree, 2 * degree, 0)) << "degree " << degree;
    // Position, velocity and acceleration: Horner carried through the derivatives.
    const OpCounts withDerivatives =
        countOperations([&] { evaluatePiece<Counted, 2>(piece, t - piece.t0); });
    // Each of the `degree` Horner steps updates p2, p1, p0 (1 mul + 1 add each); ddq = 2·p2.
    EXPECT_EQ(withDerivatives, ops(1 + 2 * 3 * degree, 2 * (3 * degree + 1), 0)) << degree;
  }
}

// --- Planning, counted by hand from core/plan ---
// Linear, per segment: T = t1 − t0 and 1/T once, then Δ and slope = Δ·(1/T) per joint; the
// knot-time check is one comparison per pushed knot after the first.
TEST(CostByHand, LinearPlanningPerSegment) {
  for (int n : {1, 2, 3, 8}) {
    EXPECT_EQ(countPlanning(settingsFor(Method::Linear), paperKnots(n)), ops(3 * n, 2 * n, n, n))
        << n;
  }
}

// 3-3…3, one block of two segments from rest to rest (n = 2):
//   segments: 2 × (1a T, 1d 1/T, per joint 1a Δ and 1m slope)          6a  4m 2d
//   velocity row, shared: sub 1m, diag 2m 1a, sup 1m, a/T 2m; 1/diag   1a  6m 1d
//   per joint: rhs 2m 1a, both end velocities 2m 2a, v = rhs·(1/diag)  6a 10m
//   Hermite per segment: 1/T² 1m; per joint 5a 2m                     20a 10m
// n = 4 adds a second block and the eq. 11 average at P_2 (per joint 1a 1m).
TEST(CostByHand, CubicPlanningPerBlock) {
  const PlannerSettings s = settingsFor(Method::Cubic);
  EXPECT_EQ(countPlanning(s, paperKnots(2)), ops(33, 30, 3, 2));
  EXPECT_EQ(countPlanning(s, paperKnots(4)), ops(2 * 33 + 2, 2 * 30 + 2, 6, 4));
}

// LSPB, one segment from rest to rest (n = 1):
//   segment: 1a T, 1d 1/T, per joint 1a Δ 1m slope                     3a  2m 1d
//   tb = r·T 1m; tf − tb, tf − 2tb, 2tb 3a; tb/2 1m                     3a  2m
//   per joint: V 2a 1m 1d, blend in 1a 1d, linear 2a 1m, blend out 3a 1m 1d   16a  6m 6d
//   piece start times t0 + tb, t0 + (tf − tb)                           2a
//   comparisons: none for the first knot, 1 for the linear part's presence
// n = 2 adds a segment, the eq. 11 average at P_1 (per joint 1a 1m) and its time check.
TEST(CostByHand, LspbPlanningPerSegment) {
  const PlannerSettings s = settingsFor(Method::Lspb);
  EXPECT_EQ(countPlanning(s, paperKnots(1)), ops(24, 10, 7, 2));
  EXPECT_EQ(countPlanning(s, paperKnots(2)), ops(2 * 24 + 2, 2 * 10 + 2, 14, 4));
}

// The servo step of a segment costs its dearest piece: a line (linear), a cubic (3-3…3), a
// parabola (LSPB blends); both joints.
TEST(CostByHand, EvaluationPerStep) {
  EXPECT_EQ(countEvaluationPerStep(settingsFor(Method::Linear), paperKnots(3)), ops(3, 2, 0) * 3);
  EXPECT_EQ(countEvaluationPerStep(settingsFor(Method::Cubic), paperKnots(4)), ops(7, 6, 0) * 4);
  EXPECT_EQ(countEvaluationPerStep(settingsFor(Method::Lspb), paperKnots(2)), ops(5, 4, 0) * 2);
}

// --- Linear in n and h, deterministic ---
TEST(CostFormulas, ExactlyLinearInSegmentsAndEvaluations) {
  const KnotSource knots = paperKnots;
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    const PlannerSettings s = settingsFor(info.method);
    const MethodCost one = measureCost(s, 8, 1, knots);
    EXPECT_TRUE(one.linearInN);
    // Planning does not depend on h; evaluation is h times one step.
    for (int h : {2, 7, 10}) {
      const MethodCost c = measureCost(s, 8, h, knots);
      EXPECT_EQ(c.planning, one.planning);
      EXPECT_EQ(c.evaluation, one.evaluation * h);
      EXPECT_EQ(c.formula, one.formula);
    }
    // The fitted formula reproduces the counts at every n ≡ 2 (mod 6) tried, beyond the fit too.
    for (int n : {8, 14, 20, 26, 32, 62}) {
      const MethodCost c = measureCost(s, n, 10, knots);
      OpCounts counted = c.planning;
      counted += c.evaluation;
      EXPECT_EQ(c.formula.at(n, 10), counted) << "n = " << n;
    }
  }
}

TEST(CostFormulas, Deterministic) {
  for (const MethodInfo& info : allMethods()) {
    const PlannerSettings s = settingsFor(info.method);
    const MethodCost a = measureCost(s, 14, 10, paperKnots), b = measureCost(s, 14, 10, paperKnots);
    EXPECT_EQ(a.planning, b.planning) << info.id;
    EXPECT_EQ(a.evaluation, b.evaluation) << info.id;
    EXPECT_EQ(a.formula, b.formula) << info.id;
  }
}

// --- The paper's Table 1, as printed (paper section 4.2) ---
TEST(PaperTable1, TranscribedAsPrinted) {
  // 4-3…4: [(6+3h)n + 12 + 5h]a + [(10+6h)n + 32 + 14h]m + [n + 6]d at n = 8, h = 10:
  // a = 36·8 + 12 + 50 = 350, m = 70·8 + 32 + 140 = 732, d = 8 + 6 = 14.
  EXPECT_EQ(paperTable1(Method::CubicQuarticEnds)->at(8, 10), ops(350, 732, 14));
  EXPECT_EQ(paperTable1(Method::CubicQuarticEnds)->text(),
            "[(6+3h)n+12+5h]a + [(10+6h)n+32+14h]m + [n+6]d");
  // 4-3-2(3)…4: [(7+3h)n + 14 + 2h]a + [(14+6h)n + 37 + 8h]m + [4n + 1]d:
  // a = 37·8 + 14 + 20 = 330, m = 74·8 + 37 + 80 = 709, d = 33.
  EXPECT_EQ(paperTable1(Method::OverlappedQuarticEnds)->at(8, 10), ops(330, 709, 33));
  const std::pair<Method, const char*> perSegment[] = {
      {Method::Linear, "[1a]n"},
      {Method::Cubic, "[(6+3h)a + (10+6h)m + 1d]n"},
      {Method::Overlapped, "[(7+3h)a + (14+6h)m + 4d]n"},
      {Method::Block434, "[(14+4h)a + (23+9h)m + 9d]n"},
      {Method::Block353, "[(9+4h)a + (20+9h)m + 2d]n"},
      {Method::Lspb, "[(9+2h)a + (9+3h)m + 5d]n"}};
  for (const auto& [method, text] : perSegment) EXPECT_EQ(paperTable1(method)->text(), text);
  // 3-3…3 at n = 8, h = 10: (36a + 70m + 1d)·8.
  EXPECT_EQ(paperTable1(Method::Cubic)->at(8, 10), ops(288, 560, 8));
  EXPECT_FALSE(paperTable1(Method::Bbpb));
  EXPECT_FALSE(paperTable1(Method::GlobalSpline));
}

// --- trajlab-cli cost --json ---
// cost --segments 2000000000 aborted (bad_alloc): beyond limits::kMaxCostSegments is a usage error
// naming the option, the value as written and the range.
TEST(CostCli, SegmentsBeyondTheLimitAreRefused) {
  const auto refusal = [](const std::vector<std::string>& argv) {
    const CliResult r = runCoreCli(argv);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.out, "");
    const std::string text = r.err;
    return text.substr(0, text.find('\n'));
  };
  for (const std::string n : {"2000000000", "10001", "0", "-5", "99999999999999999999999"})
    EXPECT_EQ(refusal({"cost", "--segments", n}),
              "trajlab-cli cost: --segments " + n + " is out of range: 1 to 10000");
  EXPECT_EQ(refusal({"cost", "--segments", "12x"}),
            "trajlab-cli cost: --segments 12x: expected an integer");
  EXPECT_EQ(refusal({"cost", "--h", "0"}),
            "trajlab-cli cost: --h 0 is out of range: 1 to 2147483647");
  EXPECT_EQ(refusal({"cost", "--set", "knots.segments=20000"}),
            "trajlab-cli cost: the scenario's knots.segments = 20000 is more than a cost count "
            "takes (10000): give --segments");
  const CliResult r = runCoreCli({"cost", "--json", "--segments", "10000", "--method", "linear"});
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(CostCli, JsonHasEveryMethodWithCountsFormulaAndVerdict) {
  const CliResult r = runCoreCli({"cost", "--json", "--segments", "8", "--h", "10"});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["methods"].size(), allMethods().size());
  for (const nlohmann::json& m : j["methods"]) {
    SCOPED_TRACE(m["id"].get<std::string>());
    EXPECT_EQ(m["segments"], 8);
    EXPECT_EQ(m["evaluations_per_segment"], 10);
    for (const char* part : {"planning", "evaluation"})
      for (const char* op : {"add", "mul", "div", "sqrt", "cmp"})
        EXPECT_TRUE(m["both_joints"][part][op].is_number_integer()) << part << " " << op;
    EXPECT_TRUE(m["formula"]["text"].is_string());
    for (const char* op : {"add", "mul", "div", "sqrt", "cmp"})
      for (const char* k : {"per_segment", "per_segment_per_eval", "constant", "constant_per_eval"})
        EXPECT_TRUE(m["formula"][op][k].is_number()) << op << " " << k;
    EXPECT_EQ(m["linear_in_n"], true);
    EXPECT_TRUE(m["mc68000_s"].is_number());
    EXPECT_TRUE(m["realtime"]["affordable"].is_boolean());
    EXPECT_TRUE(m["realtime"]["cpu_load"].is_number());
    const Method method = methodFromId(m["id"].get<std::string>());
    EXPECT_EQ(m["paper_formula"].is_null(), !paperTable1(method).has_value());
  }
  // The counts in the JSON are the counted ones.
  const nlohmann::json& linear = j["methods"][0];
  EXPECT_EQ(linear["id"], "linear");
  EXPECT_EQ(linear["both_joints"]["planning"]["add"], 24);
  EXPECT_EQ(linear["both_joints"]["planning"]["div"], 8);
  EXPECT_EQ(linear["both_joints"]["evaluation"]["mul"], 2 * 10 * 8);
}

}  // namespace
}  // namespace trajlab
