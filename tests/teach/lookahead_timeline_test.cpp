// core/teach LookaheadTimeline: the on-line planner knot by knot on the paper's example. The
// received knots agree with the planner's look-ahead as the explanations state it, grow with t,
// and the pieces are the batch plan's.

#include "teach/lookahead_timeline.h"

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/resource_dir.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/batch.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "scenario/scenario_file.h"
#include "teach/method_explanation.h"

namespace trajlab {
namespace {

const PreparedScenario& paper() {
  static const PreparedScenario p = prepare(loadScenario(paperExampleFile()));
  return p;
}

PlannerSettings settingsFor(Method method, int blockSize = 2) {
  PlannerSettings s = paper().scenario.planner;
  s.method = method;
  s.blockSize = blockSize;
  return s;
}

// The middle of knot segment i of the paper's example [s].
double midSegment(int i) {
  const auto& t = paper().knots.time;
  return 0.5 * (t[i] + t[i + 1]);
}

const Method kMethods[] = {
    Method::Linear,      Method::Lspb,         Method::Cubic,
    Method::Overlapped,  Method::LinearCubic,  Method::LinearOverlapped,
    Method::LspbCubic,   Method::Block434,     Method::CubicQuarticEnds,
    Method::SplineBlock, Method::GlobalSpline, Method::OverlappedQuarticEnds};

TEST(LookaheadTimeline, PiecesAreTheBatchPlans) {
  for (const Method m : kMethods) {
    SCOPED_TRACE(std::string(methodInfo(m).id));
    const PlannerSettings settings = settingsFor(m, 3);
    const LookaheadTimeline timeline(settings, paper().jointKnots);
    const std::vector<Piece<double>> batch = planBatch(settings, paper().jointKnots);
    ASSERT_EQ(timeline.pieces().size(), batch.size());
    for (size_t i = 0; i < batch.size(); ++i) {
      const TimelinePiece& p = timeline.pieces()[i];
      EXPECT_EQ(p.t0, batch[i].t0);
      EXPECT_EQ(p.duration, batch[i].duration);
      EXPECT_EQ(p.degree, batch[i].degree);
      EXPECT_EQ(p.segment, batch[i].segment);
      EXPECT_EQ(p.block, batch[i].block);
      EXPECT_EQ(p.coefficients, 2 * (batch[i].degree + 1));
    }
  }
}

// A block's pieces come out once its window's last knot and the look-ahead beyond it are in, and
// never before the piece's own end knot: the explanation's number bounds what the planner waits
// for. The window of a block starting at segment b ends at P_{b + blockSize} (the whole path for
// global-spline).
TEST(LookaheadTimeline, ReceivedKnotsAgreeWithTheExplainedLookahead) {
  const int n = static_cast<int>(paper().jointKnots.size()) - 1;
  for (const Method m : kMethods) {
    SCOPED_TRACE(std::string(methodInfo(m).id));
    const LookaheadTimeline timeline(settingsFor(m), paper().jointKnots);
    EXPECT_EQ(timeline.lookahead(), explain(m).lookaheadKnots);
    EXPECT_EQ(timeline.knotCount(), n + 1);
    int blockStart = 0, block = -1;
    for (const TimelinePiece& p : timeline.pieces()) {
      if (p.block != block) blockStart = p.segment, block = p.block;
      const int windowEnd =
          timeline.blockSize() == 0 ? n : std::min(n, blockStart + timeline.blockSize());
      const int lastPushed = p.knotsReceived - 1;
      EXPECT_GE(lastPushed, p.segment + 1) << "piece of segment " << p.segment;
      EXPECT_LE(lastPushed, windowEnd + timeline.lookahead()) << "piece of segment " << p.segment;
    }
  }
}

TEST(LookaheadTimeline, ExactWindowsOnThePaperExample) {
  // Linear: segment i comes out with P_{i+1}; nothing is waited for.
  const LookaheadTimeline linear(settingsFor(Method::Linear), paper().jointKnots);
  LookaheadState s = linear.at(midSegment(3));
  EXPECT_EQ(s.knotsReceived, 5);
  EXPECT_EQ(s.piece, 3);
  EXPECT_EQ(s.piecesFixed, 4);
  EXPECT_EQ(s.windowKnots, 2);  // planned from P_3, P_4
  EXPECT_EQ(s.windowFirstKnot, 3);
  EXPECT_EQ(s.heldKnots, 1);  // keeps only P_4, the next segment's start
  EXPECT_EQ(s.keptCoefficients, 4);

  // 3-3…3: the block P_0P_2 needs P_3 (1 knot of look-ahead), planned from P_0…P_3; then it keeps
  // P_2, P_3 and the block's two cubics of both joints: 16 coefficients.
  const LookaheadTimeline cubic(settingsFor(Method::Cubic), paper().jointKnots);
  s = cubic.at(midSegment(0));
  EXPECT_EQ(s.knotsReceived, 4);
  EXPECT_EQ(s.block, 0);
  EXPECT_EQ(s.piecesFixed, 2);
  EXPECT_EQ(s.windowKnots, 4);
  EXPECT_EQ(s.windowFirstKnot, 0);
  EXPECT_EQ(s.heldKnots, 2);
  EXPECT_EQ(s.heldFirstKnot, 2);
  EXPECT_EQ(s.keptCoefficients, 16);
  EXPECT_EQ(s.bytes, 2 * static_cast<long>(sizeof(HeldKnot<double>)) + 16 * 8);
  // In the block's second segment one cubic is left to execute.
  s = cubic.at(midSegment(1));
  EXPECT_EQ(s.knotsReceived, 4);
  EXPECT_EQ(s.piece, 1);
  EXPECT_EQ(s.keptCoefficients, 8);
  s = cubic.at(midSegment(2));
  EXPECT_EQ(s.knotsReceived, 6);
  EXPECT_EQ(s.block, 1);
  EXPECT_EQ(s.windowFirstKnot, 2);  // P_2…P_5

  // 3-2(3)…3: the cubic P_iP_{i+1} comes out with its window's quadratic end P_{i+2}.
  const LookaheadTimeline overlapped(settingsFor(Method::Overlapped), paper().jointKnots);
  EXPECT_EQ(overlapped.at(midSegment(0)).knotsReceived, 3);
  EXPECT_EQ(overlapped.at(midSegment(4)).knotsReceived, 7);

  // LSPB: v_{i+1} by eq. 11 needs P_{i+2}; a segment is three pieces (2 + 1 + 2 degrees).
  const LookaheadTimeline lspb(settingsFor(Method::Lspb), paper().jointKnots);
  s = lspb.at(paper().knots.time[0]);
  EXPECT_EQ(s.knotsReceived, 3);
  EXPECT_EQ(s.piecesFixed, 3);
  EXPECT_EQ(s.keptCoefficients, 2 * (3 + 2 + 3));

  // Global spline: nothing before the last knot (offline); planned from all 9, it keeps P_8.
  const LookaheadTimeline global(settingsFor(Method::GlobalSpline), paper().jointKnots);
  s = global.at(midSegment(0));
  EXPECT_EQ(s.knotsReceived, 9);
  EXPECT_EQ(s.piecesFixed, 8);
  EXPECT_EQ(s.windowKnots, 9);
  EXPECT_EQ(s.heldKnots, 1);
}

TEST(LookaheadTimeline, MonotoneInTime) {
  const auto& time = paper().knots.time;
  for (const Method m : kMethods) {
    SCOPED_TRACE(std::string(methodInfo(m).id));
    const LookaheadTimeline timeline(settingsFor(m), paper().jointKnots);
    LookaheadState last = timeline.at(time.front() - 1);  // clamped to the start
    EXPECT_EQ(last.piece, 0);
    for (int i = 0; i <= 1000; ++i) {
      const double t = time.front() + (time.back() - time.front()) * i / 1000.0;
      const LookaheadState s = timeline.at(t);
      EXPECT_GE(s.knotsReceived, last.knotsReceived) << "t = " << t;
      EXPECT_GE(s.piece, last.piece) << "t = " << t;
      EXPECT_GE(s.piecesFixed, last.piecesFixed) << "t = " << t;
      EXPECT_GT(s.piecesFixed, s.piece) << "t = " << t;  // the executing piece exists
      EXPECT_GE(s.heldFirstKnot, 0);
      EXPECT_EQ(s.heldFirstKnot + s.heldKnots, s.knotsReceived);  // the newest knots are held
      EXPECT_GE(s.windowFirstKnot, 0);
      EXPECT_LE(s.windowFirstKnot, s.heldFirstKnot);  // planning drops knots, never adds
      EXPECT_LE(s.windowFirstKnot, s.segment);  // the executing piece's knots were in the window
      last = s;
    }
    EXPECT_EQ(last.knotsReceived, timeline.knotCount());
    EXPECT_EQ(last.piece, static_cast<int>(timeline.pieces().size()) - 1);
    EXPECT_EQ(timeline.at(time.back() + 1).piece, last.piece);  // clamped to the end
  }
}

TEST(LookaheadTimeline, BadInputIsRefusedAsThePlannerRefusesIt) {
  std::vector<JointKnot<double>> knots = paper().jointKnots;
  knots[3].t = knots[2].t;
  try {
    LookaheadTimeline(settingsFor(Method::Cubic), knots);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("knot 3: time"), std::string::npos) << e.what();
  }
  const std::vector<JointKnot<double>> two(paper().jointKnots.begin(),
                                           paper().jointKnots.begin() + 3);
  try {
    LookaheadTimeline(settingsFor(Method::Block434), two);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs at least 3 knot segments, got 2"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(LookaheadTimeline(settingsFor(Method::Linear), {}), Error);
}

}  // namespace
}  // namespace trajlab
