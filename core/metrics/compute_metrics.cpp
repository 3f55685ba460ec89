#include "metrics/compute_metrics.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "metrics/poly_extremes.h"

namespace trajlab {

namespace {

// Coefficients of the r-th derivative of joint j's polynomial in a piece.
std::array<double, kMaxDegree + 1> derivative(const Piece<double>& piece, int j, int r,
                                              int& degree) {
  std::array<double, kMaxDegree + 1> d{};
  degree = std::max(0, piece.degree - r);
  for (int k = r; k <= piece.degree; ++k) {
    double factor = 1;
    for (int m = 0; m < r; ++m) factor *= k - m;
    d[k - r] = factor * piece.c[j][k];
  }
  return d;
}

// Largest |r-th derivative| of joint j over a piece, exact (ends and interior extremes).
double pieceMaxAbs(const Piece<double>& piece, int j, int r) {
  int degree = 0;
  const auto d = derivative(piece, j, r, degree);
  return maxAbsOnInterval(d.data(), degree, piece.duration);
}

void accumulate(ErrorStats& stats, double value) {
  stats.max = std::max(stats.max, value);
  stats.mean += value;
}

// The sample-based measures of a motion: path errors (both definitions) and the means. The
// nearest path point is searched from the previous sample's.
void measureSamples(const DesiredMotion& desired, const std::vector<Sample>& samples, Metrics& m) {
  const Reference& ref = desired.reference;
  double nearS = 0;
  std::size_t cursor = 0;  // where the joint path's lookup of the last nearest point ended
  for (size_t k = 0; k < samples.size(); ++k) {
    const Sample& s = samples[k];
    accumulate(m.cartesianError, (s.tool - s.desired).norm());
    const Path::Nearest near = desired.path.nearest(s.tool, nearS);
    nearS = near.s;
    accumulate(m.geometricCartesianError, near.distance);
    const Joints nearQ = desired.jointPath.at(near.s, near.point, cursor);
    for (int j = 0; j < kJoints; ++j) {
      JointMetrics& jm = m.joints[j];
      accumulate(jm.pathError, std::abs(s.q[j] - ref.q[k][j]));
      accumulate(jm.geometricPathError, std::abs(s.q[j] - nearQ[j]));
      jm.meanVel += std::abs(s.dq[j]);
      jm.meanAcc += std::abs(s.ddq[j]);
    }
  }
  const double count = static_cast<double>(samples.size());
  m.cartesianError.mean /= count;
  m.geometricCartesianError.mean /= count;
  for (JointMetrics& jm : m.joints) {
    jm.pathError.mean /= count;
    jm.geometricPathError.mean /= count;
    jm.meanVel /= count;
    jm.meanAcc /= count;
  }
}

}  // namespace

Metrics computeMetrics(const DesiredMotion& desired, const Trajectory& trajectory,
                       const std::vector<Sample>& samples) {
  Metrics m;
  m.duration = trajectory.duration();
  const KnotSet& knots = desired.knots;
  measureSamples(desired, samples, m);

  // Exact maxima of the finite parts, piece by piece (closed intervals: left limits included).
  const auto& pieces = trajectory.pieces();
  for (const Piece<double>& piece : pieces) {
    for (int j = 0; j < kJoints; ++j) {
      JointMetrics& jm = m.joints[j];
      jm.maxVel = std::max(jm.maxVel, pieceMaxAbs(piece, j, 1));
      jm.maxAcc = std::max(jm.maxAcc, pieceMaxAbs(piece, j, 2));
      jm.maxJerk = std::max(jm.maxJerk, pieceMaxAbs(piece, j, 3));
    }
  }

  // Jumps at every break, with the robot at rest before t_0 and after t_n.
  const std::vector<double> breaks = trajectory.breakTimes();
  for (size_t b = 0; b < breaks.size(); ++b) {
    const double t = breaks[b];
    const JointState before = b == 0 ? JointState{} : trajectory.leftLimit(t);
    const JointState after = b + 1 == breaks.size() ? JointState{} : trajectory.at(t);
    for (int j = 0; j < kJoints; ++j) {
      const double dv = after.dq[j] - before.dq[j];
      if (std::abs(dv) > kVelocityJumpTolerance) m.joints[j].impulses.push_back({t, dv});
    }
  }
  for (JointMetrics& jm : m.joints) {
    double sum = 0;
    for (const Impulse& i : jm.impulses) sum += std::abs(i.dv);
    jm.meanAccInclImpulses = jm.meanAcc + sum / m.duration;
  }

  // Continuity class at every knot, the weaker joint deciding.
  for (int k = 0; k <= knots.segments(); ++k) {
    const double t = knots.time[k];
    const JointState before = k == 0 ? JointState{} : trajectory.leftLimit(t);
    const JointState after = k == knots.segments() ? JointState{} : trajectory.at(t);
    Continuity c = Continuity::C2;
    for (int j = 0; j < kJoints; ++j) {
      if (std::abs(after.dq[j] - before.dq[j]) > kVelocityJumpTolerance)
        c = Continuity::C0;
      else if (std::abs(after.ddq[j] - before.ddq[j]) > kAccelerationJumpTolerance)
        c = std::min(c, Continuity::C1);
    }
    m.continuity.push_back(c);
  }
  return m;
}

Metrics sampledMotionMetrics(const DesiredMotion& desired, const std::vector<Sample>& samples) {
  Metrics m;
  m.duration = samples.back().t - samples.front().t;
  measureSamples(desired, samples, m);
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
  m.continuity.assign(desired.knots.segments() + 1, Continuity::C1);
  return m;
}

}  // namespace trajlab
