#pragma once
// What TrajLab accepts: every count a file, a --set or the window can set is bounded here, so that
// everything accepted plans in seconds and bounded memory on a laptop, and everything beyond is
// refused with a message that names the limit. The README's "Limits" table lists these values;
// the GUI's controls take the same ranges.

#include <cstddef>
#include <cstdint>

namespace trajlab::limits {

// Files read (scenario files): regular files only, at most this size [bytes].
constexpr std::size_t kMaxInputFileBytes = 16u << 20;  // 16 MiB
// JSON nesting (objects and arrays inside each other), checked before the parser runs.
constexpr int kMaxJsonDepth = 32;

// Knot segments n (knots.segments, and the vertices of a taught polyline): what the on-line
// pipeline (compare, sweep, optimize, plan --stream, stream) takes, in bounded memory.
constexpr int kMaxSegments = 1'000'000;
// Knot segments the stored pipeline takes (the window, plan --out, simulate, validate; and the
// deviation search, which plans through it): it keeps every knot and piece of every method.
constexpr int kMaxStoredSegments = 100'000;
// Segments up to which a method measured on-line lists its continuity class at every knot and
// every velocity jump (beyond, only their counts: Metrics::listed).
constexpr int kMaxListedSegments = 1'000;
// Points of a polyline or freehand stroke as written, and of a freehand stroke once resampled
// every 2 mm (so a freehand stroke is at most 200 m long).
constexpr int kMaxPathPoints = 100'000;
// Elements nested in an imported SVG drawing (groups in groups), checked as it is read: an
// iterative reader needs no bound for its own sake, this one keeps a hostile file's cost small.
constexpr int kMaxSvgDepth = 64;
// Freehand smoothing: Gaussian standard deviation [m].
constexpr double kMaxSmoothing = 0.1;
// Link lengths l1, l2 [m].
constexpr double kMaxLinkLength = 10.0;
// Path coordinates and arc radii, in absolute value [m] (the reach refuses most of them anyway;
// this keeps every length the path computes finite).
constexpr double kMaxCoordinate = 1000.0;
// Angles a file sets (arc start and end, joint limits), in absolute value [deg]: 100 turns.
constexpr double kMaxAngleDeg = 36000.0;

// End-segment factor s (knots.s): end segments at least 10⁻⁶ of the interior ones.
constexpr double kMaxEndFactor = 1e6;
// Deviation knots (knots.mode = "deviation"): the largest path error tolerance_cm may allow [cm].
constexpr double kMaxToleranceCm = 100.0;
// Deviation knots: the full scan plans every n from the method's smallest upward while the servo
// samples and knots planned so far stay below this many (about 2 s here; on the paper's example
// every n up to about 1 500); n beyond it is found by doubling and bisection, at most
// 2·log2(kMaxSegments) + 2 more plans, each at most kMaxStoredSamples samples.
constexpr double kMaxDeviationScanWork = 5e6;
// Timing and servo settings, upper bounds (each must also be positive) [m/s], [s].
constexpr double kMaxSpeed = 1e4;          // timing.speed [m/s]
constexpr double kMaxDuration = 1e5;       // timing.duration [s]
constexpr double kMaxSegmentTime = 1e4;    // timing.segment_time [s]
constexpr double kMaxServoPeriod = 100.0;  // servo_period [s]

// Start/stop acceleration α of the mixed methods' LSPB end segments [rad/s²].
constexpr double kMaxAlpha = 1e6;
// Shortest knot segment, in time [s]: shorter ones (e.g. from a huge s or speed) are refused.
constexpr double kMinSegmentDuration = 1e-6;

// Servo samples stored per method by the stored pipeline (GUI, compare, plan): about 90 MB each.
constexpr double kMaxStoredSamples = 1e6;
// Servo samples one streamed run (plan --stream) may write: about 1.8 GB of CSV (at most 225 bytes
// a row), written in about 10 s here. Counted from the knot times before the first knot; a file
// must also fit in the free space of its file system.
constexpr double kMaxStreamedSamples = 1e7;

// The simulated robot (robot.dynamics), upper bounds; masses and inertias must be positive, the
// payload, friction and rotor inertia zero or positive. [kg], [kg·m²], [N·m·s/rad], [N·m].
// Link masses and inertias, lower bounds: MuJoCo refuses a moving body whose mass or any of its
// principal inertias is below mjMINVAL (1e-15); a link's inertia about its long axis is a tenth of
// link_inertia (sim/scara_mjcf.cpp), and these keep a factor of 10⁵ above that.
constexpr double kMinLinkMass = 1e-9;     // link masses [kg] (1 µg)
constexpr double kMinLinkInertia = 1e-9;  // link inertias about their centre of mass [kg·m²]
constexpr double kMaxMass = 1000.0;            // link masses, payload [kg]
constexpr double kMaxInertia = 1000.0;         // link inertias about their centre of mass [kg·m²]
constexpr double kMaxRotorInertia = 1.0;       // motor rotor inertia [kg·m²]
constexpr double kMaxGearRatio = 10'000.0;     // motor turns per joint turn
constexpr double kMaxJointDamping = 10'000.0;  // viscous joint friction [N·m·s/rad]
constexpr double kMaxJointFriction = 10'000.0;  // Coulomb joint friction [N·m]
constexpr double kMaxTorque = 1e6;              // joint torque limits [N·m]
// The joint servo (servo): gains zero or positive, pulses zero (none) or positive.
constexpr double kMaxPositionGain = 1e8;  // servo.kp [N·m/rad]
constexpr double kMaxVelocityGain = 1e6;  // servo.kd [N·m·s/rad]
constexpr double kMaxPulsesPerRad = 1e9;  // servo.pulses_per_rad [1/rad]
// MuJoCo's timestep (servo.timestep) [s], and the most MuJoCo steps one simulated method takes
// (duration / timestep; about 40 s at this machine's 500 000 steps/s).
constexpr double kMinTimestep = 1e-5;
constexpr double kMaxTimestep = 0.01;
constexpr double kMaxSimulationSteps = 2e7;

// Segments of a Table 1 cost count (cost --segments).
constexpr int kMaxCostSegments = 10'000;

// Values one sweep (trajlab-cli sweep, tune/sweep.h) plans the scenario at: from 2 to this many.
constexpr int kMaxSweepSteps = 1001;
// Knots and servo samples one sweep or optimisation plans and measures, over all its values and
// methods (tune/tune_work.h): checked from the two ends before it starts, and value by value.
// Each costs 0.2–0.7 µs here (a knot of linear to one of cubic; a sample), so that a sweep at the
// limit takes about 20–70 s.
constexpr double kMaxTuneWork = 1e8;

}  // namespace trajlab::limits
