#pragma once
// The on-line planner: knots are pushed one at a time, finished polynomial pieces come out as soon
// as the look-ahead window allows, finish() flushes the end. It keeps only the current window of
// knots (from the current block's start knot on) and the velocity carried at that knot, so its
// memory does not grow with the path — except global-spline, which by definition holds the whole
// path, and the three-segment blocks when the segment count is not given in advance (their first
// segment depends on n mod 3, paper-notes item 6), which then hold every knot until finish().
//
// The arithmetic is generic over the number type T: T needs + − * /, comparisons, construction
// from double, an unqualified sqrt (found by ADL or std::sqrt) and explicit conversion to double
// (error messages and the checks behind them only), so that an operation-counting type runs this
// very code.
//
// Each method, as paper-notes "The methods and the readings TrajLab follows" (n segments):
// - linear: a line per segment.
// - lspb, bbpb: knot velocities by eq. 11 (0 at the path ends), tb = r·tf (bbpb: r = 1/2).
// - cubic (= spline-block with m = 2), spline-block, global-spline (m = ∞): blocks of m segments
//   from P_0; block-end velocity by eq. 11, 0 at the path ends; interior knots by the spline
//   system; a shorter last block when m does not divide n (odd n in 3-3…3: one cubic).
// - cubic-quartic-ends (4-3…4): as cubic, the first segment a quartic with a_0 = 0, the last a
//   quartic with a_n = 0, each in its block. Odd n: the blocks (0,2), …, (n−3, n−1) and then a
//   last block of the single quartic P_{n−1}P_n, with v_{n−1} by eq. 11. n = 2: one block of two
//   quartics.
// - overlapped (3-2(3)…3): v_j for j = 1…n−1 from the window [cubic P_{j−1}P_j, quadratic
//   P_jP_{j+1}] (eq. 14), v_0 = v_n = 0; each window emits its cubic.
// - overlapped-quartic-ends (4-3-2(3)…4): start window [quartic, cubic, quadratic] over P_0…P_3
//   gives v_1, v_2; eq. 14 for P_3…P_{n−2}; end block [cubic, quartic] gives v_{n−1}. n = 2:
//   [quartic, quartic]; n = 3: [quartic, cubic, quartic], one block each.
// - block-434, block-353: blocks of three segments, block-end velocity by eq. 11 and acceleration
//   0; when n mod 3 = 2 the first and last segments are linear and the blocks start and end with
//   their slopes; when n mod 3 = 1 the last segment is a quintic with the same end rule.
// - linear+cubic, linear+overlapped: first and last segments linear, v_1 = m_1, v_{n−1} = m_n, the
//   inner path P_1…P_{n−1} by 3-3…3 (blocks from P_1) or by eq. 14 for j = 2…n−2.
// - lspb+cubic, lspb+overlapped: first and last segments LSPB from and to rest, v_1 by eq. 11, the
//   inner path as the inner method with v_{n−1} by its own rule (eq. 11, or eq. 14 over the last
//   segment); tb = r·tf, or with planner.alpha the blend time of blend_alpha.h, per end segment.

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/limits.h"
#include "plan/blend_alpha.h"
#include "plan/hermite.h"
#include "plan/lspb.h"
#include "plan/method_info.h"
#include "plan/piece.h"
#include "plan/planner_settings.h"
#include "plan/segment.h"
#include "plan/three_segment.h"
#include "plan/velocity_block.h"

namespace trajlab {

template <class T>
class OnlinePlanner {
 public:
  // Throws Error for bad settings. `segments`, when given, is the path's knot segment count n,
  // known in advance: it is checked against the method here and against the knots at finish(),
  // and lets the three-segment blocks plan on-line. The pieces do not depend on it.
  explicit OnlinePlanner(const PlannerSettings& settings,
                         std::optional<int> segments = std::nullopt);

  // Knots beyond the last knot of a block that must have been pushed (or finish() called) before
  // that block's pieces come out; the largest over the path. 0 for global-spline.
  int lookahead() const;
  // Segments per planning block: 1 (linear, LSPB family), 2 (cubic families; the overlapped
  // windows overlap, each emits its first segment), 3 (three-segment blocks), m (spline-block),
  // 0 for global-spline (the whole path).
  int blockSize() const;

