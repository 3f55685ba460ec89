#include "link/message_names.h"

#include <utility>

namespace trajlab {

const char* stateName(ControllerState state) {
  switch (state) {
    case ControllerState::Idle:
      return "Idle";
    case ControllerState::Configured:
      return "Configured";
    case ControllerState::Running:
      return "Running";
    case ControllerState::Stopping:
      return "Stopping";
    case ControllerState::Stopped:
      return "Stopped";
    case ControllerState::Faulted:
      return "Faulted";
  }
  return "?";
}

std::vector<std::string> faultNames(std::uint16_t faults) {
  static const std::pair<std::uint16_t, const char*> kNames[] = {{kFaultUnderrun, "Underrun"},
                                                                 {kFaultLinkLoss, "LinkLoss"},
                                                                 {kFaultEstop, "Estop"},
                                                                 {kFaultAxisLimit, "AxisLimit"},
                                                                 {kFaultPlan, "Plan"}};
  std::vector<std::string> names;
  for (const auto& [bit, name] : kNames)
    if (faults & bit) names.push_back(name);
  return names;
}

std::string faultText(std::uint16_t faults) {
  std::string text;
  for (const std::string& name : faultNames(faults)) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

const char* nakReasonName(NakReason reason) {
  switch (reason) {
    case NakReason::OutOfSequence:
      return "OutOfSequence";
    case NakReason::BadPayload:
      return "BadPayload";
    case NakReason::NoCredit:
      return "NoCredit";
    case NakReason::WrongState:
      return "WrongState";
    case NakReason::WrongMode:
      return "WrongMode";
    case NakReason::UnsupportedVersion:
      return "UnsupportedVersion";
  }
  return "?";
}

}  // namespace trajlab
