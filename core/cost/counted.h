#pragma once
// Counted: a double that counts every arithmetic operation done on it. The planners and the
// evaluator are templates over their number type, so running them on Counted counts the very code
// TrajLab runs — there is no separate cost model to drift from it.
//
//   OpCounts counts = countOperations([&] { planBatch(settings, countedKnots); });

#include <cmath>

#include "cost/op_counts.h"

namespace trajlab {

class Counted {
 public:
  Counted() = default;
  Counted(double v) : v_(v) {}  // constants are free (they sit in the code)  NOLINT
  explicit operator double() const { return v_; }
  double value() const { return v_; }

  // The counter of the running thread; countOperations() resets and reads it.
  static OpCounts& counts() {
    thread_local OpCounts c;
    return c;
  }

  friend Counted operator+(Counted a, Counted b) { return ++counts().add, Counted(a.v_ + b.v_); }
  friend Counted operator-(Counted a, Counted b) { return ++counts().add, Counted(a.v_ - b.v_); }
  friend Counted operator*(Counted a, Counted b) { return ++counts().mul, Counted(a.v_ * b.v_); }
  friend Counted operator/(Counted a, Counted b) { return ++counts().div, Counted(a.v_ / b.v_); }
  Counted operator-() const { return ++counts().add, Counted(-v_); }
  Counted& operator+=(Counted b) { return *this = *this + b; }
  Counted& operator-=(Counted b) { return *this = *this - b; }
  Counted& operator*=(Counted b) { return *this = *this * b; }
  Counted& operator/=(Counted b) { return *this = *this / b; }

  friend bool operator<(Counted a, Counted b) { return ++counts().cmp, a.v_ < b.v_; }
  friend bool operator>(Counted a, Counted b) { return ++counts().cmp, a.v_ > b.v_; }
  friend bool operator<=(Counted a, Counted b) { return ++counts().cmp, a.v_ <= b.v_; }
  friend bool operator>=(Counted a, Counted b) { return ++counts().cmp, a.v_ >= b.v_; }
  friend bool operator==(Counted a, Counted b) { return ++counts().cmp, a.v_ == b.v_; }
  friend bool operator!=(Counted a, Counted b) { return ++counts().cmp, a.v_ != b.v_; }

  friend Counted sqrt(Counted a) { return ++counts().sqrt, Counted(std::sqrt(a.v_)); }
  friend Counted abs(Counted a) { return ++counts().cmp, Counted(std::abs(a.v_)); }

 private:
  double v_ = 0;
};

// Runs `work` and returns the operations it did on Counted values (in this thread).
template <class Work>
OpCounts countOperations(Work&& work) {
  const OpCounts before = Counted::counts();
  work();
  return Counted::counts() - before;
}

}  // namespace trajlab
