#pragma once
// The scenario key a sweep or the optimiser varies ("knots.s", "planner.block_size",
// "robot.joint_limits_deg.1.0": any numeric key path --set takes), and the scenario at one of its
// values, loaded the way `--set KEY=value` loads it (scenario/scenario_file.h: parseScenario with
// the override), so that every value is checked by the file's own rules.

#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

namespace trajlab {

struct Scenario;

class SweptKey {
 public:
  // `base` is the scenario to vary (copied as its file text: the caller's stays as it is),
  // `source` the name its messages start with (the file name). The key's kind is that of its value
  // in the scenario as saved (scenarioToJson, every key written): an integer there makes an
  // integer key (knots.segments, planner.block_size, robot.elbow), a floating-point number a real
  // one. Throws Error "planner.method = "lspb": the swept key must be a number" when it holds
  // anything else. A key the saved scenario does not hold (unknown, or planner.alpha while unset)
  // is tried with `probe`: the scenario's error at --set KEY=probe is thrown as it is (an unknown
  // key: "FILE: knots.x: unknown key (known: mode, s, segments)"); when that loads, the key is a
  // real one.
  SweptKey(const Scenario& base, std::string source, std::string key, double probe);

  // The key path, as --set writes it.
  const std::string& key() const { return key_; }
  // Whether the key takes integers only: its values are then rounded (half away from zero).
  bool integer() const { return integer_; }
  // `value` as the key takes it: rounded for an integer key (never −0), as it is for a real one.
  double valueAt(double value) const;
  // The --set value text of valueAt(value): digits for an integer key, the shortest text that
  // reads back to the same double for a real one.
  std::string valueText(double value) const;
  // The scenario with KEY = valueAt(value) (after the held keys, heldWith). Throws ScenarioError
  // as `--set KEY=value` does.
  Scenario scenarioAt(double value) const;
  // Where `value` is, for messages: "knots.s = 2.5", after the held keys' ("knots.s = 2.5,
  // knots.segments = 12").
  std::string pointText(double value) const;
  // This key with `other` held at `value` first, as `--set OTHER=value --set KEY=…` loads it
  // (a two-parameter sweep's second key along one value of the first).
  SweptKey heldWith(const SweptKey& other, double value) const;
  // The name the scenario's messages start with.
  const std::string& source() const { return source_; }

 private:
  std::string text_;    // the base scenario's file text
  std::string source_;  // its name in messages
  std::string key_;     // the key path
  bool integer_ = false;
  std::vector<std::string> held_;  // the --set texts set before the key's ("knots.s=2.5")
  std::string heldText_;           // their pointText, each followed by ", "
};

// The number `key` holds in `scenario` as saved (scenarioToJson, every key written), as the sweep
// plot marks it: none when the saved scenario holds no number there (an unknown key, a key that
// is not a number, planner.alpha while unset).
std::optional<double> savedKeyValue(const Scenario& scenario, const std::string& key);

// A value of a swept key as a JSON number: an integer for an integer key (up to 9·10^15, beyond
// which a double holds no fractions anyway), else the double.
nlohmann::ordered_json keyValueJson(double value, bool integer);
// keyValueJson(value, integer) as JSON text ("12", "0.25"), for messages and labels.
std::string keyValueText(double value, bool integer);

}  // namespace trajlab
