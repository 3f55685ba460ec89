#include "link/message_names.h"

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
  std::vector<std::string> names;
  for (const auto& [bit, name] : kFaultBitNames)
    if (faults & bit) names.push_back(name);
  return names;
}

std::string faultText(std::uint16_t faults) {
  std::string text;
  for (const std::string& name : faultNames(faults)) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

const char* nakReasonName(NakReason reason) {
  for (const auto& [code, name] : kNakReasonNames)
    if (code == reason) return name;
  return "?";
}

}  // namespace trajlab
