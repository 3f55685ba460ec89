#include "metrics/compute_metrics.h"

#include <algorithm>
#include <cmath>

namespace trajlab {

Metrics sampledMotionMetrics(const DesiredMotion& desired, const std::vector<Sample>& samples) {
  Metrics m;
  m.duration = samples.back().t - samples.front().t;
  SampleMeter meter(desired.jointPath);
  for (size_t k = 0; k < samples.size(); ++k) meter.add(samples[k], desired.reference.q[k]);
  meter.finishInto(m);
  // Maxima over the samples; the jerk from the change of the sampled acceleration between
  // neighbouring samples.
  for (size_t k = 0; k < samples.size(); ++k) {
    for (int j = 0; j < kJoints; ++j) {
      JointMetrics& jm = m.joints[j];
      jm.maxVel = std::max(jm.maxVel, std::abs(samples[k].dq[j]));
      jm.maxAcc = std::max(jm.maxAcc, std::abs(samples[k].ddq[j]));
      if (k > 0) {
        const double dt = samples[k].t - samples[k - 1].t;
        if (dt > 0)
          jm.maxJerk =
              std::max(jm.maxJerk, std::abs(samples[k].ddq[j] - samples[k - 1].ddq[j]) / dt);
      }
    }
  }
  // No velocity jumps: the motion's velocity is continuous.
  for (JointMetrics& jm : m.joints) jm.meanAccInclImpulses = jm.meanAcc;
  const long knots = desired.knots.segments() + 1;
  m.continuity.assign(knots, Continuity::C1);
  m.continuityCount[static_cast<int>(Continuity::C1)] = knots;
  return m;
}

}  // namespace trajlab
