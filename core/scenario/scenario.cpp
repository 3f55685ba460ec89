#include "scenario/scenario.h"

#include "path/path.h"
#include "plan/method.h"

namespace trajlab {

ScaraParams RobotSpec::params() const {
  ScaraParams p;
  p.l1 = l1;
  p.l2 = l2;
  p.elbow = elbow;
  for (int j = 0; j < 2; ++j)
    p.limits[j] = {degToRad(jointLimitsDeg[j][0]), degToRad(jointLimitsDeg[j][1])};
  return p;
}

RateLimits RobotSpec::rateLimits() const {
  return scaledRateLimits(rateLimitsDeg, degToRad(1));
}

Path PathSpec::build() const {
  switch (type) {
    case Type::Arc:
      return Path::arc(center, radius, degToRad(startDeg), degToRad(endDeg), ccw);
    case Type::Freehand:
      return Path::freehand(points, smoothing);
    case Type::Compound:
      return Path::compound(start, pieces);
    case Type::Polyline:
      break;
  }
  return Path::polyline(points);
}

bool operator==(const Scenario& a, const Scenario& b) {
  const auto& pa = a.path;
  const auto& pb = b.path;
  return a.name == b.name && a.robot.l1 == b.robot.l1 && a.robot.l2 == b.robot.l2 &&
         a.robot.elbow == b.robot.elbow && a.robot.jointLimitsDeg == b.robot.jointLimitsDeg &&
         a.robot.rateLimitsDeg == b.robot.rateLimitsDeg && a.robot.dynamics == b.robot.dynamics &&
         pa.type == pb.type && pa.points == pb.points && pa.center == pb.center &&
         pa.radius == pb.radius && pa.startDeg == pb.startDeg && pa.endDeg == pb.endDeg &&
         pa.ccw == pb.ccw && pa.smoothing == pb.smoothing && pa.start == pb.start &&
         pa.pieces == pb.pieces && a.knots == b.knots &&
         a.timing.mode == b.timing.mode && a.timing.speed == b.timing.speed &&
         a.timing.duration == b.timing.duration && a.timing.segmentTime == b.timing.segmentTime &&
         a.timing.times == b.timing.times && a.planner.method == b.planner.method &&
         a.planner.blendRatio == b.planner.blendRatio && a.planner.alpha == b.planner.alpha &&
         a.planner.blockSize == b.planner.blockSize && a.servoPeriod == b.servoPeriod &&
         a.servo == b.servo && a.viewJson == b.viewJson;
}

Scenario paperExample() {
  Scenario s;
  s.name = "Paper Fig. 6: straight line x = 0.496 m";
  s.robot.l1 = 0.294;
  s.robot.l2 = 0.362;
  s.robot.elbow = 1;
  s.path.type = PathSpec::Type::Polyline;
  s.path.points = {Vec2(0.496, 0.276), Vec2(0.496, -0.298)};
  s.knots = {KnotSpec::Mode::Segments, 8, 2.97};
  s.timing.mode = TimingSpec::Mode::Speed;
  s.timing.speed = 0.181;
  s.planner.method = Method::LinearOverlapped;
  s.planner.blendRatio = 0.25;
  s.servoPeriod = 0.001;
  return s;
}

}  // namespace trajlab