  // Appends knot P_k; throws Error when its time is not after the previous knot's.
  void push(const JointKnot<T>& knot);
  // The last pushed knot is the path end: plans the rest. Throws Error when the method needs more
  // knot segments (validate's wording).
  void finish();

  // Finished pieces, in time order.
  bool hasPiece() const { return outHead_ < out_.size(); }
  Piece<T> popPiece();

  // Knots currently buffered.
  int heldKnots() const { return static_cast<int>(window_.size() - head_); }

 private:
  using Values = std::array<T, kJoints>;  // one value per joint
  using Family = PlannerFamily;
  using Ends = EndRule;

  // --- Window access (global knot indices) ---
  const HeldKnot<T>& held(int k) const { return window_[head_ + (k - first_)]; }
  const JointKnot<T>& knot(int k) const { return held(k).knot; }
  const Segment<T>& segment(int k) const { return held(k).in; }  // P_{k−1}P_k
  // P_s … P_{s+segments}, as held.
  std::span<const HeldKnot<T>> knots(int s, int segments) const {
    return {window_.data() + head_ + (s - first_), static_cast<size_t>(segments + 1)};
  }
  bool has(int k) const { return k < pushed_; }
  // Whether n ≤ k, once that is known.
  std::optional<bool> endsBy(int k) const;
  const Values& slope(int k) const { return segment(k).slope; }  // m_k [rad/s]
  Values averaged(int k) const;                                  // eq. 11 at P_k [rad/s]

  // --- One block per call; false when the window does not allow it yet ---
  bool step();
  bool stepLinear();
  bool stepLspb();
  std::optional<bool> stepOuter();  // the first/last segment of Linear/LSPB ends; nullopt: inner
  bool stepSplineBlock();
  bool stepOverlapped();
  bool stepThreeSegment();

  // --- Emission ---
  // Appends a piece (coefficients zero) and returns it; or appends one with coefficients c.
  Piece<T>& emit(int segment, T t0, T duration, int degree, bool endsAtKnot);
  void emit(int segment, T t0, T duration, int degree,
            const std::array<Coefficients<T>, kJoints>& c, bool endsAtKnot);
  void emitLine(int s);
  void emitLspb(int s, const Values& v0, const Values& v1, T tb);
  T endBlendTime(int s, const Values& v0, const Values& v1) const;
  // tb [s] of segment P_sP_{s+1}, or Error when it lasts less than limits::kMinSegmentDuration
  // (from the blend ratio, or with `fromAlpha` from planner.alpha).
  T checkedBlend(int s, T tb, bool fromAlpha) const;
  // Solves the block of shape.segments segments from P_s and emits its first `emitted` segments;
  // returns the velocity at P_{s+emitted}.
  Values planVelocityBlock(int s, const BlockShape& shape, const Values& v0, const Values& vEnd,
                           int emitted);
  // The next block starts at P_k with velocity v; older knots are dropped.
  void advance(int k, const Values& v);

  PlannerSettings settings_;
  const MethodInfo* method_;  // the method's descriptor
  Family family_;
  Ends ends_;
  bool quarticEnds_;  // 4-3…4 and 4-3-2(3)…4
  int m_;             // block size [segments] (the whole path: beyond any n)

  // Knots P_first_ … P_{pushed_−1} are window_[head_ …]; the dropped front is erased once it is
  // at least half the vector, so that the storage is reused, not reallocated.
  std::vector<HeldKnot<T>> window_;
  size_t head_ = 0;
  int first_ = 0;                // index of the first held knot
  int pushed_ = 0;               // knots pushed so far
  std::optional<int> expected_;  // n given in advance
  std::optional<int> n_;         // n, once known
  bool finished_ = false;

