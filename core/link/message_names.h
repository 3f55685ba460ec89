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

// The fault bits with their names, in bit order (the spec's "Fault bits" table).
struct FaultBitName {
  std::uint16_t bit;
  const char* name;
};
inline constexpr FaultBitName kFaultBitNames[] = {{kFaultUnderrun, "Underrun"},
                                                  {kFaultLinkLoss, "LinkLoss"},
                                                  {kFaultEstop, "Estop"},
                                                  {kFaultAxisLimit, "AxisLimit"},
                                                  {kFaultPlan, "Plan"}};

// The NAK reasons with their names, in code order (the spec's "NAK reasons" table).
struct NakReasonName {
  NakReason reason;
  const char* name;
};
inline constexpr NakReasonName kNakReasonNames[] = {
    {NakReason::OutOfSequence, "OutOfSequence"},
    {NakReason::BadPayload, "BadPayload"},
    {NakReason::NoCredit, "NoCredit"},
    {NakReason::WrongState, "WrongState"},
    {NakReason::WrongMode, "WrongMode"},
    {NakReason::UnsupportedVersion, "UnsupportedVersion"}};

// The names of the fault bits set in `faults`, in bit order: {"Underrun", "LinkLoss"}.
std::vector<std::string> faultNames(std::uint16_t faults);

// The names of `faults` joined by ", ", or "none".
std::string faultText(std::uint16_t faults);

// "OutOfSequence", "BadPayload", "NoCredit", "WrongState", "WrongMode", "UnsupportedVersion".
const char* nakReasonName(NakReason reason);

}  // namespace trajlab
