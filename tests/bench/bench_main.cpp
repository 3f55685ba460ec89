// trajlab-bench: how fast TrajLab is on this machine, as ratios to a bare baseline and per knot.
//   Evaluate/<method>   one servo sample (2 joints, q, q̇, q̈) walking the pieces of the paper
//                       example; counter vs_horner = its time / a bare Horner cubic's, timed
//                       alternately in the same loop (target ≤ 2)
//   PlanKnot/<method>   pushing one knot into the on-line planner, steady state (target < 100 ns)
//   CompareAll/<knots>  what trajlab-cli compare does: every method planned, sampled at 1 ms and
//                       measured on-line (measureMethods); the paper example (8 segments, target
//                       < 5 ms) and taught paths of 100 … 10 000 knots (counters s_per_knot, wall,
//                       and cpu_s_per_knot, CPU of all threads; target: at 10 000 knots within
//                       1.2× of that at 100)
//   CompareStored/<knots> the same through the stored pipeline the window uses (prepare +
//                       compareMethods: every sample of every method kept for the plots)
//   CompareGrowth/<method> one method of CompareAll alone (measureMethods on this thread, the
//                       scenario prepared once), per knot at 100 and at 10 000 knots, timed
//                       alternately in the same loop: counters us_per_knot_100, us_per_knot_10000,
//                       growth (wall, 10 000 / 100) and cpu_growth (this thread's CPU time)
//   CompareGrowth/stage:<stage> the same for a stage of every method's on-line measuring, alone:
//                       prepare (prepareMeasuring: the path, its joint walk and nearest-point
//                       tree), knots (KnotStream), desired (DesiredCursor on the 1 ms grid: p_d
//                       and its joint values), geometric (SampleMeter on 3-3…3's samples: the
//                       nearest path point and the joint path there); a method's growth beyond
//                       its stages' is its planner's and sampling's
//   CompareMemory       peak RSS of trajlab-cli compare --json on the paper example with 10⁴ and
//                       10⁶ knot segments, the 14 on-line methods (counter ratio = 10⁶ / 10⁴;
//                       target within 1 ± 0.1), and all 15 (rss_all_*)
//   Sweep41             trajlab-cli sweep's work: knots.s over 41 values, all 15 methods, on the
//                       paper example (target < 1 s wall)
//   SimLoop             simulateServo (LSPB on the paper example: set-points, PD servo, MuJoCo
//                       steps, tracked metrics) and bare mj_step on the same model for as many
//                       steps, timed alternately in the same loop; counters sim_steps_s,
//                       bare_steps_s and vs_bare = sim rate / bare rate (target ≥ 0.9)
//   SimulateAll         what trajlab-cli simulate --all does on the paper example: prepare, plan
//                       every method, build the model, simulate each (target < 1 s wall)
//   StreamMemory/<knots> peak RSS of a fresh process streaming the paper example with that many
//                       knots (in-process streamPlan, and trajlab-cli plan --stream)
//   BoardStepRate/<n>, BoardPaperIsrLoad  the board firmware's step generator in simavr
//                       (board_step_rate.cpp; built when simavr and the firmware are)
// Run: ./trajlab.sh bench [--benchmark_filter=REGEX] [--benchmark_repetitions=N].

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include "common/last_resort.h"
#include "common/memory_policy.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "common/resource_dir.h"
#include "compare_growth.h"
#include "compare_scenario.h"
#include "emulator/stream_support.h"
#include "eval/evaluate_piece.h"
#include "pipeline/compare.h"
#include "pipeline/prepared_scenario.h"
#include "pipeline/stream_plan.h"
#include "plan/batch.h"
#include "plan/method.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "sim/servo_simulation.h"
#include "tune/sweep.h"

