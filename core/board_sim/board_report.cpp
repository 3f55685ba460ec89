#include "board_sim/board_report.h"

#include <nlohmann/json.hpp>

#include "board/board_pins.h"

namespace trajlab {

namespace {

using json = nlohmann::json;

// Cycles as µs, null for none measured (0).
json microseconds(std::uint64_t cycles, std::uint32_t cpuHz) {
  return cycles == 0 ? json(nullptr) : json(static_cast<double>(cycles) * 1e6 / cpuHz);
}

json stopOf(const StepTotals& steps) {
  if (!steps.stopped) return nullptr;
  json periods = json::array();
  for (const auto& period : steps.stopPeriods) periods.push_back({period[0], period[1]});
  return {{"cause", steps.stopCause},
          {"at_period", steps.stopAtPeriod},
          {"from_pulses", steps.stopFromPulses},
          {"distance", steps.stopDistance},
          {"duration_s", steps.stopDurationS},
          {"decel", steps.configDecel},
          {"link_timeout_ms", steps.linkTimeoutMs},
          {"periods", periods}};
}

}  // namespace

std::string boardReportJson(const BoardReport& r) {
  const StepTotals& s = r.steps;
  const double period = r.timerPeriodUs * 1e-6;
  json rates = json::array();
  json intervals = json::array();
  for (std::size_t a = 0; a < kBoardAxes; ++a) {
    rates.push_back(period > 0 ? static_cast<double>(s.maxStepsInPeriod[a]) / period : 0.0);
    intervals.push_back(microseconds(s.minStepIntervalCycles[a], r.cpuHz));
  }
  json interrupts = json::object();
  for (const auto& [name, load] : r.interruptLoad) interrupts[name] = load;
  const json report = {
      {"firmware", r.firmware},
      {"cpu_hz", r.cpuHz},
      {"simulated_s", r.simulatedS},
      {"timer_period_us", r.timerPeriodUs},
      {"pulses", s.pulses},
      {"steps", s.steps},
      {"start_pulses", s.startPulses},
      {"periods", s.periods},
      {"matched_pulses", s.matched},
      {"late_steps", s.lateSteps},
      {"wrong_dir_steps", s.wrongDirSteps},
      {"extra_steps", s.extraSteps},
      {"dir_changes_in_pulse", s.dirChangesInPulse},
      {"min_step_width_us", microseconds(s.minStepWidthCycles, r.cpuHz)},
      {"min_dir_setup_us", microseconds(s.minDirSetupCycles, r.cpuHz)},
      {"driver", board::kDriverName},
      {"required_step_width_us", board::kStepWidthMinNs * 1e-3},
      {"required_dir_setup_us", board::kDirSetupMinNs * 1e-3},
      {"min_step_interval_us", intervals},
      {"max_step_rate", rates},
      {"isr_vectors", r.isrVectors},
      {"isr_load", r.isrLoad},
      {"isr_cycles_per_step", r.isrCyclesPerStep},
      {"interrupt_load", interrupts},
      {"paced", r.paced},
      {"fell_behind_s", r.fellBehindS},
      {"fell_behind", r.fellBehindCount},
      {"estop_at_s", r.estopAtS < 0 ? json(nullptr) : json(r.estopAtS)},
      {"host_connected_at_s", r.hostConnectedAtS < 0 ? json(nullptr) : json(r.hostConnectedAtS)},
      {"host_left", r.hostLeft},
      {"board_bytes_lost", r.bytesLost},
      {"bad_host_frames", r.badHostFrames},
      {"bad_board_frames", r.badBoardFrames},
      {"runs", s.runs},
      {"stop", stopOf(s)},
      {"compares_recovered", r.comparesRecovered},
      {"ended", r.ended}};
  return report.dump(2) + "\n";
}

}  // namespace trajlab
