#include "sim/servo_simulation.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "metrics/compute_metrics.h"
#include "pipeline/prepared_scenario.h"

namespace trajlab {

namespace {

// Servo samples between two looks at the cancel token.
constexpr size_t kCancelStride = 1024;

// The joint servo of one run: gains, limits and the set-point held this servo period.
class JointServo {
 public:
  JointServo(const SimModel& sim, const Scenario& scenario)
      : servo_(scenario.servo), limit_(scenario.robot.dynamics.torqueLimit) {
    for (int j = 0; j < 2; ++j) {
      qpos_[j] = sim.qposAddress(j);
      dof_[j] = sim.dofAddress(j);
      act_[j] = sim.actuator(j);
    }
  }

  // A new set-point (sample-and-hold until the next one).
  void hold(const Sample& s) {
    q_ = {pulses(s.q[0]), pulses(s.q[1])};
    dq_ = servo_.velocityFeedForward ? s.dq : Joints::Zero();
    ddq_ = s.ddq;
  }
  Joints setPoint() const { return q_; }

  // The motor torques for the state in `d` (after mj_step1: qM and qfrc_bias are current),
  // written to d->ctrl; records them and whether one was clamped.
  void control(const mjModel* m, mjData* d, Joints& torque, std::array<bool, 2>& saturated) {
    mjtNum feedForward[2] = {0, 0};
    if (servo_.accelerationFeedForward) {
      // M(q) q̈_c + c(q, q̇), the model's own inverse dynamics without friction.
      mjtNum acc[2] = {0, 0};
      acc[dof_[0]] = ddq_[0];
      acc[dof_[1]] = ddq_[1];
      mj_mulM(m, d, feedForward, acc);
      for (int j = 0; j < 2; ++j) feedForward[dof_[j]] += d->qfrc_bias[dof_[j]];
    }
    for (int j = 0; j < 2; ++j) {
      const double measured = pulses(d->qpos[qpos_[j]]);
      const double tau = servo_.kp[j] * (q_[j] - measured) +
                         servo_.kd[j] * (dq_[j] - d->qvel[dof_[j]]) + feedForward[dof_[j]];
      const double clamped = std::clamp(tau, -limit_[j], limit_[j]);
      saturated[j] = saturated[j] || clamped != tau;
      torque[j] = clamped;
      d->ctrl[act_[j]] = clamped;
    }
  }

 private:
  // An angle in whole encoder pulses (unchanged without quantisation).
  double pulses(double angle) const {
    const double p = servo_.pulsesPerRad;
    return p > 0 ? std::round(angle * p) / p : angle;
  }

  ServoSettings servo_;
  JointPair limit_;
  std::array<int, 2> qpos_{}, dof_{}, act_{};
  Joints q_ = Joints::Zero(), dq_ = Joints::Zero(), ddq_ = Joints::Zero();
};

// Whole MuJoCo steps of length h from time a to b.
long long stepsBetween(double a, double b, double h) {
  return std::llround((b - a) / h);
}

// The tracking statistics of the actual against the planned samples.
TrackingStats trackingStats(const std::vector<TrackedSample>& actual,
                            const std::vector<Sample>& planned) {
  TrackingStats stats;
  Joints sumSquares = Joints::Zero();
  for (size_t k = 0; k < actual.size(); ++k) {
    const Joints error = (actual[k].q - planned[k].q).cwiseAbs();
    stats.maxError = stats.maxError.cwiseMax(error);
    sumSquares += error.cwiseProduct(error);
    stats.maxTorque = stats.maxTorque.cwiseMax(actual[k].torque.cwiseAbs());
    stats.saturated = stats.saturated || actual[k].saturated[0] || actual[k].saturated[1];
  }
  stats.rmsError = (sumSquares / static_cast<double>(actual.size())).cwiseSqrt();
  return stats;
}

}  // namespace

SimulationResult simulateServo(SimModel& sim, const PreparedScenario& prepared,
                               const PlanResult& plan, const CancelToken* token) {
  const Scenario& scenario = prepared.scenario;
  const std::vector<Sample>& planned = plan.samples;
  SimulationResult result;
  result.timestep = simulationTimestep(scenario);
  const double h = result.timestep;

  // The robot at rest at the first sample.
  mjModel* m = sim.model();
  mjData* d = sim.data();
  mj_resetData(m, d);
  m->opt.timestep = h;
  for (int j = 0; j < 2; ++j) d->qpos[sim.qposAddress(j)] = planned.front().q[j];
  JointServo servo(sim, scenario);

  // Per servo sample: hold its set-point, record the state, then step to the next sample.
  result.samples.resize(planned.size());
  for (size_t k = 0; k < planned.size(); ++k) {
    if (token && k % kCancelStride == 0) token->check();
    TrackedSample& out = result.samples[k];
    out.t = planned[k].t;
    servo.hold(planned[k]);
    out.qCommanded = servo.setPoint();
    const bool last = k + 1 == planned.size();
    const long long steps = last ? 0 : stepsBetween(planned[k].t, planned[k + 1].t, h);
    // The first step's state and acceleration are the sample's (the last sample: no step, the
    // acceleration from mj_forward).
    mj_step1(m, d);
    out.q = sim.q();
    out.dq = sim.dq();
    servo.control(m, d, out.torque, out.saturated);
    steps == 0 ? mj_forward(m, d) : mj_step2(m, d);
    out.ddq = {d->qacc[sim.dofAddress(0)], d->qacc[sim.dofAddress(1)]};
    Joints torque;
    for (long long s = 1; s < steps; ++s) {
      mj_step1(m, d);
      servo.control(m, d, torque, out.saturated);
      mj_step2(m, d);
    }
    result.steps += steps;
    // MuJoCo resets a diverged state (and warns): report it instead of measuring a reset robot.
    if (d->warning[mjWARN_BADQACC].number > 0 || !std::isfinite(out.q.sum()))
      throw Error("the simulation diverged at t = " + fmt(out.t) +
                  " s: lower servo.kp and servo.kd, or servo.timestep");
  }
  // The tool point of every actual sample.
  const Scara& robot = prepared.robot;
  for (TrackedSample& s : result.samples) s.tool = robot.forward(s.q);

  // Table 2 of the actual motion, against the same desired motion as the plan.
  std::vector<Sample> actual(planned.size());
  for (size_t k = 0; k < planned.size(); ++k) {
    const TrackedSample& s = result.samples[k];
    actual[k] = {s.t, s.q, s.dq, s.ddq, s.tool, planned[k].desired};
  }
  result.tracked = sampledMotionMetrics(prepared.desired(), actual);
  result.tracking = trackingStats(result.samples, planned);
  return result;
}

}  // namespace trajlab
