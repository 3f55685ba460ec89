#include "board_sim/step_audit.h"

#include <algorithm>
#include <cstdlib>

#include "board/board_pins.h"

namespace trajlab {

namespace {

constexpr std::uint64_t kMaxEntriesAhead = 1u << 20;  // entries kept beyond the pins at most
constexpr std::size_t kRecentLate = 4096;             // late steps remembered for a reported stop

void keepMin(std::uint64_t& least, std::uint64_t value) {
  if (least == 0 || value < least) least = value;
}

}  // namespace

void StepAudit::config(std::uint32_t runLength, std::array<std::int32_t, kBoardAxes> startPulses,
                       std::array<std::uint32_t, kBoardAxes> decel, std::uint32_t linkTimeoutMs) {
  phase_ = Phase::Matching;
  runLength_ = runLength;
  entries_.clear();
  entryBase_ = 0;
  haveGrid_ = false;
  recentLate_.clear();
  for (Axis& axis : axes_) {
    axis.entry = 0;
    axis.done = 0;
  }
  ++totals_.runs;
  totals_.configDecel = decel;
  totals_.linkTimeoutMs = linkTimeoutMs;
  totals_.periods = 0;
  for (std::size_t a = 0; a < kBoardAxes; ++a) {
    totals_.startPulses[a] = startPulses[a];
    totals_.pulses[a] = startPulses[a];
    totals_.matched[a] = startPulses[a];
  }
  totals_.stopped = false;
  totals_.stopCause = "";
  totals_.stopPeriods.clear();
  totals_.stopDistance = {};
  totals_.stopFromPulses = {};
  totals_.stopDurationS = 0;
  lastMatched_ = {};
}

void StepAudit::entries(std::uint32_t first,
                        const std::vector<std::array<std::int16_t, kBoardAxes>>& pulses,
                        std::uint64_t cycle) {
  if (phase_ == Phase::Idle) return;
  for (std::size_t j = 0; j < pulses.size(); ++j) {
    const std::uint64_t index = std::uint64_t{first} + j;
    if (index < entryBase_) continue;
    if (index - entryBase_ >= kMaxEntriesAhead) break;
    if (entries_.size() <= index - entryBase_) entries_.resize(index - entryBase_ + 1);
    Entry& entry = entries_[index - entryBase_];
    if (entry.present) continue;
    entry = {pulses[j], cycle, true};
  }
}

const StepAudit::Entry* StepAudit::entryAt(std::uint64_t index) const {
  if (index < entryBase_ || index - entryBase_ >= entries_.size()) return nullptr;
  const Entry& entry = entries_[index - entryBase_];
  return entry.present ? &entry : nullptr;
}

void StepAudit::stopAt(std::uint64_t cycle, const char* cause, bool reported,
                       std::uint64_t graceCycles) {
  if (phase_ != Phase::Matching) return;
  std::uint64_t start = cycle;
  if (reported) {
    // The ramp began before the board said so: its steps looked late.
    const std::uint64_t from = cycle > graceCycles ? cycle - graceCycles : 0;
    while (!recentLate_.empty() && recentLate_.back() >= from) {
      start = std::min(start, recentLate_.back());
      recentLate_.pop_back();
      --totals_.lateSteps;
    }
  }
  endMatching(start, cause);
}

void StepAudit::endMatching(std::uint64_t cycle, const char* cause) {
  phase_ = Phase::Stopping;
  totals_.stopped = true;
  totals_.stopCause = cause;
  stopStartCycle_ = cycle;
  lastStopStep_ = cycle;
  stopFirstPeriod_ = gridPeriod(cycle);
  totals_.stopAtPeriod = stopFirstPeriod_;
  totals_.stopFromPulses = lastMatched_;
}

std::int64_t StepAudit::gridStart() const {
  return haveGrid_ ? lo_ + (hi_ - lo_) / 2 : 0;
}

std::uint64_t StepAudit::gridPeriod(std::uint64_t cycle) const {
  const std::int64_t since = static_cast<std::int64_t>(cycle) - gridStart();
  if (!haveGrid_ || periodCycles_ == 0 || since < 0) return 0;
  return static_cast<std::uint64_t>(since) / periodCycles_;
}

void StepAudit::dir(std::size_t axis, bool level, std::uint64_t cycle) {
  Axis& x = axes_[axis];
  if (level == x.dir) return;
  x.dir = level;
  x.dirEdge = cycle;
  x.haveDirEdge = true;
  if (x.step) ++totals_.dirChangesInPulse;
}

void StepAudit::step(std::size_t axis, bool level, std::uint64_t cycle) {
  Axis& x = axes_[axis];
  if (level == x.step) return;
  x.step = level;
  if (level) {
    rise(axis, cycle);
  } else if (x.haveRise) {
    keepMin(totals_.minStepWidthCycles, cycle - x.rise);
  }
}

void StepAudit::rise(std::size_t a, std::uint64_t cycle) {
  Axis& x = axes_[a];
  const int sign = x.dir == (board::kDirPositiveLevel != 0) ? 1 : -1;
  totals_.steps[a] += sign;
  totals_.pulses[a] += sign;
  if (x.haveDirEdge) keepMin(totals_.minDirSetupCycles, cycle - x.dirEdge);
  if (x.haveRise) keepMin(totals_.minStepIntervalCycles[a], cycle - x.rise);
  x.rise = cycle;
  x.haveRise = true;
  // A host that left: the board's link timeout has ended the run two periods after one timeout
  // from its last byte (the board's own report of the stop usually comes first).
  const std::uint64_t timeout = std::uint64_t{totals_.linkTimeoutMs} * (cpuHz_ / 1000);
  const std::uint64_t linkLoss = lastHostByte_ + timeout + 2 * periodCycles_;
  if (phase_ == Phase::Matching && hostLeft_ && cycle >= linkLoss)
    endMatching(linkLoss, "host left");
  if (phase_ == Phase::Matching && periodCycles_ > 0) matchStep(a, sign, cycle);
  binStep(a, sign, cycle);
}

void StepAudit::matchStep(std::size_t a, int sign, std::uint64_t cycle) {
  Axis& x = axes_[a];
  const Entry* entry = nullptr;
  for (;;) {
    if (x.entry >= runLength_) {
      ++totals_.extraSteps;
      return;
    }
    entry = entryAt(x.entry);
    if (!entry) return endMatching(cycle, "underrun");
    if (x.done < static_cast<std::uint32_t>(std::abs(entry->pulses[a]))) break;
    ++x.entry;
    x.done = 0;
  }
  const auto j = static_cast<std::int64_t>(x.entry);
  const auto T = static_cast<std::int64_t>(periodCycles_);
  const auto c = static_cast<std::int64_t>(cycle);
  // Accepted after its period began (at the latest grid): the board had run dry.
  if (haveGrid_ && static_cast<std::int64_t>(entry->acceptedAt) > hi_ + j * T)
    return endMatching(cycle, "underrun");
  if ((entry->pulses[a] > 0 ? 1 : -1) != sign) ++totals_.wrongDirSteps;
  const std::int64_t lo = c - (j + 1) * T + 1, hi = c - j * T;
  if (!haveGrid_) {
    lo_ = lo;
    hi_ = hi;
    haveGrid_ = true;
  } else if (lo > hi_ || hi < lo_) {
    ++totals_.lateSteps;
    recentLate_.push_back(cycle);
    if (recentLate_.size() > kRecentLate) recentLate_.pop_front();
  } else {
    lo_ = std::max(lo_, lo);
    hi_ = std::min(hi_, hi);
  }
  ++x.done;
  if (x.entry + 1 >= totals_.periods) lastMatched_ = entry->pulses;
  totals_.matched[a] += sign;
  totals_.periods = std::max<std::uint64_t>(totals_.periods, x.entry + 1);
  dropPassedEntries(cycle);
}

// Entries whose period ended more than a period ago: their missing steps are overdue (late), and
// the entries no axis still needs are forgotten.
void StepAudit::dropPassedEntries(std::uint64_t cycle) {
  const auto since = static_cast<std::int64_t>(cycle) - hi_;
  const std::uint64_t now = since > 0 ? static_cast<std::uint64_t>(since) / periodCycles_ : 0;
  std::uint64_t keep = UINT64_MAX;
  for (std::size_t a = 0; a < kBoardAxes; ++a) {
    Axis& x = axes_[a];
    while (x.entry + 2 <= now && x.entry < runLength_) {
      const Entry* entry = entryAt(x.entry);
      if (!entry) break;
      const auto n = static_cast<std::uint32_t>(std::abs(entry->pulses[a]));
      if (x.done < n) totals_.lateSteps += n - x.done;
      ++x.entry;
      x.done = 0;
    }
    keep = std::min(keep, x.entry);
  }
  while (entryBase_ < keep && !entries_.empty()) {
    entries_.pop_front();
    ++entryBase_;
  }
}

void StepAudit::binStep(std::size_t a, int sign, std::uint64_t cycle) {
  if (!haveGrid_ || periodCycles_ == 0) return;
  const std::uint64_t period = gridPeriod(cycle);
  if (period != binPeriod_) {
    binPeriod_ = period;
    binCount_ = {};
  }
  binCount_[a] += sign;
  totals_.maxStepsInPeriod[a] = std::max(totals_.maxStepsInPeriod[a], std::abs(binCount_[a]));
  if (phase_ != Phase::Stopping || period < stopFirstPeriod_) return;
  const std::uint64_t k = period - stopFirstPeriod_;
  if (k < maxStopPeriods_) {
    if (totals_.stopPeriods.size() <= k) totals_.stopPeriods.resize(k + 1);
    totals_.stopPeriods[k][a] += sign;
  }
  totals_.stopDistance[a] += sign;
  lastStopStep_ = std::max(lastStopStep_, cycle);
}

StepTotals StepAudit::totals() const {
  StepTotals totals = totals_;
  if (totals.stopped)
    totals.stopDurationS = static_cast<double>(lastStopStep_ - stopStartCycle_) / cpuHz_;
  return totals;
}

}  // namespace trajlab
