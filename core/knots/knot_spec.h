#pragma once
// How knots are chosen on a path and how they are timed (scenario keys "knots" and "timing").

namespace trajlab {

struct KnotSpec {
  enum class Mode {
    Segments,  // n segments, the two end ones s times shorter than the n − 2 equal interior ones
    Vertices,  // one knot at every vertex of a polyline (taught points)
  };
  Mode mode = Mode::Segments;
  int segments = 8;  // n ≥ 1 (Segments mode)
  double s = 1.0;    // end-segment shortening factor, ≥ 1 (Segments mode)
};

struct TimingSpec {
  enum class Mode {
    Speed,     // constant Cartesian speed along the path: T_i = length_i / speed
    Duration,  // constant Cartesian speed chosen so that the whole path takes `duration`
    Equal,     // every segment takes `segmentTime`
  };
  Mode mode = Mode::Speed;
  double speed = 0.1;        // [m/s] (Speed mode)
  double duration = 1.0;     // [s] (Duration mode)
  double segmentTime = 0.1;  // [s] (Equal mode)
};

}  // namespace trajlab
