#include "emulator/trajectory_task.h"

#include "common/error.h"
#include "common/limits.h"
#include "eval/evaluate_piece.h"
#include "link/method_code.h"
#include "plan/planner_settings.h"

namespace trajlab {

namespace {

PlannerSettings plannerSettings(const Config& config) {
  const std::optional<Method> method = methodOfCode(config.method);
  if (!method) throw Error("method = " + std::to_string(config.method) + " is no method code");
  PlannerSettings settings;
  settings.method = *method;
  settings.blendRatio = config.blendRatio;
  if (config.alpha > 0) settings.alpha = config.alpha;
  settings.blockSize = config.blockSize;
  return settings;
}

// The knot segments of the run: run_length knots with the start knot, at most
// limits::kMaxSegments segments (as many as the on-line pipeline streams).
int segmentsOf(const Config& config) {
  if (config.runLength < 2 || config.runLength > limits::kMaxSegments + 1u)
    throw Error("run_length = " + std::to_string(config.runLength) + " must be from 2 to " +
                std::to_string(limits::kMaxSegments + 1) + " knots (at most " +
                countText(limits::kMaxSegments) + " knot segments)");
  return static_cast<int>(config.runLength) - 1;
}

std::optional<Scara> armOf(const Config& config) {
  if (config.space != KnotSpace::Cartesian) return std::nullopt;
  ScaraParams params;
  params.l1 = config.l1;
  params.l2 = config.l2;
  params.elbow = config.elbow;
  return Scara(params);
}

std::array<double, kAxes> pulsesPerRad(const Hello& hello) {
  return {hello.axes[0].pulsesPerRad, hello.axes[1].pulsesPerRad};
}

}  // namespace

TrajectoryTask::TrajectoryTask(const Config& config, const Hello& hello)
    : runLength_(config.runLength),
      startPulses_{config.axes[0].startPulses, config.axes[1].startPulses},
      pulsesPerRad_(pulsesPerRad(hello)),
      arm_(armOf(config)),
      knots_(hello.bufferCapacity),
      sampler_(plannerSettings(config), segmentsOf(config), hello.timerPeriodUs * 1e-6),
      ticker_(pulsesPerRad(hello)),
      tickWindow_(hello.bufferCapacity),
      longestRunS_(limits::kMaxStreamedSamples * hello.timerPeriodUs * 1e-6) {}

bool TrajectoryTask::acceptKnot(const Knot& knot) {
  if (knots_.free() == 0) return false;
  // CPU #2 plans every period up to the knot: a knot run lasts at most as many periods as a
  // streamed run has samples, so that the ticks it plans (and the time it takes) stay bounded.
  if (!(knot.time >= 0 && knot.time <= longestRunS_))
    throw Error("time = " + fmt(knot.time) + " s is not from 0 to " + fmt(longestRunS_) +
                " s (a knot run lasts at most " + countText(limits::kMaxStreamedSamples) +
                " timer periods)");
  JointKnot<double> joint{knot.time, {knot.position[0], knot.position[1]}};
  if (arm_) {
    const Joints q = arm_->inverse({knot.position[0], knot.position[1]}, lastTheta1_);
    lastTheta1_ = q[0];
    joint.q = {q[0], q[1]};
  }
  // The start knot is where the run starts: at the counts CONFIG set (rounded as the host does).
  if (accepted_ == 0) {
    const std::array<std::int64_t, kAxes> at =
        PulseQuantizer(pulsesPerRad_, {joint.q[0], joint.q[1]}).count();
    if (at != startPulses_)
      throw Error("the start knot is at (" + std::to_string(at[0]) + ", " + std::to_string(at[1]) +
                  ") pulses, CONFIG's start_pulses are (" + std::to_string(startPulses_[0]) + ", " +
                  std::to_string(startPulses_[1]) + ")");
  }
  if (!knots_.push(joint)) return false;
  ++accepted_;
  return true;
}

void TrajectoryTask::run() {
  // Planned positions on the grid become pulses; the first is where the run starts.
  const auto emit = [this](double t, const Piece<double>& piece) {
    const PieceValue<double> value = evaluatePiece<double, 0>(piece, t - piece.t0);
    if (const auto pulses = ticker_.add({value.q[0], value.q[1]})) ticks_.push_back(*pulses);
  };
  while (!finished_ && ticks_.size() < tickWindow_ && !knots_.empty()) {
    sampler_.push(knots_.front(), emit);
    knots_.pop();
    if (++planned_ == runLength_) {
      sampler_.finish(emit);
      finished_ = true;
    }
  }
}

void TrajectoryTask::clear() {
  knots_.clear();
  ticks_.clear();
}

}  // namespace trajlab
