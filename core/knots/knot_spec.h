#pragma once
// How knots are chosen on a path and how they are timed (scenario keys "knots" and "timing").

#include <vector>

namespace trajlab {

struct KnotSpec {
  enum class Mode {
    Segments,  // n segments, the two end ones s times shorter than the n − 2 equal interior ones
    Vertices,  // one knot at every vertex of a polyline (taught points)
    // The fewest segments, placed as Segments mode places them, for which the scenario's own
    // method keeps its maximum Cartesian path error within toleranceCm. Planning finds n
    // (pipeline/knots_for_accuracy.h) and hands every consumer the Segments spec it found.
    Deviation,
  };
  // Which maximum Cartesian path error toleranceCm bounds (Deviation mode).
  enum class ErrorKind {
    TimeSynchronous,  // Metrics::cartesianError.max: from the time-synchronous desired point
    Geometric,        // Metrics::geometricCartesianError.max: from the nearest path point
  };
  Mode mode = Mode::Segments;
  int segments = 8;          // n ≥ 1 (Segments mode)
  double s = 1.0;            // end-segment shortening factor, ≥ 1 (Segments and Deviation modes)
  double toleranceCm = 0.1;  // the largest path error allowed, > 0 [cm] (Deviation mode)
  ErrorKind error = ErrorKind::TimeSynchronous;  // the error toleranceCm bounds (Deviation mode)
};

// The error kind as files write it: "time-synchronous", "geometric".
inline const char* errorKindName(KnotSpec::ErrorKind kind) {
  return kind == KnotSpec::ErrorKind::Geometric ? "geometric" : "time-synchronous";
}

// The same knots asked for: the mode and the settings that mode uses and a file holds (segments
// and s for Segments and Vertices; toleranceCm, s and error for Deviation).
inline bool operator==(const KnotSpec& a, const KnotSpec& b) {
  if (a.mode != b.mode || a.s != b.s) return false;
  if (a.mode == KnotSpec::Mode::Deviation)
    return a.toleranceCm == b.toleranceCm && a.error == b.error;
  return a.segments == b.segments;
}

struct TimingSpec {
  enum class Mode {
    Speed,     // constant Cartesian speed along the path: T_i = length_i / speed
    Duration,  // constant Cartesian speed chosen so that the whole path takes `duration`
    Equal,     // every segment takes `segmentTime`
    // A taught trajectory: `times` gives each path vertex its time (knots mode Vertices), the
    // knot times t_k = times[k] − times[0].
    Taught,
  };
  Mode mode = Mode::Speed;
  double speed = 0.1;        // [m/s] (Speed mode)
  double duration = 1.0;     // [s] (Duration mode)
  double segmentTime = 0.1;  // [s] (Equal mode)
  // Taught mode: one time per path vertex [s], the first ≥ 0, increasing, at most
  // limits::kMaxDuration; empty in the other modes unless a file gives them.
  std::vector<double> times = {};
};

}  // namespace trajlab
