// Streaming: planning and sampling on-line gives the very bytes of the stored pipeline's CSV.

#include <gtest/gtest.h>

#include <sstream>

#include "common/error.h"
#include "common/resource_dir.h"
#include "io/streamed_csv.h"
#include "io/trajectory_file.h"
#include "pipeline/prepared_scenario.h"
#include "pipeline/stream_plan.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "scenario/scenario_file.h"

namespace trajlab {
namespace {

std::string batchCsv(const Scenario& scenario, Method method) {
  return trajectoryCsv(planMethod(prepare(scenario), method));
}

std::string streamedCsv(const Scenario& scenario, Method method) {
  std::ostringstream out;
  streamTrajectoryCsv(scenario, method, out, "a test", StreamOutput::Final);
  return out.str();
}

Scenario resource(const std::string& name) {
  return loadScenario(resourceDir() + "/scenarios/" + name);
}

// Every method on the paper example, byte for byte.
TEST(Stream, EqualsTheBatchCsvOnThePaperExample) {
  const Scenario paper = paperExample();
  for (const MethodInfo& info : allMethods()) {
    SCOPED_TRACE(std::string(info.id));
    const std::string batch = batchCsv(paper, info.method);
    EXPECT_EQ(streamedCsv(paper, info.method), batch);
  }
}

// Other paths and timings: an arc, taught vertices, duration and equal timing, a short servo
// period.
TEST(Stream, EqualsTheBatchCsvOnOtherScenarios) {
  std::vector<Scenario> scenarios = {resource("arc-half-circle.json"),
                                     resource("polyline-corner.json")};
  Scenario vertices = resource("polyline-corner.json");
  vertices.knots.mode = KnotSpec::Mode::Vertices;
  scenarios.push_back(vertices);
  Scenario duration = paperExample();
  duration.knots.segments = 23;
  duration.timing.mode = TimingSpec::Mode::Duration;
  duration.timing.duration = 2.5;
  duration.servoPeriod = 0.0007;
  scenarios.push_back(duration);
  Scenario equal = paperExample();
  equal.knots.segments = 11;
  equal.timing.mode = TimingSpec::Mode::Equal;
  equal.timing.segmentTime = 0.05;
  scenarios.push_back(equal);
  for (const Scenario& s : scenarios) {
    for (Method method : {Method::Linear, Method::Lspb, Method::Block434, Method::LspbOverlapped}) {
      SCOPED_TRACE(s.name + " " + std::string(methodInfo(method).id));
      EXPECT_EQ(streamedCsv(s, method), batchCsv(s, method));
    }
  }
}

TEST(Stream, ErrorsAreThoseOfThePipeline) {
  Scenario s = paperExample();
  s.knots.segments = 0;
  const auto message = [](auto&& run) {
    try {
      run();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto stream = [&] { streamPlan(s, std::nullopt, "a test", [](const Sample&) {}); };
  const auto batch = [&] { planMethod(prepare(s)); };
  EXPECT_EQ(message(stream), "knots.segments = 0 must be an integer from 1 to 1000000");
  EXPECT_EQ(message(stream), message(batch));
  s = paperExample();
  s.servoPeriod = -1;
  EXPECT_EQ(message(stream), message(batch));
  s = paperExample();
  s.timing.speed = 0;
  EXPECT_EQ(message(stream), message(batch));
  s = paperExample();
  s.knots.segments = 2;
  s.planner.method = Method::Block434;
  EXPECT_EQ(message(stream), message(batch));
}

}  // namespace
}  // namespace trajlab
