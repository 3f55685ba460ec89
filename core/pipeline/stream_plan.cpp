#include "pipeline/stream_plan.h"

#include "eval/servo_sampler.h"
#include "io/trajectory_file.h"
#include "knots/knot_stream.h"
#include "plan/online_planner.h"

namespace trajlab {

StreamSummary streamPlan(const Scenario& scenario, std::optional<Method> method,
                         const std::function<void(const Sample&)>& onSample) {
  // The checks prepare() makes, in its order.
  checkServoPeriod(scenario.servoPeriod);
  const Scara robot(scenario.robot.params());
  const JointPath jointPath(scenario.path.build(), robot);
  KnotStream knots(jointPath, scenario.knots, scenario.timing);
  PlannerSettings settings = scenario.planner;
  if (method) settings.method = *method;
  const int n = knots.segments();

  // Knot in, pieces out, samples out: nothing kept but the planner's window. The planner checks
  // the settings against n before any knot is made.
  OnlinePlanner<double> planner(settings, n);
  StreamSummary summary{n, 0, 0};
  ServoSampler sampler(0.0, scenario.servoPeriod);
  const auto emit = [&](double t, const Piece<double>& piece) {
    onSample(sampleOf(piece, t, robot));
    ++summary.samples;
  };
  const auto drain = [&] {
    for (; planner.hasPiece(); ++summary.pieces) sampler.add(planner.popPiece(), emit);
  };
  double tn = 0;
  while (!knots.done()) {
    const Knot k = knots.next();
    planner.push({k.time, {k.q[0], k.q[1]}});
    tn = k.time;
    drain();
  }
  planner.finish();
  drain();
  sampler.finish(tn, emit);
  return summary;
}

StreamSummary streamTrajectoryCsv(const Scenario& scenario, std::optional<Method> method,
                                  std::ostream& out) {
  out << kTrajectoryCsvHeader;
  std::string row;
  return streamPlan(scenario, method, [&](const Sample& s) {
    row.clear();
    appendCsvRow(row, s);
    out.write(row.data(), static_cast<std::streamsize>(row.size()));
  });
}

}  // namespace trajlab
