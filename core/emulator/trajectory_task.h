#pragma once
// The controller's two CPUs in knot mode (paper section 4.1): CPU #1 takes the knots the host
// sends, solves the inverse kinematics of Cartesian ones, and puts them in the ring buffer both
// CPUs share; CPU #2 takes them from there into TrajLab's own on-line planner (KnotSampler) and
// turns the planned positions on the timer grid into pulses per period (GridTicker) for the timer
// interrupt. CPU #2 takes a knot only while fewer than a buffer's worth of ticks wait, so the
// knot buffer is the flow control the host sees (its free entries are the credit).

#include <array>
#include <deque>
#include <optional>
#include <string>

#include "emulator/ring_buffer.h"
#include "eval/knot_sampler.h"
#include "link/messages.h"
#include "link/pulse_quantizer.h"
#include "robot/scara.h"

namespace trajlab {

using TickPulses = std::array<std::int64_t, kAxes>;  // pulses of one period, per axis

class TrajectoryTask {
 public:
  // The task of a knot-mode session `config` on hardware `hello`. Throws Error naming the setting
  // when the planner or the arm (Cartesian knots) refuses it, or for a run_length beyond
  // limits::kMaxSegments + 1 knots ("run_length = 2147483648 must be from 2 to 1000001 knots (at
  // most 1000000 knot segments)").
  TrajectoryTask(const Config& config, const Hello& hello);

  // CPU #1: knot `knot` of the run into the shared buffer (Cartesian: through the IK, θ1 nearest
  // the previous knot's). False when the buffer is full; Error when the arm cannot reach it, when
  // its time is not from 0 to limits::kMaxStreamedSamples timer periods ("time = 1e+300 s is not
  // from 0 to 10000 s (a knot run lasts at most 10000000 timer periods)"), or for a start knot
  // that is not at CONFIG's start_pulses ("the start knot is at (2000, -1500) pulses, CONFIG's
  // start_pulses are (0, 0)").
  bool acceptKnot(const Knot& knot);

  // CPU #2: knots from the shared buffer into the planner while ticks are wanted. Error when the
  // planner refuses a knot (its time not after the previous one's).
  void run();

  // The next period's pulses, if planned; `pop` takes it.
  const TickPulses* nextTick() const { return ticks_.empty() ? nullptr : &ticks_.front(); }
  void popTick() { ticks_.pop_front(); }

  // Every knot planned and every tick taken: the run is over.
  bool complete() const { return finished_ && ticks_.empty(); }

  std::size_t knotsBuffered() const { return knots_.size(); }  // [knots]
  std::size_t knotsFree() const { return knots_.free(); }      // the credit [knots]
  void clear();  // a fault: what is buffered is dropped

 private:
  std::uint32_t runLength_;                      // knots of the run
  std::array<std::int64_t, kAxes> startPulses_;  // CONFIG's: where the start knot must be
  std::array<double, kAxes> pulsesPerRad_;       // HELLO's resolution [pulses/rad]
  std::uint32_t accepted_ = 0;                   // knots taken by CPU #1
  std::optional<Scara> arm_;                     // Cartesian knots: the IK
  RingBuffer<JointKnot<double>> knots_;          // shared by CPU #1 and CPU #2
  KnotSampler sampler_;
  GridTicker ticker_;
  std::deque<TickPulses> ticks_;  // planned, not yet executed
  std::size_t tickWindow_;        // CPU #2 plans ahead while fewer ticks than this wait
  double longestRunS_;            // the latest knot time [s]
  std::uint32_t planned_ = 0;     // knots given to the planner
  double lastTheta1_ = 0;         // Cartesian: θ1 of the previous knot [rad]
  bool finished_ = false;         // the planner has had the last knot
};

}  // namespace trajlab
