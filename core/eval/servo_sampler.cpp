#include "eval/servo_sampler.h"

#include "common/error.h"

namespace trajlab {

ServoSampler::ServoSampler(double t0, double servoPeriod) : t0_(t0), dt_(servoPeriod) {
  if (!(servoPeriod > 0)) throw Error("servo_period = " + fmt(servoPeriod) + " s must be positive");
}

std::vector<double> servoTimes(double t0, double tn, double servoPeriod) {
  // The sampler on one piece spanning [t0, tn], keeping only the times.
  ServoSampler sampler(t0, servoPeriod);
  Piece<double> span;
  span.t0 = t0;
  span.duration = tn - t0;
  std::vector<double> times;
  times.reserve(static_cast<size_t>((tn - t0) / servoPeriod) + 2);
  const auto keep = [&](double t, const Piece<double>&) { times.push_back(t); };
  sampler.add(span, keep);
  sampler.finish(tn, keep);
  return times;
}

}  // namespace trajlab
