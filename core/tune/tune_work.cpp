#include "tune/tune_work.h"

#include <algorithm>

#include "common/error.h"
#include "common/limits.h"
#include "pipeline/compare.h"

namespace trajlab {

namespace {

// "1e+09 knots and servo samples TrajLab plans in one sweep or optimisation".
std::string limitText(double maxWork) {
  return fmt(maxWork) + " knots and servo samples TrajLab plans in one sweep or optimisation";
}

}  // namespace

TuneWork::TuneWork(std::string what, const SweptKey& key, double from, double to, int values,
                   int methods, double maxWork)
    : TuneWork(std::move(what), {{key, from}, {key, to}}, {values}, methods, maxWork) {}

TuneWork::TuneWork(std::string what, const std::vector<TunePoint>& ends,
                   const std::vector<int>& values, int methods, double maxWork)
    : what_(std::move(what)), methods_(methods), maxWork_(maxWork) {
  // The costliest end, each loaded and sized as its value will be.
  double most = 0;
  std::string costliest;  // its work, where, and of what
  for (const TunePoint& end : ends) {
    try {
      const OnlineScenario online = prepareMeasuring(end.key.scenarioAt(end.value));
      if (const double work = workOf(online); work > most) {
        most = work;
        costliest =
            countText(work) + " knots and samples at " + end.key.pointText(end.value) + " (" +
            std::to_string(methods) + " method" + (methods == 1 ? "" : "s") + " × (" +
            countText(online.size.segments + 1.0) + " knots + " +
            countText(static_cast<double>(online.size.samples)) + " samples)" +
            (online.knotSearch ? " + " + countText(online.knotSearch->work) + " for the knot search"
                               : "") +
            ")";
      }
    } catch (const Error&) {
      // Refused there: that value's rows will say why, and it plans nothing.
    }
  }
  double total = most;
  std::string count;  // "41 × 30"
  for (const int n : values) {
    total *= n;
    count += (count.empty() ? "" : " × ") + std::to_string(n);
  }
  if (!(total <= maxWork_))
    throw Error(what_ + ": " + count + " values × " + costliest + " is about " + fmt(total) +
                ", more than the " + limitText(maxWork_) +
                " (fewer values or methods, or a narrower range)");
}

double TuneWork::workOf(const OnlineScenario& online) const {
  const double search = online.knotSearch ? online.knotSearch->work : 0;
  return search + methods_ * (static_cast<double>(online.size.segments) + 1 + online.size.samples);
}

void TuneWork::spend(const std::string& point, const OnlineScenario& online) {
  const double work = workOf(online);
  if (!(spent_ + work <= maxWork_))
    throw Error(point + ": " + what_ + " would plan more than the " + limitText(maxWork_) + " (" +
                fmt(spent_) + " planned before this value, " + fmt(work) + " at it)");
  spent_ += work;
}

}  // namespace trajlab
