#include "compare_growth.h"

#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "compare_scenario.h"
#include "knots/desired_cursor.h"
#include "knots/knot_stream.h"
#include "metrics/metrics_meter.h"
#include "pipeline/compare.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method_info.h"
#include "pipeline/online_scenario.h"

namespace trajlab {
namespace {

// --- Per knot at 100 and at 10 000 knots ---
// CPU time of this thread [s].
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The knot counts compared; the smaller one's work runs kGrowthKnots[1] / kGrowthKnots[0] times
// per iteration, so that both take about as long.
constexpr std::array<int, 2> kGrowthKnots{100, 10000};

// Each iteration runs work(0) (the 100-knot scenario's) 100 times, then work(1) (the
// 10 000-knot one's) once, timing both, so that their ratio holds while the shared machine's speed
// drifts. Counters: wall time per knot at each size, growth = the 10 000-knot one / the 100-knot
// one, and cpu_growth the same in this thread's CPU time (which other processes' load barely
// changes).
template <class Work>
void perKnotGrowth(benchmark::State& state, Work&& work) {
  using Clock = std::chrono::steady_clock;
  std::array<double, 2> wall{}, cpu{};
  for (auto _ : state) {
    for (size_t size = 0; size < kGrowthKnots.size(); ++size) {
      const int runs = kGrowthKnots.back() / kGrowthKnots[size];
      const Clock::time_point start = Clock::now();
      const double cpuStart = threadCpuSeconds();
      for (int r = 0; r < runs; ++r) work(size);
      cpu[size] += threadCpuSeconds() - cpuStart;
      wall[size] += std::chrono::duration<double>(Clock::now() - start).count();
    }
  }
  // Every iteration handled kGrowthKnots.back() knots at each size.
  const double knots =
      static_cast<double>(kGrowthKnots.back()) * static_cast<double>(state.iterations());
  for (size_t size = 0; size < kGrowthKnots.size(); ++size)
    state.counters["us_per_knot_" + std::to_string(kGrowthKnots[size])] = 1e6 * wall[size] / knots;
  state.counters["growth"] = wall[1] / wall[0];
  state.counters["cpu_growth"] = cpu[1] / cpu[0];
}

// One method measured on-line on the taught waves (CompareAll's scenarios), each prepared once.
void methodGrowth(benchmark::State& state, Method method) {
  std::vector<OnlineScenario> online;
  for (const int knots : kGrowthKnots) online.push_back(prepareMeasuring(compareScenario(knots)));
  perKnotGrowth(state, [&](size_t size) {
    const std::vector<MethodOutcome> outcomes = measureMethods(online[size], {method});
    if (!outcomes.front().result)
      state.SkipWithError(("method failed: " + outcomes.front().error).c_str());
    benchmark::DoNotOptimize(outcomes);
  });
}

// The stages of measuring a method on-line that look into the path (each as measureMethods runs
// it, on the same scenarios).
enum class Stage { Prepare, Knots, Desired, Geometric };

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::Prepare:
      return "prepare";
    case Stage::Knots:
      return "knots";
    case Stage::Desired:
      return "desired";
    case Stage::Geometric:
      return "geometric";
  }
  return "";
}

// One scenario's inputs to the stages, made before timing: the scenario as measureMethods gets
// it, and stored (prepare: its knots, servo grid and desired joint values), with the samples of its
// own method (3-3…3) that the geometric error is measured on.
struct StageInput {
  OnlineScenario online;
  PreparedScenario prepared;
  PlanResult plan;
};

StageInput stageInput(int knots) {
  const Scenario scenario = compareScenario(knots);
  PreparedScenario prepared = prepare(scenario);
  PlanResult plan = planMethod(prepared);
  return {prepareMeasuring(scenario), std::move(prepared), std::move(plan)};
}

void stageGrowth(benchmark::State& state, Stage stage) {
  std::vector<StageInput> inputs;
  for (const int knots : kGrowthKnots) inputs.push_back(stageInput(knots));
  perKnotGrowth(state, [&](size_t size) {
    const StageInput& in = inputs[size];
    const Scenario& s = in.online.scenario;
    switch (stage) {
      case Stage::Prepare:
        benchmark::DoNotOptimize(prepareMeasuring(compareScenario(kGrowthKnots[size])));
        break;
      case Stage::Knots: {
        KnotStream stream(in.online.jointPath, s.knots, s.timing);
        while (!stream.done()) benchmark::DoNotOptimize(stream.next());
        break;
      }
      case Stage::Desired: {
        // Knots added as the pipeline adds them: each before the grid times it covers.
        const KnotSet& knots = in.prepared.knots;
        const std::vector<double>& grid = in.prepared.reference.t;
        DesiredCursor desired(in.online.jointPath);
        size_t i = 0;
        for (size_t k = 0; k < knots.time.size(); ++k) {
          desired.addKnot(knots.time[k], knots.arcLength[k]);
          for (; i < grid.size() && grid[i] <= knots.time[k]; ++i)
            benchmark::DoNotOptimize(desired.at(grid[i]));
        }
        break;
      }
      case Stage::Geometric: {
        SampleMeter meter(in.online.jointPath);
        const std::vector<Sample>& samples = in.plan.samples;
        for (size_t i = 0; i < samples.size(); ++i)
          meter.add(samples[i], in.prepared.reference.q[i]);
        Metrics m;
        meter.finishInto(m);
        benchmark::DoNotOptimize(m);
        break;
      }
    }
  });
}

}  // namespace

void registerCompareGrowth() {
  // One method alone (the global spline included: it holds the path), then the stages.
  for (const MethodInfo& info : allMethods())
    benchmark::RegisterBenchmark(("CompareGrowth/" + std::string(info.id)).c_str(), methodGrowth,
                                 info.method)
        ->MinTime(1.0)
        ->Unit(benchmark::kMillisecond);
  for (const Stage stage : {Stage::Prepare, Stage::Knots, Stage::Desired, Stage::Geometric})
    benchmark::RegisterBenchmark(("CompareGrowth/stage:" + std::string(stageName(stage))).c_str(),
                                 stageGrowth, stage)
        ->MinTime(1.0)
        ->Unit(benchmark::kMillisecond);
}

}  // namespace trajlab
