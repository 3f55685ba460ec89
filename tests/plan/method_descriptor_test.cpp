// The method descriptors: every one complete and consistent, and the wire codes pinned (a
// controller and a recorded stream keep them forever).

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "link/messages.h"
#include "link/method_code.h"
#include "metrics/paper_table2.h"
#include "plan/method_info.h"
#include "plan/online_planner.h"
#include "plan/planner_settings.h"
#include "teach/method_explanation.h"

namespace trajlab {
namespace {

TEST(MethodDescriptor, WireCodesArePinned) {
  const std::map<std::string_view, int> codes = {{"linear", 1},
                                                 {"cubic", 2},
                                                 {"cubic-quartic-ends", 3},
                                                 {"overlapped", 4},
                                                 {"overlapped-quartic-ends", 5},
                                                 {"block-434", 6},
                                                 {"block-353", 7},
                                                 {"lspb", 8},
                                                 {"bbpb", 9},
                                                 {"lspb+cubic", 10},
                                                 {"lspb+overlapped", 11},
                                                 {"linear+cubic", 12},
                                                 {"linear+overlapped", 13},
                                                 {"spline-block", 14},
                                                 {"global-spline", 0}};
  ASSERT_EQ(allMethods().size(), codes.size());
  for (const MethodInfo& info : allMethods()) {
    ASSERT_TRUE(codes.count(info.id)) << info.id;
    EXPECT_EQ(info.wireCode, codes.at(info.id)) << info.id;
  }
  // The largest code is the pinned list's (no count of methods written down).
  int largest = 0;
  for (const auto& [id, code] : codes) largest = std::max(largest, code);
  EXPECT_EQ(maxMethodCode(), largest);
}

TEST(MethodDescriptor, WireCodesAreUniqueAndRoundTrip) {
  std::set<int> seen;
  int largest = 0;
  for (const MethodInfo& info : allMethods()) {
    ASSERT_GE(info.wireCode, 0) << info.id;
    ASSERT_LE(info.wireCode, 255) << info.id;
    largest = std::max(largest, info.wireCode);
    if (info.wireCode == 0) {
      EXPECT_EQ(methodCode(info.method), std::nullopt) << info.id;
      continue;
    }
    EXPECT_TRUE(seen.insert(info.wireCode).second) << info.id << " reuses " << info.wireCode;
    EXPECT_EQ(methodCode(info.method), info.wireCode) << info.id;
    EXPECT_EQ(methodOfCode(static_cast<std::uint8_t>(info.wireCode)), info.method) << info.id;
  }
  EXPECT_EQ(maxMethodCode(), largest);
  EXPECT_EQ(methodOfCode(0), std::nullopt);
  EXPECT_EQ(methodOfCode(static_cast<std::uint8_t>(largest + 1)), std::nullopt);
}

TEST(MethodDescriptor, EveryDescriptorIsComplete) {
  std::set<std::string_view> ids, names;
  std::set<std::uint32_t> colors;
  std::set<Method> methods;
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    EXPECT_TRUE(methods.insert(info.method).second);
    EXPECT_FALSE(info.id.empty());
    EXPECT_FALSE(info.name.empty());
    EXPECT_FALSE(info.summary.empty());
    EXPECT_TRUE(ids.insert(info.id).second);
    EXPECT_TRUE(names.insert(info.name).second);
    EXPECT_GE(info.minSegments, 1);
    // A colour of its own, so that overlaid plans can be told apart.
    EXPECT_LE(info.color, 0xffffffu);
    EXPECT_TRUE(colors.insert(info.color).second);
    // The planner rule.
    EXPECT_GE(info.lookahead, 0);
    EXPECT_TRUE(info.blockSize >= 1 || info.blockSize == kWholePath || info.tunesBlockSize());
    if (info.tunesBlockSize()) {
      EXPECT_NE(info.name.find("(m)"), std::string_view::npos);
    }
    if (info.blockSize == kWholePath) {
      EXPECT_EQ(info.wireCode, 0) << "offline, not streamable";
    }
    // The tunables: a blend ratio where the method plans an LSPB with a ratio it does not fix,
    // alpha for the LSPB ends only.
    const bool lspbSegments = info.family == PlannerFamily::Lspb;
    EXPECT_EQ(info.tunables.blendRatio,
              (lspbSegments && !info.fixedBlendRatio) || info.ends == EndRule::Lspb);
    EXPECT_EQ(info.tunables.alpha, info.ends == EndRule::Lspb);
    if (info.fixedBlendRatio) {
      EXPECT_TRUE(lspbSegments);
      EXPECT_EQ(*info.fixedBlendRatio, 0.5) << "the planner's message says half a segment";
    }
    // The paper's rows: Table 2 for every method of the paper, none for the extensions.
    EXPECT_EQ(info.paperTable2.has_value(), info.inPaper);
    EXPECT_EQ(paperTable2(info.method).has_value(), info.inPaper);
    if (!info.inPaper) {
      EXPECT_FALSE(info.paperTable1);
    }
    // The explanation, with the planner's look-ahead.
    const MethodExplanation& text = explain(info.method);
    EXPECT_FALSE(text.summary.empty());
    EXPECT_FALSE(text.segments.empty());
    EXPECT_FALSE(text.equations.empty());
    EXPECT_EQ(text.lookaheadKnots, info.lookahead);
  }
}

TEST(MethodDescriptor, ThePlannerReadsItsDescriptor) {
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    PlannerSettings settings;
    settings.method = info.method;
    settings.blockSize = 5;
    const OnlinePlanner<double> planner(settings);
    EXPECT_EQ(planner.lookahead(), info.lookahead);
    EXPECT_EQ(planner.blockSize(), info.tunesBlockSize() ? 5 : info.blockSize);
  }
}

}  // namespace
}  // namespace trajlab
