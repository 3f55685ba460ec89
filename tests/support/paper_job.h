#pragma once
// The job host tests stream: the paper example in tick mode on the emulated hardware (3172
// ticks, 3.172 s), made once.

#include "emulator/controller.h"
#include "host/stream_job.h"
#include "scenario/scenario.h"

namespace trajlab {

inline const StreamJob& paperJob() {
  static const StreamJob job = makeStreamJob(paperExample(), {}, emulatedHardware());
  return job;
}

}  // namespace trajlab