  int start_ = 0;  // current block's start knot
  Values v_{};     // velocity at P_start_ [rad/s]
  int block_ = 0;  // current block's number
  VelocityBlock<T> solver_;
  // Finished pieces out_[outHead_ …]; cleared (capacity kept) once all are popped.
  std::vector<Piece<T>> out_;
  size_t outHead_ = 0;
};

// --- Construction: the method's family and ends, from its descriptor ---
template <class T>
OnlinePlanner<T>::OnlinePlanner(const PlannerSettings& settings, std::optional<int> segments)
    : settings_(settings),
      method_(&methodInfo(settings.method)),
      family_(method_->family),
      ends_(method_->ends),
      quarticEnds_(method_->quarticEnds),
      m_(method_->tunesBlockSize()          ? settings.blockSize
         : method_->blockSize == kWholePath ? std::numeric_limits<int>::max() / 4
                                            : method_->blockSize),
      expected_(segments) {
  if (segments) {
    validate(settings, *segments);
  } else {
    validateSettings(settings);
  }
  n_ = expected_;
}

template <class T>
int OnlinePlanner<T>::lookahead() const {
  return method_->lookahead;
}

template <class T>
int OnlinePlanner<T>::blockSize() const {
  return method_->blockSize == kWholePath ? 0 : m_;
}

// --- Input and output ---
template <class T>
void OnlinePlanner<T>::push(const JointKnot<T>& k) {
  if (finished_) throw Error("knot " + std::to_string(pushed_) + " pushed after finish()");
  if (expected_ && pushed_ > *expected_)
    throw Error("knot " + std::to_string(pushed_) + " is beyond the " + std::to_string(*expected_) +
                " knot segments the planner was given");
  if (pushed_ > 0) {
    const JointKnot<T>& previous = window_.back().knot;
    if (!(previous.t < k.t))
      throw Error("knot " + std::to_string(pushed_) + ": time " + fmt(static_cast<double>(k.t)) +
                  " s is not after the previous knot's " + fmt(static_cast<double>(previous.t)) +
                  " s");
    window_.push_back({k, segmentBetween(previous, k)});
  } else {
    window_.push_back({k, Segment<T>{}});
  }
  ++pushed_;
  while (step()) {
  }
}

template <class T>
void OnlinePlanner<T>::finish() {
  if (finished_) throw Error("finish() called twice");
  const int segments = pushed_ > 0 ? pushed_ - 1 : 0;
  if (expected_ && segments != *expected_)
    throw Error("the planner was given " + std::to_string(*expected_) + " knot segments, got " +
                std::to_string(segments));
  validate(settings_, segments);
  finished_ = true;
  n_ = segments;
  while (step()) {
  }
  if (start_ != segments)
    throw Error("internal: planner stopped at knot " + std::to_string(start_) + " of " +
                std::to_string(segments));
}

template <class T>
Piece<T> OnlinePlanner<T>::popPiece() {
  if (!hasPiece()) throw Error("popPiece() without a finished piece");
  Piece<T> piece = out_[outHead_++];
  if (outHead_ == out_.size()) {
    out_.clear();
    outHead_ = 0;
  }
  return piece;
}

// --- Window access ---
template <class T>
std::optional<bool> OnlinePlanner<T>::endsBy(int k) const {
  if (n_) return *n_ <= k;
  if (has(k + 1)) return false;
  return std::nullopt;
}

template <class T>
auto OnlinePlanner<T>::averaged(int k) const -> Values {
  const Values &left = slope(k), &right = slope(k + 1);
  Values v;
  for (int j = 0; j < kJoints; ++j) v[j] = (left[j] + right[j]) * T(0.5);
  return v;
}

// --- Steps ---
template <class T>
bool OnlinePlanner<T>::step() {
  if (n_ && start_ >= *n_) return false;
  if (!has(start_ + 1)) return false;
  switch (family_) {
    case Family::Linear:
      return stepLinear();
    case Family::Lspb:
      return stepLspb();
    case Family::SplineBlock:
      return stepSplineBlock();
    case Family::Overlapped:
      return stepOverlapped();
    case Family::Block434:
    case Family::Block353:
      return stepThreeSegment();
  }
  return false;
}

template <class T>
bool OnlinePlanner<T>::stepLinear() {
  emitLine(start_);
  advance(start_ + 1, slope(start_ + 1));
  return true;
}

template <class T>
bool OnlinePlanner<T>::stepLspb() {
  const int s = start_;
  const std::optional<bool> last = endsBy(s + 1);
  if (!last || (!*last && !has(s + 2))) return false;
  const Values v1 = *last ? Values{} : averaged(s + 1);
  const double r = method_->fixedBlendRatio.value_or(settings_.blendRatio);
  emitLspb(s, v_, v1, checkedBlend(s, T(r) * segment(s + 1).duration, false));
  advance(s + 1, v1);
  return true;
}

template <class T>
std::optional<bool> OnlinePlanner<T>::stepOuter() {
  const int s = start_;
  if (ends_ == Ends::Rest) return std::nullopt;
  // First segment: a line at slope m_1, or an LSPB from rest to v_1 by eq. 11.
  if (s == 0) {
    if (ends_ == Ends::Linear) {
      emitLine(0);
      advance(1, slope(1));
      return true;
    }
    if (!has(2)) return false;
    const Values v1 = averaged(1);
    emitLspb(0, Values{}, v1, endBlendTime(0, Values{}, v1));
    advance(1, v1);
    return true;
  }
  // Last segment: a line, or an LSPB from v_{n−1} to rest.
  const std::optional<bool> last = endsBy(s + 1);
  if (!last) return false;
  if (!*last) return std::nullopt;
  if (ends_ == Ends::Linear) {
    emitLine(s);
  } else {
    emitLspb(s, v_, Values{}, endBlendTime(s, v_, Values{}));
  }
  advance(s + 1, Values{});
  return true;
}

template <class T>
bool OnlinePlanner<T>::stepSplineBlock() {
  if (const std::optional<bool> outer = stepOuter()) return *outer;
  const int s = start_;
  const int off = ends_ == Ends::Rest ? 0 : 1;  // the inner path is P_off … P_{n−off}
  // Does the inner path end by the regular block end e? Linear ends must know whether P_{e+1}
  // is the path end (v_{n−1} = m_n differs from eq. 11); LSPB ends use eq. 11 there anyway.
  int e = s + m_;
  const std::optional<bool> shortPath = endsBy(ends_ == Ends::Linear ? e + 1 : e);
  if (!shortPath) return false;
  Values vEnd;
  if (*shortPath) {
    const int n = *n_;
    if (!has(n)) return false;
    e = n - off;
    vEnd = ends_ == Ends::Rest ? Values{} : ends_ == Ends::Linear ? slope(n) : averaged(e);
  } else {
    if (!has(e + 1)) return false;
    vEnd = averaged(e);
  }
  // Every segment a cubic, but the path's end segments in 4-3…4.
  using K = SegmentKind;
  const BlockShape shape{e - s, quarticEnds_ && s == 0 ? K::QuarticRestStart : K::Cubic,
                         quarticEnds_ && *shortPath ? K::QuarticRestEnd : K::Cubic};
  planVelocityBlock(s, shape, v_, vEnd, e - s);
  advance(e, vEnd);
  return true;
}

template <class T>
bool OnlinePlanner<T>::stepOverlapped() {
  if (const std::optional<bool> outer = stepOuter()) return *outer;
  const int s = start_;
  using K = SegmentKind;
  // Cubic + quadratic window P_s … P_{s+2}: v_{s+1} by eq. 14, the cubic P_sP_{s+1} comes out.
  auto window = [&] {
    if (!has(s + 2)) return false;
    advance(s + 1, planVelocityBlock(s, {2, K::Cubic, K::Quadratic}, v_, Values{}, 1));
    return true;
  };
  if (quarticEnds_) {
    if (s == 0) {
      // Start window [quartic, cubic, quadratic] gives v_1, v_2; n = 2, 3: one block to the end.
      const std::optional<bool> shortPath = endsBy(3);
      if (!shortPath) return false;
      if (!*shortPath) {
        if (!has(3)) return false;
        advance(
            2, planVelocityBlock(0, {3, K::QuarticRestStart, K::Quadratic}, Values{}, Values{}, 2));
        return true;
      }
      const int n = *n_;
      if (!has(n)) return false;
      planVelocityBlock(0, {n, K::QuarticRestStart, K::QuarticRestEnd}, Values{}, Values{}, n);
      advance(n, Values{});
      return true;
    }
    // End block [cubic, quartic] once P_{s+2} is known to be the end.
    const std::optional<bool> endBlock = endsBy(s + 2);
    if (!endBlock) return false;
    if (!*endBlock) return window();
    if (!has(s + 2)) return false;
    planVelocityBlock(s, {2, K::Cubic, K::QuarticRestEnd}, v_, Values{}, 2);
    advance(s + 2, Values{});
    return true;
  }
  // Rest and Linear ends fix the velocity at the inner path's end (0, m_n); LSPB ends use eq. 14
  // there too, with the quadratic over the last segment.
  if (ends_ != Ends::Lspb) {
    const int off = ends_ == Ends::Rest ? 0 : 1;
    const std::optional<bool> atEnd = endsBy(s + 1 + off);
    if (!atEnd) return false;
    if (*atEnd) {
      if (!has(s + 1 + off)) return false;
      const Values vEnd = ends_ == Ends::Rest ? Values{} : slope(s + 2);
      planVelocityBlock(s, {1, K::Cubic, K::Cubic}, v_, vEnd, 1);
      advance(s + 1, vEnd);
      return true;
    }
  }
  return window();
}

template <class T>
bool OnlinePlanner<T>::stepThreeSegment() {
  if (!n_) return false;
  const int s = start_, n = *n_;
  const bool linearEnds = n % 3 == 2;
  const int hi = linearEnds ? n - 1 : n;  // the blocks cover P_{n−hi} … P_hi
  // Linear first and last segments.
  if (linearEnds && (s == 0 || s == hi)) {
    emitLine(s);
    advance(s + 1, s == 0 ? slope(1) : Values{});
    return true;
  }
  // End state of the next block (or of a leftover quintic): v by eq. 11, m_n or 0; a = 0.
  const int e = s + 3 <= hi ? s + 3 : s + 1;
  if (!has(e < n ? e + 1 : e)) return false;
  const Values vEnd = e == n ? Values{} : e == hi ? slope(n) : averaged(e);
  std::array<Coefficients<T>, kJoints> c;
  if (e == s + 1) {
    // A leftover segment: one quintic.
    const Segment<T>& seg = segment(e);
    const auto inv = inversePowers<4>(seg.inverse);
    for (int j = 0; j < kJoints; ++j)
      c[j] = quintic(seg.duration, knot(s).q[j], seg.slope[j], v_[j], T(0), vEnd[j], T(0), inv);
    emit(s, knot(s).t, seg.duration, 5, c, true);
  } else if (family_ == Family::Block434) {
    using K = SegmentKind;
    planVelocityBlock(s, {3, K::QuarticRestStart, K::QuarticRestEnd}, v_, vEnd, 3);
  } else {
    const auto invA = inversePowers<2>(segment(s + 1).inverse);
    const auto invB = inversePowers<4>(segment(s + 2).inverse);
    const auto invC = inversePowers<2>(segment(s + 3).inverse);
    std::array<BlockPolynomials<T>, kJoints> block;
    for (int j = 0; j < kJoints; ++j)
      block[j] = threeFiveThree(knots(s, 3), invA, invB, invC, j, v_[j], vEnd[j]);
    constexpr std::array<int, 3> kDegrees{3, 5, 3};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < kJoints; ++j) c[j] = block[j][i];
      emit(s + i, knot(s + i).t, segment(s + i + 1).duration, kDegrees[i], c, true);
    }
  }
  advance(e, vEnd);
  return true;
}

