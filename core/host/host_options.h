#pragma once
// How the host streams: the look-ahead, the resend timeout and budget, the window, the link's
// rate and the floor of every phase deadline (session_deadlines.h).

namespace trajlab {

inline constexpr int kMinAckTimeoutMs = 20;  // the shortest resend timeout [ms]

struct HostOptions {
  double lookaheadS = 0.5;  // kept buffered ahead of execution, and before START [s]
  // A frame unacknowledged this long after it left is resent [ms]: the wait before the round
  // trip is measured and the longest ever; once measured, srtt + 4·rttvar (RFC 6298), at least
  // kMinAckTimeoutMs, doubled after each timeout until the next measurement.
  int ackTimeoutMs = 200;
  double linkBytesPerS = 0;  // the link's rate [bytes/s] (serial: baud / 10); 0: unlimited
  int maxResends = 10;       // resends of one frame before the link counts as lost
  int window = 8;            // most frames unacknowledged at once
  // No phase of a session waits less than this for the controller's progress [ms] (the
  // deadlines add what HELLO, the run and the link call for).
  int deadlineFloorMs = 5000;
};

}  // namespace trajlab
