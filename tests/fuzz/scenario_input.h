#pragma once
// A fuzz input as the scenario arguments of trajlab-cli: every leading line "--set key.path=value"
// is one override (the text after "--set ", as the CLI passes it to loadScenario), the rest is the
// scenario file's text.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace trajlab::fuzz {

struct ScenarioInput {
  std::string text;                    // the file
  std::vector<std::string> overrides;  // the --set arguments, in order
};

inline ScenarioInput scenarioInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::string_view kSet = "--set ";
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  ScenarioInput input;
  while (rest.substr(0, kSet.size()) == kSet) {
    const std::size_t end = std::min(rest.find('\n'), rest.size());
    input.overrides.emplace_back(rest.substr(kSet.size(), end - kSet.size()));
    rest.remove_prefix(std::min(end + 1, rest.size()));
  }
  input.text = rest;
  return input;
}

}  // namespace trajlab::fuzz
