// core/teach: every method is explained, and the explanation agrees with the planner.

#include "teach/method_explanation.h"

#include <gtest/gtest.h>

#include "plan/method.h"
#include "plan/method_info.h"
#include "plan/online_planner.h"
#include "plan/planner_settings.h"

namespace trajlab {
namespace {

int plannerLookahead(Method method) {
  PlannerSettings settings;
  settings.method = method;
  return OnlinePlanner<double>(settings).lookahead();
}

TEST(MethodExplanation, EveryMethodHasOne) {
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    const MethodExplanation& e = explain(info.method);
    EXPECT_FALSE(e.summary.empty());
    EXPECT_FALSE(e.segments.empty());
    for (const std::string& s : e.segments) EXPECT_FALSE(s.empty());
    EXPECT_FALSE(e.boundaryConditions.empty());
    EXPECT_FALSE(e.continuity.empty());
    EXPECT_FALSE(e.lookaheadWhy.empty());
    EXPECT_FALSE(e.equations.empty());
    for (const Equation& eq : e.equations) {
      EXPECT_FALSE(eq.name.empty());
      EXPECT_FALSE(eq.text.empty());
    }
    EXPECT_FALSE(e.paperFinding.empty());
  }
}

TEST(MethodExplanation, LookaheadIsThePlannersAndTheTextSaysIt) {
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    const MethodExplanation& e = explain(info.method);
    EXPECT_EQ(e.lookaheadKnots, plannerLookahead(info.method));
    EXPECT_EQ(e.lookaheadWhy.rfind(std::to_string(e.lookaheadKnots) + " knot", 0), 0u)
        << e.lookaheadWhy;
  }
  // The numbers the planner's header documents.
  EXPECT_EQ(explain(Method::Linear).lookaheadKnots, 0);
  EXPECT_EQ(explain(Method::Cubic).lookaheadKnots, 1);
  EXPECT_EQ(explain(Method::LinearCubic).lookaheadKnots, 2);
}

TEST(MethodExplanation, ExtensionsSayTheyAreNotInThePaper) {
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    const bool says = explain(info.method).summary.find("not in the paper") != std::string::npos;
    EXPECT_EQ(says, !info.inPaper);
  }
}

TEST(MethodExplanation, MisprintsThePaperNotesName) {
  // paper-notes names misprints in eqs. 8–9/13 (T·v), 10, 14 and 15–17.
  const auto mentions = [](Method m, const std::string& what) {
    for (const std::string& s : explain(m).misprints)
      if (s.find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(mentions(Method::Lspb, "Eq. 17"));
  EXPECT_TRUE(mentions(Method::Bbpb, "Eqs. 15–17"));
  EXPECT_TRUE(mentions(Method::Cubic, "Eq. 10"));
  EXPECT_TRUE(mentions(Method::Overlapped, "Eq. 14"));
  EXPECT_TRUE(mentions(Method::LinearOverlapped, "Eq. 14"));
  EXPECT_TRUE(mentions(Method::LspbCubic, "Eq. 17"));
  // Lines and the three-segment blocks use no misprinted equation.
  EXPECT_TRUE(explain(Method::Linear).misprints.empty());
  EXPECT_TRUE(explain(Method::Block434).misprints.empty());
}

TEST(MethodExplanation, ThreeSegmentBlocksSayTheAccelerationStaysContinuous) {
  for (Method m : {Method::Block434, Method::Block353})
    EXPECT_NE(explain(m).continuity.find("although the paper says continuity is lost"),
              std::string::npos);
}

}  // namespace
}  // namespace trajlab
