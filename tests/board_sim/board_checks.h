#pragma once
// What every stream to the simulated board is checked for, on the host's report (`stream
// --json`) and the board's (trajlab-avr-sim --report): the pins against the plan and the
// controller's count, every step in its period, the driver's minimums, and a safe stop's ramp
// within the announced deceleration.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "board/board_pins.h"

namespace trajlab {

// The board's pins are sound: no step outside its period or against its entry's sign, every
// pulse at least the driver's width, DIR set up at least the driver's time before a step.
inline void expectSoundPins(const nlohmann::json& board) {
  EXPECT_EQ(board["late_steps"], 0) << board.dump();
  EXPECT_EQ(board["wrong_dir_steps"], 0) << board.dump();
  EXPECT_EQ(board["extra_steps"], 0) << board.dump();
  EXPECT_EQ(board["dir_changes_in_pulse"], 0) << board.dump();
  EXPECT_EQ(board["driver"], board::kDriverName);
  if (!board["min_step_width_us"].is_null()) {
    EXPECT_GE(board["min_step_width_us"].get<double>(), board::kStepWidthMinNs * 1e-3);
  }
  if (!board["min_dir_setup_us"].is_null()) {
    EXPECT_GE(board["min_dir_setup_us"].get<double>(), board::kDirSetupMinNs * 1e-3);
  }
}

// A run that ended exact: the host says ok, the controller's count is the plan's, and the pins
// (counted and matched to the acknowledged entries) say the same.
inline void expectExactOnThePins(const nlohmann::json& host, const nlohmann::json& board) {
  EXPECT_TRUE(host.value("ok", false)) << host.dump();
  EXPECT_EQ(host["controller_pulses"], host["expected_pulses"]) << host.dump();
  EXPECT_EQ(board["pulses"], host["expected_pulses"]) << board.dump();
  EXPECT_EQ(board["matched_pulses"], host["expected_pulses"]) << board.dump();
  EXPECT_EQ(board["stop"], nullptr) << board.dump();
  EXPECT_GT(board["periods"].get<int>(), 0);
  expectSoundPins(board);
}

// A safe stop on the pins: from the last entry's pulses p (per period) at deceleration A, the
// exact ramp (spec: START, STOP, ESTOP) lasts ceil(|p|/S) periods, S = A·T², and covers at most
// about p²/(2S) + |p| pulses; each period differs from the one before by at most the axis
// limit's change, ceil(A·T²) + 1. A period of slack each way for the period the stop began in.
inline void expectRampWithinDeceleration(const nlohmann::json& board) {
  ASSERT_TRUE(board["stop"].is_object()) << board.dump();
  const nlohmann::json& stop = board["stop"];
  const double T = board["timer_period_us"].get<double>() * 1e-6;
  ASSERT_GT(T, 0);
  double longest = 0;
  for (std::size_t a = 0; a < 2; ++a) {
    const double p = std::abs(stop["from_pulses"][a].get<double>());
    const double S = stop["decel"][a].get<double>() * T * T;
    ASSERT_GT(S, 0);
    const double periods = std::ceil(p / S);
    longest = std::max(longest, periods);
    EXPECT_LE(std::abs(stop["distance"][a].get<double>()), p * p / (2 * S) + 3 * p + 2)
        << "axis " << a << ": " << stop.dump();
    const double change = std::ceil(S) + 1;
    const nlohmann::json& steps = stop["periods"];
    for (std::size_t k = 2; k < steps.size(); ++k)
      EXPECT_LE(std::abs(steps[k][a].get<int>() - steps[k - 1][a].get<int>()), change)
          << "axis " << a << ", stop period " << k << ": " << stop.dump();
  }
  EXPECT_LE(stop["duration_s"].get<double>(), (longest + 2) * T) << stop.dump();
}

}  // namespace trajlab
