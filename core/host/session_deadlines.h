#pragma once
// How long each phase of a host session may go without the controller's progress before the host
// gives up on it (spec "Deadlines"): configuring (CONFIG's ACK), filling (an entry accepted
// within the credit), running (a period executed), stopping (at rest after STOP, ESTOP or a safe
// stop) and finishing (Stopped at the end of the run). Each is derived from what HELLO announced
// (the timer period, the axes' ramps), the run and the link, and is never shorter than the
// options' floor: a controller that answers but never advances ends the session with the phase
// and its deadline named instead of holding the host forever.

#include <cstdint>

#include "host/host_options.h"
#include "host/stream_job.h"
#include "link/messages.h"

namespace trajlab {

inline constexpr int kStatusPeriodMs = 100;  // a session's STATUS comes at least this often [ms]

struct SessionDeadlines {
  // Configuring and filling: CONFIG's ACK, then each entry accepted until START [ms]: the floor,
  // the resend budget (every resend of a frame waited for) and a window of the largest frames
  // at the link's rate.
  std::int64_t linkMs = 0;
  // Running: each period executed [ms]: the floor, the session's link timeout (a controller
  // waits that long for entries before it calls an underrun) and two STATUS periods of a timer
  // period each.
  std::int64_t runMs = 0;
  // Stopping: at rest after STOP or ESTOP was sent, or after the controller reported a safe stop
  // [ms]: the floor, the resend budget and the longest ramp down, from the run's fastest period
  // at each axis's max_pulse_accel.
  std::int64_t stopMs = 0;
  // Finishing: Stopped after every entry is accepted [ms]: the floor and twice the run's time
  // still to execute then (finishMs()).
  std::int64_t floorMs = 0;
  double periodMs = 0;  // the timer period [ms]

  // The finishing deadline with `remainingTicks` periods still to execute [ms].
  std::int64_t finishMs(std::uint64_t remainingTicks) const;
};

// The deadlines of streaming `job` to the controller `hello` with `options`.
SessionDeadlines sessionDeadlines(const StreamJob& job, const Hello& hello,
                                  const HostOptions& options);

}  // namespace trajlab
