#include "teach/method_explanation.h"

#include <map>

#include "common/error.h"
#include "plan/method.h"
#include "plan/online_planner.h"
#include "plan/planner_settings.h"
#include "teach/math_markup.h"

namespace trajlab {

namespace {

// --- The corrected equations (paper-notes, "Building blocks"), in math_markup.h's markup ---
const Equation kLine{"Line (one per segment)",
                     R"(f(t) = Θ_{i−1} + m_i(t − t_{i−1}),\quad m_i = \frac{Δ_i}{T_{i−1}})"};
const Equation kHermite{"Hermite cubic on one segment (eqs. 7–9)",
                        R"(f(u) &= C_0 + C_1u + C_2u^2 + C_3u^3
u &= \frac{t − t_{m−1}}{T} ∈ [0, 1],\quad T = T_{m−1},\quad Δ = Θ_m − Θ_{m−1}
C_0 &= Θ_{m−1},\quad C_1 = T·v_{m−1}
C_2 &= 3Δ − (v_m + 2v_{m−1})T
C_3 &= −2Δ + (v_m + v_{m−1})T)"};
const Equation kEq11{
    "Block-end velocity (eq. 11, correct as printed)",
    R"(v = \frac{1}{2}(m_{\text{left}} + m_{\text{right}})\quad\text{(the average of the adjacent slopes)})"};
const Equation kEq10{
    "Interior knot of a two-segment block (eq. 10, corrected)",
    R"(v_b = \frac{3\frac{T_b}{T_a}(Θ_b − Θ_a) + 3\frac{T_a}{T_b}(Θ_c − Θ_b) − v_aT_b − v_cT_a}{2(T_a + T_b)})"};
const Equation kSplineRow{
    "Interior knot of a spline block (one row of the tridiagonal system)",
    R"(\frac{v_a}{T_a} + 2v_b\frac{T_a + T_b}{T_aT_b} + \frac{v_c}{T_b} = \frac{3Δ_b}{T_a^2} + \frac{3Δ_c}{T_b^2})"};
const Equation kQuadratic{"Quadratic of the overlapped window (eqs. 12–13)",
                          R"(f(u) &= C_0 + C_1u + C_2u^2
C_0 &= Θ_{2k−1},\quad C_1 = T·v_{2k−1}
C_2 &= Δ − T·v_{2k−1})"};
const Equation kEq14{
    "Overlapped knot velocity (eq. 14, corrected)",
    R"(v_b = \frac{\frac{T_a}{T_b}(Θ_c − Θ_b) + 3\frac{T_b}{T_a}(Θ_b − Θ_a) − T_bv_a}{T_a + 2T_b})"};
const Equation kQuartic{"Quartic end segment",
                        R"(f(0) = Θ_0,\quad f′(0) = T·v_0,\quad f″(0) = T^2a_0
f(1) = Θ_1,\quad f′(1) = T·v_1)"};
const Equation kStartBlock{
    "Start block [quartic, cubic], $a_0 = 0$",
    R"(v_1 = \frac{3\frac{T_0}{T_1}Δ_2 + 6\frac{T_1}{T_0}Δ_1 − 3T_1v_0 − T_0v_2}{2T_0 + 3T_1})"};
const Equation kEndBlock{
    "End block [cubic, quartic], $a_n = 0$ (time reversal of the start block)",
    R"(v_{n−1} &= \frac{3\frac{T_b}{T_a}Δ_{n−1} + 6\frac{T_a}{T_b}Δ_n − 3T_av_n − T_bv_{n−2}}{3T_a + 2T_b}
T_a &= T_{n−2},\quad T_b = T_{n−1})"};
const Equation kLspb{
    "LSPB on one segment (eqs. 15–17, corrected), $t_f = T_{i−1}$, $0 < t_b ≤ t_f/2$",
    R"(V_i &= \frac{Δ_i − t_b(v_{i−1} + v_i)/2}{t_f − t_b}
f(τ) &= \cases{Θ_{i−1} + v_{i−1}τ + (V_i − v_{i−1})\frac{τ^2}{2t_b} & 0 ≤ τ ≤ t_b\quad(15) \\ )"
    R"(Θ_{i−1} + (v_{i−1} − V_i)\frac{t_b}{2} + V_iτ & t_b ≤ τ ≤ t_f − t_b\quad(16) \\ )"
    R"(Θ_i + v_i(τ − t_f) + (v_i − V_i)\frac{(τ − t_f)^2}{2t_b} & t_f − t_b ≤ τ ≤ t_f\quad(17)})"};
const Equation kThreeSegment{
    "Three-segment block (section 2.3): a small linear system of 14 conditions",
    R"(6 &\quad\text{positions at both ends of each of the 3 segments}
4 &\quad\text{velocity and acceleration at both block ends}
4 &\quad\text{velocity and acceleration continuity at the 2 interior knots}
14 &\quad\text{in all: the coefficients of the pieces (degrees 4 + 3 + 4 or 3 + 5 + 3)})"};

// --- The paper's misprints (paper-notes) ---
const std::string kTimesV =
    "Eqs. 8, 9 and 13 print “$T − v$” for the product $T·v$; the end slope of segment $m$ is "
    "$T_{m−1}·v_m$.";
const std::string kEq10Sign = "Eq. 10: the printed sign of the second term is wrong.";
const std::string kEq14Squared =
    "Eq. 14: the printed time factors must be squared; the printed form is dimensionally "
    "inconsistent.";
const std::string kLspbNames =
    "Eqs. 15–17: the printed “$v_1$” is the linear-part velocity $V_i$, “$tb_1$” is the blend time "
    "$t_b$ of segment $i$, and the “$u$” there is local time $τ ∈ [0, t_f]$ in seconds.";
const std::string kEq17 =
    "Eq. 17 has the wrong sign of $(v_i − V_i)$ and $Θ_{i−1}$ for $Θ_i$, so it never reaches "
    "$Θ_i$.";

// --- Table 2 findings (paper-notes, "The paper's example") ---
const std::string kNothingParticular =
    "Table 2 lists it; the notes TrajLab follows record nothing particular about its row.";
const std::string kMixedHeadline =
    "The paper's headline: the mixed Linear + (overlapped) cubic methods with short end segments "
    "give the smallest path error. It holds robustly under the time-synchronous error; the "
    "difference between the two mixed variants is small and depends on the scenario.";
const std::string kLspbFinding =
    "Table 2's LSPB and BBPB maxima, with the linear row, pin down TrajLab's reconstruction of "
    "the paper's lost example (Fig. 6).";

// One method's texts; the look-ahead number is filled in from the planner.
struct Text {
  Method method;
  std::string summary;
  std::vector<std::string> segments;
  std::string boundaryConditions;
  std::string continuity;
  std::string lookaheadReason;
  std::vector<Equation> equations;
  std::vector<std::string> misprints;
  std::string paperFinding;
};

// What the two three-segment blocks (4-3-4…, 3-5-3…) share.
constexpr const char* kThreeSegmentLineEnds =
    "$n$ mod 3 = 2 (the paper's $n = 8$): first and last segments degree 1 (lines), the blocks "
    "between "
    "start and end with their slopes";
constexpr const char* kThreeSegmentQuinticEnd =
    "$n$ mod 3 = 1: the last segment is degree 5 (a quintic) with the same block-end rule";
constexpr const char* kThreeSegmentBoundaries =
    "Block-end velocity by eq. 11 and block-end acceleration 0; $v = a = 0$ at the path ends.";
constexpr const char* kThreeSegmentContinuity =
    "C2 inside blocks and also at block ends (acceleration 0 on both sides), although the paper "
    "says continuity is lost there: no shared $(v, a)$ rule can lose it. With line ends "
    "($n$ mod 3 = 2) the velocity jumps at start and stop.";
constexpr const char* kThreeSegmentLookahead =
    "a block's end velocity is eq. 11's average at its last knot, which needs the next slope.";

std::vector<Text> texts() {
  const std::string cubicBlocks =
      "segments between: degree 3 (Hermite cubics) in blocks of 2 segments";
  return {
      {Method::Linear,
       "A straight line between each pair of knots: the simplest method, with a velocity jump at "
       "every knot.",
       {"every segment: degree 1 (a line from $P_{i−1}$ to $P_i$)"},
       "Positions at the knots only; no velocity condition: the robot jumps from rest to $m_1$ at "
       "$t_0$ and from $m_n$ to rest at $t_n$.",
       "C0 only: the velocity jumps at every knot and at start and stop (acceleration impulses "
       "$δ(t)$).",
       "a line needs only its own two knots.",
       {kLine},
       {},
       "TrajLab's reconstruction of the paper's lost example (Fig. 6) was fitted to this row (with "
       "the LSPB and BBPB maxima). Its mean-acceleration column counts the velocity jumps: mean "
       "$|a|$ "
       "plus $Σ|Δv|$ / duration reproduces it."},
      {Method::Cubic,
       "Cubic pieces in blocks of two segments: velocities averaged at the block ends, chosen "
       "inside a block so that the acceleration is continuous.",
       {"every segment: degree 3 (a Hermite cubic)",
        "blocks of 2 segments: $(P_0P_2), (P_2P_4), …$",
        "odd $n$: the last block is a single cubic"},
       "Positions at both ends of every segment; $v_0 = v_n = 0$; block-end velocities by eq. 11; "
       "the velocity at a block's middle knot by eq. 10 (acceleration continuity there).",
       "C2 inside blocks, C1 at block ends (the acceleration jumps there); starts and ends at "
       "rest.",
       "a block's end velocity is eq. 11's average of the slopes on both sides of its last knot, "
       "so the knot after the block is needed (or the path end, where $v_n = 0$).",
       {kHermite, kEq11, kEq10},
       {kTimesV, kEq10Sign},
       "Table 2's maximum acceleration for 3-3…3 (472 deg/s²) contradicts the paper's own other "
       "columns: from rest, such a cubic needs at least about 660 deg/s² at $t = 0$; no reading "
       "reproduces it."},
      {Method::CubicQuarticEnds,
       "3-3…3 with quartic first and last segments, so that the motion starts and stops with zero "
       "acceleration.",
       {"first segment $P_0P_1$: degree 4 (quartic, $a_0 = 0$), part of the first block",
        cubicBlocks + ", as 3-3…3",
        "last segment $P_{n−1}P_n$: degree 4 (quartic, $a_n = 0$), part of the last block",
        "odd $n$: blocks $(P_0P_2), …, (P_{n−3}P_{n−1})$, then the last quartic alone with "
        "$v_{n−1}$ by eq. 11; $n = 2$: one block of two quartics"},
       "As 3-3…3 ($v_0 = v_n = 0$, eq. 11 at block ends, eq. 10 inside), plus zero acceleration "
       "at $t_0$ and $t_n$: $v_1$ and $v_{n−1}$ come from the start and end block formulas.",
       "C2 inside blocks, C1 at block ends; the acceleration is 0 at start and stop, so the motion "
       "leaves and reaches rest without an acceleration jump.",
       "as 3-3…3: a block's end velocity by eq. 11 needs the slope after the block's last knot.",
       {kHermite, kQuartic, kStartBlock, kEndBlock, kEq11, kEq10},
       {kTimesV, kEq10Sign},
       kNothingParticular},
      {Method::Overlapped,
       "Overlapped cubic spline: each knot velocity from a sliding window of a cubic and a "
       "quadratic, then a cubic per segment.",
       {"every segment: degree 3 (a Hermite cubic)",
        "each $v_j$ from the window [cubic $P_{j−1}P_j$, quadratic $P_jP_{j+1}$] (degree 2, used "
        "only to find $v_j$)"},
       "Positions at both ends of every segment; $v_0 = 0$, then $v_j$ by eq. 14 for $j = 1…n − 1$ "
       "(acceleration continuity between the window's cubic and quadratic), $v_n = 0$.",
       "C1 everywhere; the acceleration jumps at all knots. Starts and ends at rest.",
       "the window that gives $v_j$ ends at $P_{j+1}$, and it emits its cubic at once.",
       {kHermite, kQuadratic, kEq14},
       {kTimesV, kEq14Squared},
       "Table 2's maximum acceleration for 3-2(3)…3 (513 deg/s²) contradicts the paper's own other "
       "columns: from rest, such a cubic needs at least about 660 deg/s² at $t = 0$; no reading "
       "reproduces it."},
      {Method::OverlappedQuarticEnds,
       "3-2(3)…3 with quartic first and last segments, so that the motion starts and stops with "
       "zero acceleration.",
       {"first segment $P_0P_1$: degree 4 (quartic, $v_0 = a_0 = 0$)",
        "segments $2…n − 1$: degree 3 (Hermite cubics)",
        "last segment $P_{n−1}P_n$: degree 4 (quartic, $v_n = a_n = 0$)",
        "$n = 2$: [quartic, quartic]; $n = 3$: [quartic, cubic, quartic], one block each"},
       "Start window [quartic $P_0P_1$, cubic $P_1P_2$, quadratic $P_2P_3$] with acceleration "
       "continuity at $P_1$ and $P_2$ gives $v_1$, $v_2$; eq. 14 for $P_3…P_{n−2}$; the end block "
       "[cubic, quartic] gives $v_{n−1}$ ($v_n = a_n = 0$).",
       "C1 everywhere; the acceleration is 0 at start and stop and continuous at $P_1$ and "
       "$P_{n−1}$; "
       "at the other knots it jumps, as in 3-2(3)…3.",
       "whether a window's last knot is the path end decides between eq. 14 and the end block, so "
       "one more knot (or the path end) must be in.",
       {kHermite, kQuartic, kQuadratic, kEq14, kEndBlock},
       {kTimesV, kEq14Squared},
       kNothingParticular},
      {Method::Block434,
       "Blocks of three segments — quartic, cubic, quartic — each solved as a small linear system.",
       {"blocks of 3 segments: degree 4, 3, 4 (quartic, cubic, quartic)", kThreeSegmentLineEnds,
        kThreeSegmentQuinticEnd},
       kThreeSegmentBoundaries,
       kThreeSegmentContinuity,
       kThreeSegmentLookahead,
       {kThreeSegment, kEq11},
       {},
       "Its Cartesian path errors in Table 2 (1.453 / 0.411 cm) do not fit the same row's joint "
       "errors; no reading reproduces them."},
      {Method::Block353,
       "Blocks of three segments — cubic, quintic, cubic — each solved as a small linear system.",
       {"blocks of 3 segments: degree 3, 5, 3 (cubic, quintic, cubic)", kThreeSegmentLineEnds,
        kThreeSegmentQuinticEnd},
       kThreeSegmentBoundaries,
       kThreeSegmentContinuity,
       kThreeSegmentLookahead,
       {kThreeSegment, kEq11},
       {},
       kNothingParticular},
      {Method::Lspb,
       "Linear segments with parabolic blends: each segment a line at constant velocity, with a "
       "parabola at each end that changes the velocity.",
       {"every segment: a degree-2 blend (parabola) of $t_b = r·t_f$ at each end and a degree-1 "
        "line between ($r$ = `planner.blend_ratio`, default 0.25)"},
       "Knot velocities by eq. 11 ($v_0 = v_n = 0$); each segment reaches its knots' positions and "
       "velocities.",
       "C1: the velocity is continuous, starting and ending at rest; the acceleration is piecewise "
       "constant, $(V_i − v_{i−1})/t_b$ and $(v_i − V_i)/t_b$ in the blends and 0 on the line.",
       "a segment's end velocity $v_i$ is eq. 11's average of $m_i$ and $m_{i+1}$, so $P_{i+1}$ is "
       "needed.",
       {kLspb, kEq11},
       {kLspbNames, kEq17},
       kLspbFinding},
      {Method::Bbpb,
       "Bang-bang parabolic blends: LSPB with $t_b = t_f/2$, two parabolas per segment and no "
       "line.",
       {"every segment: two degree-2 parabolas of $t_f/2$ each (LSPB with $r = 1/2$)"},
       "Knot velocities by eq. 11 ($v_0 = v_n = 0$); each segment reaches its knots' positions and "
       "velocities.",
       "C1: the velocity is continuous, starting and ending at rest; the acceleration is piecewise "
       "constant and jumps at the knots and mid-segment.",
       "a segment's end velocity $v_i$ is eq. 11's average of $m_i$ and $m_{i+1}$, so $P_{i+1}$ is "
       "needed.",
       {kLspb, kEq11},
       {kLspbNames, kEq17},
       kLspbFinding},
      {Method::LspbCubic,
       "LSPB first and last segments from and to rest, 3-3…3 cubic blocks between.",
       {"first segment $P_0P_1$: LSPB from rest (parabola, line, parabola)",
        cubicBlocks + " from $P_1$ (3-3…3)", "last segment $P_{n−1}P_n$: LSPB to rest"},
       "$v_0 = v_n = 0$; $v_1$ and $v_{n−1}$ by eq. 11, as are the block ends; eq. 10 inside "
       "blocks; $t_b = r·t_f$, or, with `planner.alpha`, the blend time that makes $|V/t_b| = α$.",
       "C1 everywhere, starting and ending at rest; C2 inside the cubic blocks; the acceleration "
       "jumps at the blends' ends and at block ends.",
       "the first segment ends at $v_1$ by eq. 11, which needs $P_2$, and each cubic block's end "
       "velocity needs the knot after it.",
       {kLspb, kHermite, kEq11, kEq10},
       {kLspbNames, kEq17, kTimesV, kEq10Sign},
       kNothingParticular},
      {Method::LspbOverlapped,
       "LSPB first and last segments from and to rest, 3-2(3)…3 overlapped cubics between.",
       {"first segment $P_0P_1$: LSPB from rest (parabola, line, parabola)",
        "segments $2…n − 1$: degree 3 (Hermite cubics), $v_j$ by eq. 14 windows",
        "last segment $P_{n−1}P_n$: LSPB to rest"},
       "$v_0 = v_n = 0$; $v_1$ by eq. 11, then eq. 14 for $j = 2…n − 1$; $t_b = r·t_f$, or, with "
       "`planner.alpha`, the blend time that makes $|V/t_b| = α$.",
       "C1 everywhere, starting and ending at rest; the acceleration jumps at the knots and at the "
       "blends' ends.",
       "the first segment ends at $v_1$ by eq. 11, which needs $P_2$; the eq. 14 windows after it "
       "need "
       "nothing beyond themselves.",
       {kLspb, kHermite, kQuadratic, kEq14, kEq11},
       {kLspbNames, kEq17, kTimesV, kEq14Squared},
       kNothingParticular},
      {Method::LinearCubic,
       "Linear first and last segments (the robot starts and stops at constant velocity), 3-3…3 "
       "cubic blocks between.",
       {"first segment $P_0P_1$: degree 1 (line)", cubicBlocks + " from $P_1$ (3-3…3)",
        "last segment $P_{n−1}P_n$: degree 1 (line)"},
       "$v_1 = m_1$ and $v_{n−1} = m_n$ (the lines' slopes); block ends by eq. 11, eq. 10 inside "
       "blocks.",
       "The velocity jumps only at $t_0$ and $t_n$ (impulses $δ(t)$ at start and stop); C1 at "
       "$P_1$ and $P_{n−1}$; C2 inside the cubic blocks, C1 at their ends.",
       "a block ending at $P_k$ takes eq. 11's average there unless $P_{k+1}$ is the path end, "
       "where $v_{n−1} = m_n$; telling the two apart needs $P_{k+2}$ (or the path end).",
       {kLine, kHermite, kEq11, kEq10},
       {kTimesV, kEq10Sign},
       kMixedHeadline},
      {Method::LinearOverlapped,
       "Linear first and last segments (the robot starts and stops at constant velocity), "
       "3-2(3)…3 overlapped cubics between.",
       {"first segment $P_0P_1$: degree 1 (line)",
        "segments $2…n − 1$: degree 3 (Hermite cubics), $v_j$ by eq. 14 windows",
        "last segment $P_{n−1}P_n$: degree 1 (line)"},
       "$v_1 = m_1$ and $v_{n−1} = m_n$ (the lines' slopes); $v_j$ by eq. 14 for $j = 2…n − 2$.",
       "The velocity jumps only at $t_0$ and $t_n$ (impulses $δ(t)$ at start and stop); C1 "
       "elsewhere, "
       "with acceleration jumps at the interior knots.",
       "$v_j$ by eq. 14 needs the window's last knot $P_{j+1}$; whether that is the path end "
       "(then $v_{n−1} = m_n$ instead) needs one more knot.",
       {kLine, kHermite, kQuadratic, kEq14},
       {kTimesV, kEq14Squared},
       kMixedHeadline},
      {Method::SplineBlock,
       "TrajLab's extension (not in the paper): cubic spline blocks of $m$ segments; $m = 2$ is "
       "3-3…3, $m = n$ the offline global spline.",
       {"every segment: degree 3 (a Hermite cubic)",
        "blocks of $m$ segments (`planner.block_size`) from $P_0$: block ends at "
        "$P_0, P_m, P_{2m}, …, P_n$; a shorter last block when $m$ does not divide $n$"},
       "$v_0 = v_n = 0$; block-end velocities by eq. 11; the $m − 1$ interior knots of a block by "
       "the "
       "tridiagonal spline system.",
       "C2 inside blocks, C1 at block ends; starts and ends at rest.",
       "a block's end velocity by eq. 11 needs the slope after the block's last knot.",
       {kHermite, kEq11, kSplineRow},
       {kTimesV, kEq10Sign + " (the $m = 2$ case of the spline row)"},
       "Not in the paper: Table 2 has no row for it."},
      {Method::GlobalSpline,
       "TrajLab's extension (not in the paper): the offline clamped cubic spline through all "
       "knots, the baseline the paper's introduction argues against.",
       {"every segment: degree 3, one clamped spline through every knot"},
       "$v_0 = v_n = 0$; every interior knot velocity from one tridiagonal system over the whole "
       "path.",
       "C2 everywhere; starts and ends at rest.",
       "the whole path is one block, so nothing comes out before its last knot is in (offline).",
       {kHermite, kSplineRow},
       {kTimesV},
       "Not in the paper's Table 2: it is the offline reference, which needs the whole path before "
       "the first piece."},
  };
}

int plannerLookahead(Method method) {
  PlannerSettings settings;
  settings.method = method;
  return OnlinePlanner<double>(settings).lookahead();
}

std::string lookaheadLead(int knots) {
  return std::to_string(knots) + (knots == 1 ? " knot" : " knots") +
         " beyond a block's last knot: ";
}

// Every text of `e` parsed once, so that a markup error in the table is found at the first
// explain(), naming the method (tests walk every method).
void checkMarkup(const MethodInfo& info, const MethodExplanation& e) {
  try {
    for (const std::string* prose :
         {&e.summary, &e.boundaryConditions, &e.continuity, &e.lookaheadWhy, &e.paperFinding})
      parseProse(*prose);
    for (const std::string& s : e.segments) parseProse(s);
    for (const std::string& s : e.misprints) parseProse(s);
    for (const Equation& eq : e.equations) {
      parseProse(eq.name);
      parseEquation(eq.text);
    }
  } catch (const Error& error) {
    throw Error("the explanation of method '" + std::string(info.id) + "': " + error.what());
  }
}

std::map<Method, MethodExplanation> buildTable() {
  std::map<Method, MethodExplanation> table;
  for (Text& t : texts()) {
    const int lookahead = plannerLookahead(t.method);
    MethodExplanation e{std::move(t.summary),
                        std::move(t.segments),
                        std::move(t.boundaryConditions),
                        std::move(t.continuity),
                        lookahead,
                        lookaheadLead(lookahead) + t.lookaheadReason,
                        std::move(t.equations),
                        std::move(t.misprints),
                        std::move(t.paperFinding)};
    checkMarkup(methodInfo(t.method), e);
    table[t.method] = std::move(e);
  }
  return table;
}

}  // namespace

const MethodExplanation& explain(Method method) {
  static const std::map<Method, MethodExplanation> table = buildTable();
  const auto it = table.find(method);
  if (it == table.end())
    throw Error("no explanation for planner method " + std::to_string(static_cast<int>(method)));
  return it->second;
}

}  // namespace trajlab