namespace trajlab {
namespace {

// --- Evaluation per sample against a bare Horner cubic ---
struct CubicBaseline {
  std::array<std::array<double, 4>, kJoints> c{{{0.1, 0.2, -0.3, 0.4}, {-0.2, 0.1, 0.5, -0.6}}};
};

// q, q̇, q̈ of a cubic per joint by Horner's rule, written out: the least work a sample can take.
inline void hornerCubic(const CubicBaseline& b, double tau, JointState& s) {
  for (int j = 0; j < kJoints; ++j) {
    const auto& c = b.c[j];
    s.q[j] = ((c[3] * tau + c[2]) * tau + c[1]) * tau + c[0];
    s.dq[j] = (3 * c[3] * tau + 2 * c[2]) * tau + c[1];
    s.ddq[j] = 6 * c[3] * tau + 2 * c[2];
  }
}

// One pass of the bare cubic over the times.
void hornerPass(const CubicBaseline& b, const std::vector<double>& times) {
  JointState s;
  for (double t : times) {
    hornerCubic(b, t, s);
    benchmark::DoNotOptimize(s);
  }
}

// Each iteration times one pass of the method's evaluation and then one of the bare cubic over the
// same times, so that the ratio holds while the shared machine's speed drifts.
void evaluateMethod(benchmark::State& state, Method method) {
  const PreparedScenario prepared = prepare(paperExample());
  PlannerSettings settings = prepared.scenario.planner;
  settings.method = method;
  const std::vector<Piece<double>> pieces = planBatch(settings, prepared.jointKnots);
  const std::vector<double>& times = prepared.reference.t;
  CubicBaseline b;
  benchmark::DoNotOptimize(b);  // coefficients from memory, as a planner's: not folded in
  using Clock = std::chrono::steady_clock;
  Clock::duration methodTime{}, hornerTime{};
  JointState s;
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    // Walk the pieces as the servo loop does: the current piece, the next when its start is due.
    size_t i = 0;
    for (double t : times) {
      while (i + 1 < pieces.size() && pieces[i + 1].t0 <= t) ++i;
      const PieceValue<double> v = evaluatePiece<double, 2>(pieces[i], t - pieces[i].t0);
      s.q = {v.q[0], v.q[1]};
      s.dq = {v.dq[0], v.dq[1]};
      s.ddq = {v.ddq[0], v.ddq[1]};
      benchmark::DoNotOptimize(s);
    }
    const Clock::time_point middle = Clock::now();
    hornerPass(b, times);
    methodTime += middle - start;
    hornerTime += Clock::now() - middle;
  }
  const double samples =
      static_cast<double>(times.size()) * static_cast<double>(state.iterations());
  state.counters["ns_per_sample"] =
      std::chrono::duration<double, std::nano>(methodTime).count() / samples;
  state.counters["horner_ns"] =
      std::chrono::duration<double, std::nano>(hornerTime).count() / samples;
  state.counters["vs_horner"] = std::chrono::duration<double>(methodTime).count() /
                                std::chrono::duration<double>(hornerTime).count();
}

// --- Planning one knot, steady state ---
void planKnot(benchmark::State& state, Method method) {
  PlannerSettings settings = paperExample().planner;
  settings.method = method;
  // The three-segment blocks plan on-line only with n known: a path longer than the run.
  const bool needsN = method == Method::Block434 || method == Method::Block353;
  OnlinePlanner<double> planner(settings, needsN ? std::optional<int>(1 << 30) : std::nullopt);
  // Joint values from a table, times 20 ms apart.
  std::vector<std::array<double, kJoints>> q(1024);
  for (size_t k = 0; k < q.size(); ++k)
    q[k] = {std::sin(0.01 * static_cast<double>(k)), std::cos(0.013 * static_cast<double>(k))};
  long k = 0;
  const auto pushOne = [&] {
    planner.push({0.02 * static_cast<double>(k), q[static_cast<size_t>(k) & 1023]});
    ++k;
    while (planner.hasPiece()) benchmark::DoNotOptimize(planner.popPiece());
  };
  for (int i = 0; i < 64; ++i) pushOne();  // past the start blocks
  for (auto _ : state) pushOne();
  state.SetItemsProcessed(state.iterations());
}

// --- Compare-all ---
// CPU time of this process, every thread [s].
double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// {knots} through the on-line pipeline (stored = false) or the stored one.
void compareAll(benchmark::State& state, bool stored) {
  const int knots = static_cast<int>(state.range(0));
  const Scenario scenario = compareScenario(knots);
  const std::vector<Method> methods = everyMethod();
  int segments = 0;
  const double cpuStart = processCpuSeconds();
  for (auto _ : state) {
    std::vector<MethodOutcome> outcomes;
    if (stored) {
      const PreparedScenario prepared = prepare(scenario);
      outcomes = compareMethods(prepared, methods);
      segments = prepared.knots.segments();
    } else {
      const OnlineScenario online = prepareMeasuring(scenario);
      outcomes = measureMethods(online, methods);
      segments = online.size.segments;
    }
    for (const MethodOutcome& o : outcomes)
      if (!o.result) state.SkipWithError(("method failed: " + o.error).c_str());
    benchmark::DoNotOptimize(outcomes);
  }
  state.counters["knots"] = segments + 1;
  // CPU time of all threads per knot: what load from other processes barely changes.
  state.counters["cpu_s_per_knot"] =
      (processCpuSeconds() - cpuStart) / static_cast<double>(state.iterations()) / (segments + 1);
  state.counters["s_per_knot"] = benchmark::Counter(
      segments + 1, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// --- Streaming to the controller ---
// The host streaming to the emulated controller in fast mode over an in-memory link, both real
// loops (each on its thread): the end-to-end time of a stream and the tick rate it sustains.
void streamToController(benchmark::State& state) {
  const bool knots = state.range(0) == 1;
  const bool minute = state.range(1) == 1;
  Scenario scenario = paperExample();
  if (minute) {
    scenario.timing.mode = TimingSpec::Mode::Duration;
    scenario.timing.duration = 60;
  }
  StreamSettings settings;
  settings.mode = knots ? StreamMode::Knots : StreamMode::Ticks;
  EmulatorOptions fast;
  fast.fast = true;
  double ticks = 0, bytes = 0;
  for (auto _ : state) {
    const StreamRun run = streamToEmulator(scenario, settings, fast);
    if (!run.report.ok) state.SkipWithError(run.report.error.c_str());
    ticks += static_cast<double>(run.job.ticks.pulses.size());
    bytes += static_cast<double>(run.report.bytesSent);
  }
  state.counters["ticks_per_s"] = benchmark::Counter(ticks, benchmark::Counter::kIsRate);
  state.counters["bytes_per_s"] = benchmark::Counter(bytes, benchmark::Counter::kIsRate);
}

// --- Simulation ---
void simLoop(benchmark::State& state) {
  const Scenario scenario = paperExample();
  const PreparedScenario prepared = prepare(scenario);
  const PlanResult plan = planMethod(prepared, Method::Lspb);
  SimModel sim(scenario);
  double simSeconds = 0, bareSeconds = 0, steps = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const SimulationResult result = simulateServo(sim, prepared, plan);
    const auto t1 = std::chrono::steady_clock::now();
    // Bare mj_step on the same model (the timestep simulateServo set), from the same start, a
    // constant torque.
    mjModel* m = sim.model();
    mjData* d = sim.data();
    mj_resetData(m, d);
    for (int j = 0; j < 2; ++j) d->qpos[sim.qposAddress(j)] = plan.samples.front().q[j];
    d->ctrl[sim.actuator(0)] = 1.0;
    for (long long k = 0; k < result.steps; ++k) mj_step(m, d);
    const auto t2 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(d->qpos[0]);
    simSeconds += std::chrono::duration<double>(t1 - t0).count();
    bareSeconds += std::chrono::duration<double>(t2 - t1).count();
    steps += static_cast<double>(result.steps);
  }
  state.counters["sim_steps_s"] = steps / simSeconds;
  state.counters["bare_steps_s"] = steps / bareSeconds;
  state.counters["vs_bare"] = bareSeconds / simSeconds;
}

void simulateAll(benchmark::State& state) {
  const Scenario scenario = paperExample();
  for (auto _ : state) {
    const PreparedScenario prepared = prepare(scenario);
    const std::vector<MethodOutcome> outcomes = compareMethods(prepared, everyMethod());
    SimModel sim(scenario);
    for (const MethodOutcome& o : outcomes) {
      if (!o.result) state.SkipWithError(("method failed: " + o.error).c_str());
      benchmark::DoNotOptimize(simulateServo(sim, prepared, *o.result));
    }
  }
}

// --- Streaming memory: a fresh process per size ---
// A child's ru_maxrss includes the RSS of the process it was forked from (Linux keeps the larger
// at exec), and this process grows over the benchmarks. So a fresh, small copy of this binary
// (--peak-rss) forks the measured command and reports its peak.
std::string selfPath() {
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

// Runs argv with standard output to /dev/null; returns its peak RSS [KiB], −1 when it failed.
long directPeakRss(const std::vector<std::string>& argv) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (!freopen("/dev/null", "w", stdout)) _exit(126);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return -1;
  return usage.ru_maxrss;
}

// Peak RSS [KiB] of argv, measured by a fresh copy of this binary.
long childPeakRss(const std::vector<std::string>& argv) {
  std::string command = "'" + selfPath() + "' --peak-rss";
  for (const std::string& a : argv) command += " '" + a + "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  long kib = -1;
  if (fscanf(pipe, "%ld", &kib) != 1) kib = -1;
  return pclose(pipe) == 0 ? kib : -1;
}

// Peak RSS of trajlab-cli compare --json on the paper example with 10⁴ and 10⁶ segments, in one
// run (s = 1, so that the million segments stay above the shortest segment time): the 14 on-line
// methods (ratio), and all 15 (global-spline holds the whole path, so it is refused beyond 10⁵
// segments and its 10⁴-segment path shows in rss_all_1e4).
void compareMemory(benchmark::State& state) {
  const std::string cli = std::filesystem::path(selfPath()).parent_path() / "trajlab-cli";
  const std::string scenario = paperExampleFile();
  std::string online;
  for (const MethodInfo& info : allMethods())
    if (info.blockSize != kWholePath) online += (online.empty() ? "" : ",") + std::string(info.id);
  // `methods` empty: all of them.
  const auto rss = [&](const std::string& segments, const std::string& methods) {
    std::vector<std::string> argv = {cli,      "compare",  scenario,
                                     "--json", "--set",    "knots.segments=" + segments,
                                     "--set",  "knots.s=1"};
    if (!methods.empty()) argv.insert(argv.end(), {"--methods", methods});
    return childPeakRss(argv);
  };
  long small = 0, large = 0, allSmall = 0, allLarge = 0;
  for (auto _ : state) {
    small = rss("10000", online);
    large = rss("1000000", online);
    allSmall = rss("10000", "");
    allLarge = rss("1000000", "");
  }
  if (std::min({small, large, allSmall, allLarge}) < 0)
    state.SkipWithError("trajlab-cli compare failed");
  state.counters["rss_1e4_KiB"] = static_cast<double>(small);
  state.counters["rss_1e6_KiB"] = static_cast<double>(large);
  state.counters["ratio"] = static_cast<double>(large) / static_cast<double>(small);
  state.counters["rss_all_1e4_KiB"] = static_cast<double>(allSmall);
  state.counters["rss_all_1e6_KiB"] = static_cast<double>(allLarge);
}

// --- Sweep ---
// knots.s from 1 to 5 in 41 values, all 15 methods, on the paper example.
void sweep41(benchmark::State& state) {
  const SweepSpec spec{"knots.s", 1, 5, 41, everyMethod()};
  for (auto _ : state) {
    const SweepResult result = sweep(paperExample(), "paper example", spec);
    benchmark::DoNotOptimize(result);
  }
}

void streamMemory(benchmark::State& state) {
  const std::string knots = std::to_string(state.range(0));
  const std::string cli = std::filesystem::path(selfPath()).parent_path() / "trajlab-cli";
  const std::string scenario = paperExampleFile();
  long inProcess = 0, viaCli = 0;
  for (auto _ : state) {
    inProcess = childPeakRss({selfPath(), "--stream-child", knots});
    viaCli = std::filesystem::exists(cli)
                 ? childPeakRss({cli, "plan", scenario, "--stream", "--out", "-", "--set",
                                 "knots.segments=" + knots})
                 : -1;
  }
  if (inProcess < 0) state.SkipWithError("the streaming child failed");
  state.counters["stream_rss_KiB"] = static_cast<double>(inProcess);
  state.counters["cli_rss_KiB"] = static_cast<double>(viaCli);
}

// The child: stream the paper example with n segments, discarding the samples.
int streamChild(int segments) {
  Scenario s = paperExample();
  s.knots.segments = segments;
  double sum = 0;
  streamPlan(s, std::nullopt, "the benchmark", [&](const Sample& sample) { sum += sample.q[0]; });
  return std::isfinite(sum) ? 0 : 1;
}

void registerAll() {
  for (const MethodInfo& info : allMethods()) {
    benchmark::RegisterBenchmark(("Evaluate/" + std::string(info.id)).c_str(), evaluateMethod,
                                 info.method);
  }
  benchmark::RegisterBenchmark("Evaluate/bare-horner-cubic", [](benchmark::State& state) {
    const std::vector<double> times = prepare(paperExample()).reference.t;
    CubicBaseline b;
    benchmark::DoNotOptimize(b);
    for (auto _ : state) hornerPass(b, times);
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(times.size()));
  });
  for (const MethodInfo& info : allMethods()) {
    if (info.blockSize == kWholePath) continue;  // holds the path: not an on-line method
    benchmark::RegisterBenchmark(("PlanKnot/" + std::string(info.id)).c_str(), planKnot,
                                 info.method);
  }
  // Wall time (the methods run on one worker per core); at least 3 runs, so that the first run's
  // page faults on fresh sample memory do not dominate the 10 000-knot figure.
  for (const bool stored : {false, true})
    benchmark::RegisterBenchmark(stored ? "CompareStored" : "CompareAll", compareAll, stored)
        ->Arg(0)
        ->Arg(100)
        ->Arg(1000)
        ->Arg(10000)
        ->UseRealTime()
        ->MinTime(2.0)
        ->Unit(benchmark::kMillisecond);
  registerCompareGrowth();
  benchmark::RegisterBenchmark("CompareMemory", compareMemory)
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Sweep41", sweep41)
      ->UseRealTime()
      ->MinTime(2.0)
      ->Unit(benchmark::kMillisecond);
  // {mode: 0 ticks, 1 knots} × {0: the paper example, 1: one minute}; wall time (two threads).
  benchmark::RegisterBenchmark("StreamToController", streamToController)
      ->ArgsProduct({{0, 1}, {0, 1}})
      ->ArgNames({"knots", "minute"})
      ->UseRealTime()
      ->MinTime(1.0)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("SimLoop", simLoop)->MinTime(2.0)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("SimulateAll", simulateAll)
      ->UseRealTime()
      ->MinTime(2.0)
      ->Unit(benchmark::kMillisecond);
  // 10³ and 10⁶ knots (limits::kMaxSegments, the most a scenario may have): flat means alike.
  benchmark::RegisterBenchmark("StreamMemory", streamMemory)
      ->Arg(1000)
      ->Arg(1000000)
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace
}  // namespace trajlab

int main(int argc, char** argv) {
  return trajlab::runWithLastResort("trajlab-bench", std::cerr, [&] {
    if (argc == 3 && std::strcmp(argv[1], "--stream-child") == 0)
      return trajlab::streamChild(std::atoi(argv[2]));
    if (argc > 2 && std::strcmp(argv[1], "--peak-rss") == 0) {
      std::printf("%ld\n", trajlab::directPeakRss(std::vector<std::string>(argv + 2, argv + argc)));
      return 0;
    }
    trajlab::keepFreedMemory();  // as the programs do
    trajlab::registerAll();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  });
}