// --- Emission ---
template <class T>
Piece<T>& OnlinePlanner<T>::emit(int segment, T t0, T duration, int degree, bool endsAtKnot) {
  Piece<T>& piece = out_.emplace_back();
  piece.t0 = t0;
  piece.duration = duration;
  piece.degree = degree;
  piece.segment = segment;
  piece.block = block_;
  piece.endsAtKnot = endsAtKnot;
  return piece;
}

template <class T>
void OnlinePlanner<T>::emit(int segment, T t0, T duration, int degree,
                            const std::array<Coefficients<T>, kJoints>& c, bool endsAtKnot) {
  emit(segment, t0, duration, degree, endsAtKnot).c = c;
}

template <class T>
void OnlinePlanner<T>::emitLine(int s) {
  const Values& m = slope(s + 1);
  std::array<Coefficients<T>, kJoints> c;
  for (int j = 0; j < kJoints; ++j) c[j] = linePolynomial(knot(s).q[j], m[j]);
  emit(s, knot(s).t, segment(s + 1).duration, 1, c, true);
}

template <class T>
void OnlinePlanner<T>::emitLspb(int s, const Values& v0, const Values& v1, T tb) {
  const Segment<T>& seg = segment(s + 1);
  const T t0 = knot(s).t;
  const LspbTiming<T> timing = lspbTiming(seg.duration, tb);
  // The pieces first, their coefficients then written in place (the linear part's into a spare
  // when there is none, BBPB).
  const bool hasLinear = T(0) < timing.linearTime;
  out_.reserve(out_.size() + 3);
  Piece<T>& in = emit(s, t0, tb, 2, false);
  std::array<Coefficients<T>, kJoints> spare;
  auto& linear = hasLinear ? emit(s, t0 + tb, timing.linearTime, 1, false).c : spare;
  Piece<T>& out = emit(s, t0 + timing.rest, tb, 2, true);
  for (int j = 0; j < kJoints; ++j)
    lspbParts(timing, knot(s).q[j], seg.delta[j], v0[j], knot(s + 1).q[j], v1[j], in.c[j],
              linear[j], out.c[j]);
}

