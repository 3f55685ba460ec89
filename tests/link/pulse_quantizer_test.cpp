// Pulse quantisation with the remainder carried: exact sums, no drift.

#include "link/pulse_quantizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "common/error.h"

namespace trajlab {
namespace {

// A long random trajectory (10^6 periods, seeded): the pulses sum exactly to the quantised
// displacement at every period, so the commanded count never drifts from round(q·ppr).
TEST(LinkPulseQuantizer, SumsExactlyOverALongRandomTrajectory) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> step(-2e-3, 2e-3);
  const std::array<double, kAxes> ppr{2546.479089470325, 1591.5494309189535};
  std::array<double, kAxes> q{0.123456789, -1.5};
  const std::array<double, kAxes> start = q;
  PulseQuantizer quantizer(ppr, q);
  std::array<std::int64_t, kAxes> sum{};
  for (int period = 0; period < 1000000; ++period) {
    for (std::size_t i = 0; i < kAxes; ++i) q[i] += step(random);
    const auto pulses = quantizer.step(q);
    for (std::size_t i = 0; i < kAxes; ++i) {
      sum[i] += pulses[i];
      ASSERT_LE(std::fabs(sum[i] + std::llround(start[i] * ppr[i]) - q[i] * ppr[i]), 0.5);
    }
  }
  for (std::size_t i = 0; i < kAxes; ++i) {
    EXPECT_EQ(sum[i], std::llround(q[i] * ppr[i]) - std::llround(start[i] * ppr[i]));
    EXPECT_EQ(quantizer.count()[i], std::llround(q[i] * ppr[i]));
  }
}

// A slow constant motion of a third of a pulse a period: 1, 0, 0 … never lost to rounding.
TEST(LinkPulseQuantizer, CarriesFractionsOfAPulse) {
  PulseQuantizer quantizer({3, 3}, {0, 0});
  std::int64_t sum = 0;
  for (int period = 1; period <= 3000; ++period) {
    const auto pulses = quantizer.step({period / 9.0, -period / 9.0});
    EXPECT_GE(pulses[0], 0);
    EXPECT_LE(pulses[0], 1);
    sum += pulses[0];
  }
  EXPECT_EQ(sum, 1000);
  EXPECT_EQ(quantizer.count()[1], -1000);
}

TEST(LinkPulseQuantizer, RefusesBadInput) {
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message([] {
              PulseQuantizer({1000, 0}, {0, 0});
            }),
            "pulse quantizer: pulses_per_rad[1] = 0, must be > 0 and finite");
  PulseQuantizer quantizer({1000, 1000}, {0, 0});
  EXPECT_EQ(message([&] {
              quantizer.step({std::numeric_limits<double>::infinity(), 0});
            }),
            "pulse quantizer: q[0] = inf rad is not finite");
  EXPECT_EQ(message([&] {
              quantizer.step({0, 1e20});
            }),
            "pulse quantizer: q[1] = 1e+20 rad is beyond ±9e15 pulses");
}

}  // namespace
}  // namespace trajlab
