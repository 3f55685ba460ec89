// Results with NaN or infinity are never written: the trajectory and comparison writers refuse
// them naming the method, the column and the time, and write nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "common/error.h"
#include "io/comparison_file.h"
#include "io/trajectory_file.h"
#include "pipeline/compare.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method.h"
#include "support/error_of.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const PreparedScenario& paper() {
  static const PreparedScenario prepared = prepare(paperExample());
  return prepared;
}

TEST(FiniteOutput, TrajectoryWithNaNIsNotWrittenAsCsvOrJson) {
  PlanResult result = planMethod(paper(), Method::Lspb);
  result.samples[5].dq[1] = kNaN;  // t = 5 ms
  const std::string expected =
      "lspb: dq2 = nan at t = 0.005 s is not finite; TrajLab writes "
      "finite numbers only";
  EXPECT_EQ(errorOf([&] { trajectoryCsv(result); }), expected);
  EXPECT_EQ(errorOf([&] { trajectoryJson(paper(), result); }), expected);
  const TestFolder folder;
  EXPECT_EQ(errorOf([&] { saveTrajectory(folder.file("t.csv"), paper(), result); }), expected);
  EXPECT_EQ(errorOf([&] { saveTrajectory(folder.file("t.json"), paper(), result); }), expected);
  EXPECT_TRUE(folder.names().empty());
}

TEST(FiniteOutput, InfiniteTimeIsNamedWithoutATime) {
  PlanResult result = planMethod(paper(), Method::Linear);
  result.samples.back().t = kInf;
  EXPECT_EQ(errorOf([&] { trajectoryCsv(result); }),
            "linear: t = inf is not finite; TrajLab writes finite numbers only");
}

TEST(FiniteOutput, TrajectoryJsonRefusesANonFiniteKnotOrCoefficient) {
  const PlanResult result = planMethod(paper(), Method::Cubic);
  PreparedScenario prepared = paper();
  prepared.knots.point[3].x() = -kInf;
  EXPECT_EQ(errorOf([&] { trajectoryJson(prepared, result); }),
            "cubic: knots[3].x = -inf is not finite; TrajLab writes finite numbers only");

  std::vector<Piece<double>> pieces = result.trajectory.pieces();
  pieces[2].c[0][1] = kNaN;
  PlanResult broken = result;
  broken.trajectory = Trajectory(pieces);
  EXPECT_EQ(errorOf([&] { trajectoryJson(paper(), broken); }),
            "cubic: pieces[2].coefficients[0][1] = nan is not finite; TrajLab writes finite "
            "numbers only");
}

TEST(FiniteOutput, ComparisonWithNaNIsNotWrittenAsJsonOrCsv) {
  std::vector<MethodOutcome> outcomes = compareMethods(paper(), {Method::Linear, Method::Lspb});
  ASSERT_TRUE(outcomes[1].result);
  outcomes[1].result->metrics.joints[1].maxAcc = kNaN;
  const std::string expected =
      "lspb: joints[1].max_acc_deg_s2 = nan is not finite; TrajLab writes finite numbers only";
  EXPECT_EQ(errorOf([&] { comparisonJson(outcomes); }), expected);
  EXPECT_EQ(errorOf([&] { comparisonCsv(outcomes); }), expected);
  const TestFolder folder;
  EXPECT_EQ(errorOf([&] { saveComparison(folder.file("c.json"), outcomes); }), expected);
  EXPECT_EQ(errorOf([&] { saveComparison(folder.file("c.csv"), outcomes); }), expected);
  EXPECT_TRUE(folder.names().empty());
}

}  // namespace
}  // namespace trajlab
