#include "pipeline/knots_for_accuracy.h"

#include <algorithm>
#include <map>
#include <string>

#include "common/error.h"
#include "common/limits.h"
#include "joint_path/joint_path.h"
#include "knots/knot_stream.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"

namespace trajlab {

namespace {

// [m] → [cm] for messages.
constexpr double kCmPerM = 100.0;

// What one candidate n gave.
struct Trial {
  double error = 0;  // the chosen maximum Cartesian path error [m]
  double work = 0;   // servo samples and knots planned
};

// Plans the scenario's own method on n segments and measures it; remembers every n tried.
class Trials {
 public:
  Trials(const Scenario& scenario, const CancelToken* token)
      : scenario_(scenario),
        token_(token),
        tolerance_(scenario.knots.toleranceCm / kCmPerM),
        kind_(errorKindName(scenario.knots.error)) {}

  // The error at n (planned once, however often asked). Throws Error naming the tolerance, the
  // best error so far and n when n cannot be planned.
  const Trial& at(int n) {
    if (const auto it = tried_.find(n); it != tried_.end()) return it->second;
    if (token_) token_->check();
    Scenario segments = scenario_;
    segments.knots.mode = KnotSpec::Mode::Segments;
    segments.knots.segments = n;
    try {
      const PreparedScenario prepared = prepare(segments, token_);
      const Metrics metrics = planMethod(prepared, std::nullopt, token_).metrics;
      const double error = scenario_.knots.error == KnotSpec::ErrorKind::Geometric
                               ? metrics.geometricCartesianError.max
                               : metrics.cartesianError.max;
      const double work = static_cast<double>(prepared.reference.t.size()) + n + 1;
      return tried_.emplace(n, Trial{error, work}).first->second;
    } catch (const Error& e) {
      throw Error(spec() + ": " +
                  (tried_.empty() ? "" : "not met by the n tried so far (" + best() + "), and ") +
                  "n = " + std::to_string(n) + " cannot be planned: " + e.what());
    }
  }
  bool meets(int n) { return at(n).error <= tolerance_; }
  bool tried(int n) const { return tried_.count(n) > 0; }
  int plans() const { return static_cast<int>(tried_.size()); }
  // The servo samples and knots planned for every n tried.
  double work() const {
    double sum = 0;
    for (const auto& [n, trial] : tried_) sum += trial.work;
    return sum;
  }

  // "knots.tolerance_cm = 0.05 (time-synchronous)"
  std::string spec() const { return "knots.tolerance_cm = " + tolerance() + " (" + kind_ + ")"; }
  // The tolerance [cm], with the digits that tell it from the smallest error reached.
  std::string tolerance() const {
    const double cm = scenario_.knots.toleranceCm;
    return tried_.empty() ? fmt(cm) : fmtBeside(cm, smallest()->second.error * kCmPerM);
  }
  // The smallest error of every n tried, and where: "the smallest reached: 0.0123 cm, at n = 64".
  std::string best() const {
    const auto it = smallest();
    return "the smallest reached: " +
           fmtBeside(it->second.error * kCmPerM, scenario_.knots.toleranceCm) +
           " cm, at n = " + std::to_string(it->first);
  }
  const std::string& kind() const { return kind_; }

 private:
  std::map<int, Trial>::const_iterator smallest() const {
    return std::min_element(tried_.begin(), tried_.end(), [](const auto& a, const auto& b) {
      return a.second.error < b.second.error;
    });
  }

  const Scenario& scenario_;
  const CancelToken* token_;
  double tolerance_;  // [m]
  std::string kind_;  // "time-synchronous" or "geometric"
  std::map<int, Trial> tried_;
};

// What no n changes, checked once before the first plan, with the messages prepare() and
// planMethod() give.
void checkIndependentOfN(const Scenario& scenario) {
  checkServoPeriod(scenario.servoPeriod);
  checkKnotSpec(scenario.knots);
  validateSettings(scenario.planner);
  const JointPath walked(scenario.path.build(), Scara(scenario.robot.params()));
  checkTiming(scenario.timing);
}

}  // namespace

KnotSearch knotsForAccuracy(const Scenario& scenario, const CancelToken* token,
                            const DeviationSearchBudget& budget) {
  if (scenario.knots.mode != KnotSpec::Mode::Deviation)
    throw Error("knotsForAccuracy needs knots.mode = \"deviation\"");
  checkIndependentOfN(scenario);
  KnotSearch found;
  found.spec = scenario.knots;
  found.method = scenario.planner.method;
  found.smallestN = methodInfo(found.method).minSegments;
  Trials trials(scenario, token);
  const auto result = [&](int n) {
    found.n = n;
    found.errorAtN = trials.at(n).error;
    if (n > found.smallestN) found.errorBelow = trials.at(n - 1).error;
    while (trials.tried(found.scannedTo + 1)) ++found.scannedTo;
    found.plans = trials.plans();
    found.work = trials.work();
    return found;
  };

  // 1. The full scan: every n in turn while the work allows; the first that meets it is the
  // smallest.
  double work = 0;
  int n = found.smallestN;
  for (;; ++n) {
    found.scannedTo = n;
    if (trials.meets(n)) return result(n);
    work += trials.at(n).work;
    if (work >= budget.scanWork || n == budget.maxSegments) break;
  }

  // 2. Doubling from the last n scanned until one meets it, the last candidate the limit.
  int failing = n, passing = 0;
  while (failing < budget.maxSegments) {
    const int next = static_cast<int>(std::min<long long>(2LL * failing, budget.maxSegments));
    if (trials.meets(next)) {
      passing = next;
      break;
    }
    failing = next;
  }
  if (passing == 0)
    throw Error("knots.tolerance_cm = " + trials.tolerance() + " cannot be met: the " +
                trials.kind() + " Cartesian error of method '" +
                std::string(methodInfo(found.method).id) +
                "' stays above it at every n tried up to the limit of " +
                std::to_string(budget.maxSegments) + " segments (" + trials.best() + ")");

  // 3. Bisection: `failing` fails, `passing` meets it, until they are neighbours.
  while (passing - failing > 1) {
    const int mid = failing + (passing - failing) / 2;
    (trials.meets(mid) ? passing : failing) = mid;
  }
  return result(passing);
}

ResolvedKnots resolveKnots(const Scenario& scenario, const CancelToken* token) {
  if (scenario.knots.mode != KnotSpec::Mode::Deviation) return {scenario, std::nullopt};
  ResolvedKnots resolved{scenario, knotsForAccuracy(scenario, token)};
  resolved.scenario.knots.mode = KnotSpec::Mode::Segments;
  resolved.scenario.knots.segments = resolved.search->n;
  return resolved;
}

}  // namespace trajlab
