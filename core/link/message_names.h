#pragma once
// The names the spec gives the states, the fault bits and the NAK reasons, for logs, reports and
// the window: one table each.

#include <cstdint>
#include <string>
#include <vector>

#include "link/messages.h"

namespace trajlab {

// "Idle", "Configured", "Running", "Stopping", "Stopped", "Faulted".
const char* stateName(ControllerState state);

// The names of the fault bits set in `faults`, in bit order: {"Underrun", "LinkLoss"}.
std::vector<std::string> faultNames(std::uint16_t faults);

// The names of `faults` joined by ", ", or "none".
std::string faultText(std::uint16_t faults);

// "OutOfSequence", "BadPayload", "NoCredit", "WrongState", "WrongMode", "UnsupportedVersion".
const char* nakReasonName(NakReason reason);

}  // namespace trajlab
