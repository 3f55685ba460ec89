#pragma once
// The simulated board's report, a JSON object:
//   "pulses": [a0, a1]       the axes' counts on the pins: the last CONFIG's "start_pulses" and
//                            the steps counted on the STEP pins since, signed by DIR (what the
//                            board's STATUS reports); "steps": the signed steps since reset
//   "periods"                the run's entries the pins reached (the last one with a step)
//   "matched_pulses"         start_pulses and the run's steps matched to the host's entries
//   "late_steps"             matched steps outside their timer period (StepAudit's grid), and
//                            steps overdue by more than a period; "wrong_dir_steps" against
//                            their entry's sign; "extra_steps" beyond the run's last entry
//   "min_step_width_us"      the shortest STEP high time; "min_dir_setup_us" the shortest time
//                            from a DIR edge to the next STEP rise (null: none measured); the
//                            driver preset's minimums beside them ("driver", "required_…")
//   "max_step_rate"          per axis, the most steps in one timer period / the period [steps/s]
//   "isr_load"               the step timer's share of the cycles from the first to the last
//                            STEP edge: every vector but the USARTs' ("isr_vectors" names them;
//                            "isr_cycles_per_step": those cycles per step, both axes)
//   "interrupt_load"         every vector that ran: its share of all simulated cycles
//   "fell_behind_s"          simulated time lost to falling behind wall-clock time
//   "stop"                   null, or how matching ended and the ramp after it: "cause",
//                            "from_pulses" (the last entry's pulses per period), "distance",
//                            "duration_s", "decel" (CONFIG's [pulses/s²]), "periods" (steps per
//                            timer period from the stop on)
//   "compares_recovered"     timer compares simavr lost and the simulation raised (CompareGuard)
//   "ended"                  why the simulation ended

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "board_sim/step_audit.h"

namespace trajlab {

struct BoardReport {
  std::string firmware;
  std::uint32_t cpuHz = 0;
  double simulatedS = 0;
  std::uint32_t timerPeriodUs = 0;  // the board's HELLO (0: none seen)
  StepTotals steps;
  std::vector<std::string> isrVectors;  // the step timer's vectors that ran
  double isrLoad = 0;
  double isrCyclesPerStep = 0;
  std::vector<std::pair<std::string, double>> interruptLoad;
  double fellBehindS = 0;
  std::uint64_t fellBehindCount = 0;
  bool paced = true;
  double estopAtS = -1;          // simulated time the E-stop pin went high (−1: never)
  double hostConnectedAtS = -1;  // −1: no host
  bool hostLeft = false;
  std::uint64_t bytesLost = 0;
  std::uint64_t badHostFrames = 0, badBoardFrames = 0;
  std::uint64_t comparesRecovered = 0;
  std::string ended;
};

// The report as JSON text (indented, a final newline).
std::string boardReportJson(const BoardReport& report);

}  // namespace trajlab
