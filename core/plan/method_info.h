#pragma once
// A method's descriptor: everything TrajLab knows about a planning method (names, wire code,
// colour, planner family and end rules, tunables, the paper's rows), one table in method.cpp.
// A method is chosen by its id (files, CLI) and shown by its paper notation (GUI).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "plan/method_id.h"

namespace trajlab {

// How the on-line planner plans the segments between the path's first and last (plan/
// online_planner.h has the rules of each).
enum class PlannerFamily {
  Linear,       // a line per segment
  Lspb,         // an LSPB per segment, knot velocities by eq. 11
  SplineBlock,  // cubic spline blocks, block-end velocities by eq. 11
  Overlapped,   // cubics with knot velocities from overlapped cubic + quadratic windows (eq. 14)
  Block434,     // blocks of three segments: quartic, cubic, quartic
  Block353,     // blocks of three segments: cubic, quintic, cubic
};

// How the path's first and last segments are planned.
enum class EndRule {
  Rest,    // by the family, from and to rest
  Linear,  // lines at the end slopes (constant-velocity start and stop)
  Lspb,    // LSPBs from and to rest (tb by planner.blend_ratio or planner.alpha)
};

// Values of MethodInfo::blockSize besides a number of segments.
inline constexpr int kWholePath = 0;        // one block over the whole path (offline)
inline constexpr int kTunedBlockSize = -1;  // planner.block_size

// The settings of PlannerSettings a method reads (the parameter panel greys the others).
struct MethodTunables {
  bool blendRatio = false;  // planner.blend_ratio
  bool alpha = false;       // planner.alpha (the LSPB ends' acceleration)
};

// The paper's Table 1 formula: per operation the {A, B, C, D} of [(A + B·h)n + C + D·h].
struct PaperCostRow {
  std::array<double, 4> add, mul, div;
};

// The paper's Table 2 row (joint θ2, the Fig. 6 example). Units as printed: deg, cm, deg/s,
// deg/s². An impulsive acceleration is printed as δ(t).
struct PaperRow {
  double maxPathErrorDeg;              // max path error, joint space [deg]
  double maxPathErrorCm;               // max path error, Cartesian space [cm]
  double meanPathErrorDeg;             // mean path error, joint space [deg]
  double meanPathErrorCm;              // mean path error, Cartesian space [cm]
  double maxVelDegS;                   // max joint velocity [deg/s]
  double meanVelDegS;                  // mean joint velocity [deg/s]
  std::optional<double> maxAccDegS2;   // max joint acceleration [deg/s²]; empty: δ(t)
  std::optional<double> meanAccDegS2;  // mean joint acceleration [deg/s²]; empty: δ(t)
};

// A method's descriptor. The members without a default must be given (the compiler warns of a
// missing one, tests/plan/method_test.cpp checks every descriptor is complete).
struct MethodInfo {
  Method method;
  std::string_view id;       // "lspb+cubic"
  std::string_view name;     // the paper's notation, "LSPB + 3-3…3"
  std::string_view summary;  // one line for tooltips and --help
  int minSegments;           // fewest knot segments n the method accepts
  bool inPaper;              // false for spline-block and global-spline
  int wireCode;              // CONFIG's method code (1 … 255), fixed forever; 0: not streamable
  std::uint32_t color;       // 0xRRGGBB, the method's colour in every view
  // The planner: family, end rules, look-ahead [knots beyond a block's last knot] and block size
  // [segments] (kWholePath, kTunedBlockSize).
  PlannerFamily family;
  EndRule ends;
  bool quarticEnds;  // first and last segments quartics at zero acceleration (4-3…4, 4-3-2(3)…4)
  int lookahead;
  int blockSize;
  std::optional<double> fixedBlendRatio = {};  // r = tb/tf the method fixes (bbpb: 1/2)
  MethodTunables tunables = {};
  std::optional<PaperCostRow> paperTable1 = {};  // the paper's Table 1 formula, if it has one
  std::optional<PaperRow> paperTable2 = {};      // the paper's Table 2 row, if it has one

  bool tunesBlockSize() const { return blockSize == kTunedBlockSize; }
};

// Every method, in the order of the paper's Table 2 followed by the extensions.
const std::vector<MethodInfo>& allMethods();
const MethodInfo& methodInfo(Method method);
// Throws Error "unknown planner method 'x' (known: linear, cubic, …)".
Method methodFromId(std::string_view id);
// Every method's id in the list's order, as messages list them: "linear, cubic, …".
std::string methodIdList();

}  // namespace trajlab
