#pragma once
// The tick stream file (`stream --export-ticks FILE`, read by `stream --replay FILE`): text, one
// period a line, so that it diffs and plots:
//
//   # TrajLab tick stream 1
//   timer_period_us,1000
//   pulses_per_rad,31830.988618379067,31830.988618379067
//   start_pulses,16703,35127
//   ticks,3172
//   axis1,axis2
//   0,0
//   1,-2
//   …
//
// pulses_per_rad is written so that it reads back to the same bits. Reading is strict: every
// line as above, `ticks` lines of two integers within ±32767, nothing after them; a refusal names
// the file, the line and the rule.

#include <string>

#include "host/tick_stream.h"

namespace trajlab {

// Writes `ticks` to `file` atomically. Throws Error "cannot write FILE: …".
void saveTickStream(const TickStream& ticks, const std::string& file);

// Reads a tick stream file. Throws Error "ticks.csv line 7: "3,x" is not two integers from
// -32767 to 32767 (axis1,axis2)".
TickStream loadTickStream(const std::string& file);
// The same from the file's text; `source` (the file name) begins every message.
TickStream parseTickStream(const std::string& text, const std::string& source);

}  // namespace trajlab