template <class T>
T OnlinePlanner<T>::endBlendTime(int s, const Values& v0, const Values& v1) const {
  const Segment<T>& seg = segment(s + 1);
  if (!settings_.alpha) return checkedBlend(s, T(settings_.blendRatio) * seg.duration, false);
  Values w;
  for (int j = 0; j < kJoints; ++j) w[j] = (v0[j] + v1[j]) * T(0.5);
  return checkedBlend(s,
                      blendTimeForAcceleration(seg.duration, seg.delta, w, T(*settings_.alpha),
                                               s == 0 ? "first" : "last"),
                      true);
}

template <class T>
T OnlinePlanner<T>::checkedBlend(int s, T tb, bool fromAlpha) const {
  // Compared in double, so that the operation counts (cost/) count only the planning.
  const double blend = static_cast<double>(tb), floor = limits::kMinSegmentDuration;
  if (blend >= floor) return tb;
  const std::string cause =
      fromAlpha ? "planner.alpha = " + fmt(*settings_.alpha)
      : method_->fixedBlendRatio  // 1/2, the one fixed ratio (tests/plan/method_test.cpp)
          ? std::string(method_->id) + " (blends of half a segment)"
          : "planner.blend_ratio = " + fmtBeside(settings_.blendRatio, 0.5);
  throw Error(
      cause + " makes the blends of knot segment " + std::to_string(s + 1) + " (P" +
      std::to_string(s) + " to P" + std::to_string(s + 1) + ") last " + fmtBeside(blend, floor) +
      " s, less than the " + fmtBeside(floor, blend) + " s TrajLab plans (" +
      (fromAlpha ? "a smaller planner.alpha" : "a larger blend ratio or longer segments") + ")");
}

