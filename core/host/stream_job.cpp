#include "host/stream_job.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "joint_path/joint_path.h"
#include "knots/knot_set.h"
#include "link/method_code.h"
#include "pipeline/knots_for_accuracy.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "pipeline/stream_plan.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "robot/scara.h"

namespace trajlab {

namespace {

std::array<AxisLimit, kAxes> limitsOf(const Hello& hello) {
  return {AxisLimit{hello.axes[0].maxPulseRate, hello.axes[0].maxPulseAccel},
          AxisLimit{hello.axes[1].maxPulseRate, hello.axes[1].maxPulseAccel}};
}

std::array<double, kAxes> resolutionOf(const Hello& hello) {
  return {hello.axes[0].pulsesPerRad, hello.axes[1].pulsesPerRad};
}

// The CONFIG every job shares: the axes at the stream's start, within the controller's limits.
Config baseConfig(StreamMode mode, const TickStream& ticks, const Hello& hello,
                  std::uint32_t linkTimeoutMs) {
  Config config;
  config.mode = mode;
  config.linkTimeoutMs = linkTimeoutMs;
  for (std::size_t i = 0; i < kAxes; ++i) {
    if (std::llabs(ticks.startPulses[i]) > 2147483647)
      throw Error("cannot stream: axis " + std::to_string(i + 1) + " starts at " +
                  std::to_string(ticks.startPulses[i]) + " pulses, beyond an i32 encoder count");
    config.axes[i] = {static_cast<std::int32_t>(ticks.startPulses[i]), hello.axes[i].maxPulseRate,
                      hello.axes[i].maxPulseAccel};
  }
  return config;
}

// A plan the controller's resolution rounds to no pulse at all would stream nothing and end
// "ok": refused, naming what HELLO announced.
void requireMotion(const TickStream& ticks) {
  for (const auto& period : ticks.pulses)
    if (period[0] != 0 || period[1] != 0) return;
  throw Error("cannot stream: at the controller's pulses_per_rad (HELLO: " +
              fmt(ticks.pulsesPerRad[0]) + ", " + fmt(ticks.pulsesPerRad[1]) +
              ") every period of the plan rounds to 0 pulses on both axes: a stream must move "
              "the axes by at least one pulse");
}

}  // namespace

StreamJob makeStreamJob(const Scenario& given, const StreamSettings& settings, const Hello& hello) {
  const Method method = settings.method.value_or(given.planner.method);
  const std::optional<std::uint8_t> code = methodCode(method);
  if (!code)
    throw Error("cannot stream: method '" + std::string(methodInfo(method).id) +
                "' is off-line (it needs the whole path): a controller cannot run it");
  // A deviation spec becomes the Segments spec it asks for, once, with the scenario's own method
  // and servo period: every step below streams those knots.
  const Scenario scenario = resolveKnots(given).scenario;
  // What validate refuses is never streamed; then the checks stream planning makes, on the
  // controller's timer grid.
  Scenario own = scenario;
  own.planner.method = method;
  if (const std::vector<std::string> problems = planningProblems(own); !problems.empty())
    throw Error(problems.front());
  Scenario onGrid = scenario;
  onGrid.servoPeriod = hello.timerPeriodUs * 1e-6;
  checkStream(onGrid, method, "the controller");

  StreamJob job;
  if (settings.mode == StreamMode::Ticks) {
    job.ticks = planTicks(scenario, method, hello.timerPeriodUs, resolutionOf(hello));
    job.config = baseConfig(StreamMode::Ticks, job.ticks, hello, settings.linkTimeoutMs);
  } else {
    // The knots, and what the controller will make of them: in Cartesian space it solves the IK
    // itself (θ1 nearest the previous knot's, the first nearest 0), which must be the path's.
    const Scara robot(scenario.robot.params());
    const KnotSet knots =
        buildKnots(JointPath(scenario.path.build(), robot), scenario.knots, scenario.timing);
    std::vector<JointKnot<double>> joint;
    double theta1 = 0;
    for (std::size_t k = 0; k < knots.time.size(); ++k) {
      const bool cartesian = settings.space == KnotSpace::Cartesian;
      Joints q = knots.q[k];
      if (cartesian) {
        q = robot.inverse(knots.point[k], theta1);
        theta1 = q[0];
        if (std::fabs(q[0] - knots.q[k][0]) > 1e-6)
          throw Error("cannot stream Cartesian knots: at knot " + std::to_string(k) +
                      " the controller's IK gives θ1 = " + fmt(q[0] * 180 / M_PI) +
                      " deg, the path is at " + fmt(knots.q[k][0] * 180 / M_PI) +
                      " deg (another turn): stream joint knots");
        job.knots.push_back({knots.time[k], {knots.point[k].x(), knots.point[k].y()}});
      } else {
        job.knots.push_back({knots.time[k], {q[0], q[1]}});
      }
      joint.push_back({knots.time[k], {q[0], q[1]}});
    }
    PlannerSettings planner = scenario.planner;
    planner.method = method;
    job.ticks = ticksOfKnots(joint, planner, hello.timerPeriodUs, resolutionOf(hello));
    job.config = baseConfig(StreamMode::Knots, job.ticks, hello, settings.linkTimeoutMs);
    job.config.method = *code;
    job.config.space = settings.space;
    job.config.elbow = static_cast<std::int8_t>(scenario.robot.params().elbow);
    // CONFIG's block_size is a u16: spline-block's m must fit it; the other methods ignore it.
    constexpr int kMostBlock = 65535;
    if (methodInfo(method).tunesBlockSize() && planner.blockSize > kMostBlock)
      throw Error("cannot stream knots: planner.block_size = " + std::to_string(planner.blockSize) +
                  ", CONFIG's block_size holds 1 to " + std::to_string(kMostBlock) +
                  ": stream with --mode ticks");
    job.config.blockSize = static_cast<std::uint16_t>(std::min(planner.blockSize, kMostBlock));
    job.config.blendRatio = planner.blendRatio;
    job.config.alpha = planner.alpha.value_or(0.0);
    job.config.l1 = scenario.robot.params().l1;
    job.config.l2 = scenario.robot.params().l2;
  }
  job.config.runLength = static_cast<std::uint32_t>(job.entries());
  checkAxisLimits(job.ticks, limitsOf(hello));
  requireMotion(job.ticks);
  return job;
}

std::size_t StreamJob::ticksOf(std::size_t entries) const {
  const std::size_t all = ticks.pulses.size();
  if (config.mode == StreamMode::Ticks) return std::min(entries, all);
  if (entries >= knots.size()) return all;
  if (entries == 0) return 0;
  // Knot times lie on the timer grid: the rounding of the division is not a period.
  const double periods = knots[entries - 1].time / (ticks.timerPeriodUs * 1e-6);
  return std::min(all, static_cast<std::size_t>(std::floor(periods + 1e-6)));
}

void requireStreamMode(const Hello& hello, StreamMode mode, const std::string& link) {
  if (runsMode(hello, mode)) return;
  const bool ticks = mode == StreamMode::Ticks;
  throw Error("controller " + (hello.name.empty() ? "" : "\"" + hello.name + "\" ") + "at " + link +
              " runs " + (ticks ? "knot" : "tick") + " mode only (HELLO modes = " +
              modesText(hello.modes) + "): stream with --mode " + (ticks ? "knots" : "ticks"));
}

StreamJob replayJob(const TickStream& ticks, const Hello& hello, std::uint32_t linkTimeoutMs) {
  if (ticks.timerPeriodUs != hello.timerPeriodUs)
    throw Error("cannot replay: the ticks are for a " + std::to_string(ticks.timerPeriodUs) +
                " us period, the controller's is " + std::to_string(hello.timerPeriodUs) + " us");
  for (std::size_t i = 0; i < kAxes; ++i)
    if (ticks.pulsesPerRad[i] != hello.axes[i].pulsesPerRad)
      throw Error("cannot replay: the ticks are for " + fmt(ticks.pulsesPerRad[i]) +
                  " pulses/rad on axis " + std::to_string(i + 1) + ", the controller has " +
                  fmt(hello.axes[i].pulsesPerRad));
  if (ticks.pulses.empty()) throw Error("cannot replay: the tick stream has no ticks");
  checkAxisLimits(ticks, limitsOf(hello));
  StreamJob job{baseConfig(StreamMode::Ticks, ticks, hello, linkTimeoutMs), {}, ticks};
  job.config.runLength = static_cast<std::uint32_t>(ticks.pulses.size());
  return job;
}

}  // namespace trajlab
