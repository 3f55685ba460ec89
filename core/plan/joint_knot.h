#pragma once
// A knot as the joint-space planner sees it: a time and the joint values there.

#include <array>

namespace trajlab {

constexpr int kJoints = 2;  // the SCARA's two axes; every joint is planned independently

template <class T>
struct JointKnot {
  T t{};                       // knot time [s]
  std::array<T, kJoints> q{};  // joint values at the knot [rad]
};

}  // namespace trajlab
