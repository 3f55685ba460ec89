#pragma once
// The emulated controller on a real link: frames in through the fault injector, the timer
// interrupt in real time (a steady clock; periods missed while the process was not scheduled are
// caught up at once) or `fast` (as fast as it can: while the buffer holds the next entry, the
// emulated clock does not wait for the wall clock; while it does not, it waits for the link, and
// the buffer staying empty for the session's link timeout of wall time is an underrun), STATUS or
// HEARTBEAT every 100 ms, and the link timeout. The host's frames are read as soon as they arrive
// (CPU #1 works beside the timer interrupt).

#include <atomic>

#include "emulator/controller.h"
#include "emulator/fault_injector.h"
#include "link/byte_link.h"

namespace trajlab {

struct EmulatorOptions {
  bool fast = false;     // timer interrupt as fast as it can (see above)
  FaultSettings faults;  // what to inject
};

// Serves one host on `link` until the link closes (by the peer, or by an injected disconnect) or
// `stop` is set; a moving controller is brought to rest first (its safe stop runs to the end).
void serveHost(ByteLink& link, ControllerEmulator& controller, FaultInjector& faults,
               const EmulatorOptions& options, const std::atomic<bool>& stop);

}  // namespace trajlab