template <class T>
auto OnlinePlanner<T>::planVelocityBlock(int s, const BlockShape& shape, const Values& v0,
                                         const Values& vEnd, int emitted) -> Values {
  // Knot velocities of both joints, then each emitted segment's polynomial from them.
  solver_.solve(knots(s, shape.segments), shape, v0, vEnd);
  for (int i = 0; i < emitted; ++i) {
    const SegmentKind kind = shape.kind(i);
    const Segment<T>& seg = segment(s + i + 1);
    std::array<Coefficients<T>, kJoints> c;
    if (kind == SegmentKind::Quadratic)
      throw Error("internal: a quadratic look-ahead segment emitted");
    if (kind == SegmentKind::Cubic) {
      const auto inv = inversePowers<2>(seg.inverse);
      for (int j = 0; j < kJoints; ++j)
        c[j] = hermiteCubic(knot(s + i).q[j], seg.slope[j], solver_.velocity(j, i),
                            solver_.velocity(j, i + 1), inv);
    } else {
      const auto inv = inversePowers<3>(seg.inverse);
      for (int j = 0; j < kJoints; ++j) {
        const T va = solver_.velocity(j, i), vb = solver_.velocity(j, i + 1), m = seg.slope[j];
        const T a0 = kind == SegmentKind::QuarticRestStart
                         ? T(0)
                         : quarticStartAcceleration(m, va, vb, T(0), inv);
        c[j] = quarticFromStartAcceleration(seg.duration, knot(s + i).q[j], m, va, a0, vb, inv);
      }
    }
    emit(s + i, knot(s + i).t, seg.duration, kind == SegmentKind::Cubic ? 3 : 4, c, true);
  }
  Values out;
  for (int j = 0; j < kJoints; ++j) out[j] = solver_.velocity(j, emitted);
  return out;
}

template <class T>
void OnlinePlanner<T>::advance(int k, const Values& v) {
  start_ = k;
  v_ = v;
  ++block_;
  head_ += static_cast<size_t>(start_ - first_);
  first_ = start_;
  if (head_ > 0 && 2 * head_ >= window_.size()) {
    window_.erase(window_.begin(), window_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
}

extern template class OnlinePlanner<double>;

}  // namespace trajlab
