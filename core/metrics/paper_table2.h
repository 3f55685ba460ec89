#pragma once
// The paper's own Table 2 (joint θ2, the Fig. 6 example), to show beside TrajLab's values.
// Units as printed: deg, cm, deg/s, deg/s². An impulsive acceleration is printed as δ(t).

#include <optional>
#include <string_view>

#include "plan/method.h"

namespace trajlab {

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

// The paper's row for a method, or empty for the methods it does not list.
std::optional<PaperRow> paperTable2(Method method);

}  // namespace trajlab
