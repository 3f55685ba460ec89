// The method table, settings validation and minimum knot counts, with their exact messages.

#include <gtest/gtest.h>

#include <algorithm>

#include "common/error.h"
#include "knot_sets.h"
#include "plan/batch.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "support/error_of.h"

namespace trajlab {
namespace {

// Runs f and returns the Error message it throws ("" when it does not throw).
// The paper's 13 methods first, in its order, under its names (pinned: ids are what scenario
// files and --method name); TrajLab's extensions after them, each found by its id.
TEST(MethodTable, ThePapersMethodsComeFirstInItsOrderWithItsNames) {
  const std::vector<std::string> ids = {"linear",
                                        "cubic",
                                        "cubic-quartic-ends",
                                        "overlapped",
                                        "overlapped-quartic-ends",
                                        "block-434",
                                        "block-353",
                                        "lspb",
                                        "bbpb",
                                        "lspb+cubic",
                                        "lspb+overlapped",
                                        "linear+cubic",
                                        "linear+overlapped"};
  const std::vector<std::string> names = {"Linear interpolation",
                                          "3-3…3",
                                          "4-3…4",
                                          "3-2(3)…3",
                                          "4-3-2(3)…4",
                                          "4-3-4…",
                                          "3-5-3…",
                                          "LSPB",
                                          "BBPB",
                                          "LSPB + 3-3…3",
                                          "LSPB + 3-2(3)…3",
                                          "Linear + 3-3…3",
                                          "Linear + 3-2(3)…3"};
  const std::vector<int> minima = {1, 1, 2, 1, 2, 3, 3, 1, 1, 2, 2, 3, 3};
  const auto& all = allMethods();
  ASSERT_GT(all.size(), ids.size());
  for (size_t i = 0; i < all.size(); ++i) {
    SCOPED_TRACE(std::string(all[i].id));
    EXPECT_EQ(all[i].inPaper, i < ids.size());
    if (i < ids.size()) {
      EXPECT_EQ(all[i].id, ids[i]);
      EXPECT_EQ(all[i].name, names[i]);
      EXPECT_EQ(all[i].minSegments, minima[i]);
    }
    EXPECT_FALSE(all[i].summary.empty());
    EXPECT_EQ(methodFromId(all[i].id), all[i].method);
    EXPECT_EQ(&methodInfo(all[i].method), &all[i]);
  }
}

// An unknown id is refused with every known one, in the list's order.
TEST(MethodTable, UnknownIdListsTheKnownOnes) {
  const std::string known = methodIdList();
  EXPECT_EQ(errorOf([] { methodFromId("xyz"); }),
            "unknown planner method 'xyz' (known: " + known + ")");
  EXPECT_EQ(known.substr(0, 32), "linear, cubic, cubic-quartic-end");
  EXPECT_EQ(std::count(known.begin(), known.end(), ','),
            static_cast<long>(allMethods().size()) - 1);
}

TEST(Validate, BadSettingsNameKeyValueAndRange) {
  PlannerSettings s;
  s.blendRatio = 0.7;
  EXPECT_EQ(errorOf([&] { validate(s, 8); }), "planner.blend_ratio = 0.7 is out of range (0, 0.5]");
  s.blendRatio = 0;
  EXPECT_EQ(errorOf([&] { validate(s, 8); }), "planner.blend_ratio = 0 is out of range (0, 0.5]");
  s.blendRatio = 0.5;
  EXPECT_EQ(errorOf([&] { validate(s, 8); }), "");
  s.alpha = -1;
  EXPECT_EQ(errorOf([&] { validate(s, 8); }),
            "planner.alpha = -1 must be positive and at most 1e+06 [rad/s^2]");
  s.alpha = 0;
  EXPECT_EQ(errorOf([&] { validateSettings(s); }),
            "planner.alpha = 0 must be positive and at most 1e+06 [rad/s^2]");
  s.alpha = 3;
  s.blockSize = 0;
  EXPECT_EQ(errorOf([&] { validate(s, 8); }),
            "planner.block_size = 0 must be an integer from 1 to 1000000");
  // The planner refuses the same settings on construction.
  EXPECT_EQ(errorOf([&] { OnlinePlanner<double> planner(s); }),
            "planner.block_size = 0 must be an integer from 1 to 1000000");
}

TEST(Validate, MinimumSegmentsPerMethod) {
  for (const MethodInfo& info : allMethods()) {
    PlannerSettings s;
    s.method = info.method;
    const std::string expected = "method '" + std::string(info.id) + "' needs at least " +
                                 std::to_string(info.minSegments) + " knot segment" +
                                 (info.minSegments == 1 ? "" : "s") + ", got " +
                                 std::to_string(info.minSegments - 1);
    EXPECT_EQ(errorOf([&] { validate(s, info.minSegments - 1); }), expected);
    EXPECT_EQ(errorOf([&] { validate(s, info.minSegments); }), "");
    // Batch and on-line planning enforce it with the same words.
    const auto shape = test::shapes()[1];
    const auto tooFew = test::makeKnots(shape, std::max(info.minSegments - 1, 1), 1.0);
    const auto knots =
        info.minSegments == 1 ? std::vector<JointKnot<double>>{tooFew.front()} : tooFew;
    EXPECT_EQ(errorOf([&] { planBatch(s, knots); }), expected);
    EXPECT_EQ(errorOf([&] {
                OnlinePlanner<double> planner(s);
                for (const auto& k : knots) planner.push(k);
                planner.finish();
              }),
              expected);
    EXPECT_EQ(errorOf([&] { planBatch(s, test::makeKnots(shape, info.minSegments, 2.0)); }), "");
  }
}

TEST(Validate, ExactExamples) {
  PlannerSettings s;
  s.method = Method::Block434;
  EXPECT_EQ(errorOf([&] { validate(s, 2); }),
            "method 'block-434' needs at least 3 knot segments, got 2");
  s.method = Method::Linear;
  EXPECT_EQ(errorOf([&] { validate(s, 0); }),
            "method 'linear' needs at least 1 knot segment, got 0");
  EXPECT_EQ(errorOf([&] {
              OnlinePlanner<double> planner(s);
              planner.finish();
            }),
            "method 'linear' needs at least 1 knot segment, got 0");
}

TEST(OnlinePlannerInput, KnotTimesMustIncrease) {
  PlannerSettings s;
  s.method = Method::Cubic;
  OnlinePlanner<double> planner(s);
  planner.push({0.0, {0, 0}});
  planner.push({0.2, {1, 0}});
  planner.push({0.6, {2, 0}});
  EXPECT_EQ(errorOf([&] {
              planner.push({0.5, {3, 0}});
            }),
            "knot 3: time 0.5 s is not after the previous knot's 0.6 s");
  EXPECT_EQ(errorOf([&] {
              planner.push({0.6, {3, 0}});
            }),
            "knot 3: time 0.6 s is not after the previous knot's 0.6 s");
}

TEST(OnlinePlannerInput, GivenSegmentCountIsChecked) {
  PlannerSettings s;
  s.method = Method::Block434;
  EXPECT_EQ(errorOf([&] { OnlinePlanner<double> planner(s, 2); }),
            "method 'block-434' needs at least 3 knot segments, got 2");
  OnlinePlanner<double> planner(s, 4);
  const auto knots = test::makeKnots(test::shapes()[0], 3, 1.0);
  for (const auto& k : knots) planner.push(k);
  EXPECT_EQ(errorOf([&] { planner.finish(); }), "the planner was given 4 knot segments, got 3");
}

TEST(Method, LabelFillsInTheBlockSize) {
  PlannerSettings settings;
  settings.method = Method::SplineBlock;
  settings.blockSize = 3;
  EXPECT_EQ(methodLabel(settings), "Spline block (m = 3)");
  settings.method = Method::LspbCubic;
  EXPECT_EQ(methodLabel(settings), "LSPB + 3-3…3");
}

}  // namespace
}  // namespace trajlab
