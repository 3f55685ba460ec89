#include "scenario/scenario_file.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "common/file_io.h"
#include "common/limits.h"
#include "common/message_text.h"
#include "joint_path/joint_path.h"
#include "knots/knot_stream.h"
#include "path/path.h"
#include "plan/method_info.h"
#include "plan/planner_settings.h"
#include "scenario/scenario.h"
#include "scenario/sim_checks.h"
#include "scenario/strict_json.h"
#include "scenario/view_state.h"

namespace trajlab {

namespace {

// At most this many problems are listed; the rest are counted (a file of a million bad points
// gets a readable answer).
constexpr std::size_t kMaxProblems = 20;

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += (text.empty() ? "" : "\n") + line;
  return text;
}

// Reads the JSON tree into a Scenario, recording every problem with its JSON path.
class Reader {
 public:
  explicit Reader(std::vector<std::string>& problems) : problems_(problems) {}

  void problem(const std::string& where, const Json& value, const std::string& rule) {
    problems_.push_back(where + " = " + shownJson(value) + ": " + rule);
  }
  void missing(const std::string& where) { problems_.push_back(where + " is missing"); }

  // An object whose keys must all be known.
  bool object(const Json& j, const std::string& where, const std::set<std::string>& known) {
    if (!j.is_object()) {
      problem(where.empty() ? "the file" : where, j, "must be an object");
      return false;
    }
    // Each unknown key up to the number of problems a file lists, then their count (an object
    // of a million keys gets a short answer in little memory).
    std::size_t unknown = 0;
    for (const auto& [key, value] : j.items()) {
      if (known.count(key) || ++unknown > kMaxProblems) continue;
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      problems_.push_back(printable(jsonPath(where, key), 80) + ": unknown key (known: " + list +
                          ")");
    }
    if (unknown > kMaxProblems)
      problems_.push_back((where.empty() ? "the file" : where) + ": " +
                          std::to_string(unknown - kMaxProblems) + " more unknown keys");
    return true;
  }

  void number(const Json& obj, const std::string& key, const std::string& where, double& out) {
    if (!obj.contains(key)) return;
    const Json& v = obj[key];
    if (!v.is_number()) return problem(jsonPath(where, key), v, "must be a number");
    out = v.get<double>();
  }
  // An integer within [lo, hi]; beyond it, `rule` (default: the range) is the message. Values are
  // compared as written (no wrapping to int).
  void integer(const Json& obj, const std::string& key, const std::string& where, int& out,
               long long lo, long long hi, const std::string& rule = "") {
    if (!obj.contains(key)) return;
    const Json& v = obj[key];
    if (!v.is_number_integer()) return problem(jsonPath(where, key), v, "must be an integer");
    const bool inRange = v.is_number_unsigned()
                             ? v.get<unsigned long long>() <= static_cast<unsigned long long>(hi) &&
                                   static_cast<long long>(v.get<unsigned long long>()) >= lo
                             : v.get<long long>() >= lo && v.get<long long>() <= hi;
    if (!inRange)
      return problems_.push_back(jsonPath(where, key) + " = " + shownJson(v) + " " +
                                 (rule.empty() ? integerRangeRule(lo, hi) : rule));
    out = static_cast<int>(v.get<long long>());
  }
  void boolean(const Json& obj, const std::string& key, const std::string& where, bool& out) {
    if (!obj.contains(key)) return;
    const Json& v = obj[key];
    if (!v.is_boolean()) return problem(jsonPath(where, key), v, "must be true or false");
    out = v.get<bool>();
  }
  void text(const Json& obj, const std::string& key, const std::string& where, std::string& out) {
    if (!obj.contains(key)) return;
    const Json& v = obj[key];
    if (!v.is_string()) return problem(jsonPath(where, key), v, "must be a string");
    out = v.get<std::string>();
  }
  // One number per joint: [j1, j2].
  void pair(const Json& obj, const std::string& key, const std::string& where, JointPair& out,
            const std::string& unit) {
    if (!obj.contains(key)) return;
    const Json& v = obj[key];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      return problem(jsonPath(where, key), v, "must be [j1, j2], two numbers [" + unit + "]");
    out = {v[0].get<double>(), v[1].get<double>()};
  }
  bool point(const Json& v, const std::string& where, Vec2& out) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      problem(where, v, "must be a point [x, y] of two numbers [m]");
      return false;
    }
    out = {v[0].get<double>(), v[1].get<double>()};
    return true;
  }
  // One of a fixed set of names; returns the index or −1.
  int choice(const Json& obj, const std::string& key, const std::string& where,
             const std::vector<std::string>& names) {
    const std::string at = jsonPath(where, key);
    if (!obj.contains(key)) return -1;
    const Json& v = obj[key];
    for (size_t i = 0; i < names.size(); ++i)
      if (v.is_string() && v.get<std::string>() == names[i]) return static_cast<int>(i);
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "\"" : ", \"") + n + "\"";
    problem(at, v, "must be one of " + list);
    return -2;
  }

  void robot(const Json& j, RobotSpec& r) {
    if (!object(j, "robot", {"l1", "l2", "elbow", "joint_limits_deg", "limits", "dynamics"}))
      return;
    number(j, "l1", "robot", r.l1);
    number(j, "l2", "robot", r.l2);
    integer(j, "elbow", "robot", r.elbow, -1, 1, "must be 1 or -1");
    if (j.contains("dynamics")) dynamics(j["dynamics"], r.dynamics);
    if (j.contains("limits")) rateLimits(j["limits"], r.rateLimitsDeg);
    if (!j.contains("joint_limits_deg")) return;
    const Json& lim = j["joint_limits_deg"];
    const auto pair = [](const Json& v) {
      return v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number();
    };
    if (!lim.is_array() || lim.size() != 2 || !pair(lim[0]) || !pair(lim[1]))
      return problem("robot.joint_limits_deg", lim,
                     "must be [[lo, hi], [lo, hi]] in degrees for θ1 and θ2");
    for (int i = 0; i < 2; ++i)
      for (int k = 0; k < 2; ++k) r.jointLimitsDeg[i][k] = lim[i][k].get<double>();
  }

  // Each kind's [j1, j2], present only where the file has it.
  void rateLimits(const Json& j, RateLimits& limits) {
    const std::string at = "robot.limits";
    std::set<std::string> keys;
    for (RateKind kind : kRateKindList) keys.insert(rateLimitKey(kind));
    if (!object(j, at, keys)) return;
    for (RateKind kind : kRateKindList) {
      if (!j.contains(rateLimitKey(kind))) continue;
      JointPair value{};
      const std::size_t before = problems_.size();
      pair(j, rateLimitKey(kind), at, value, rateUnitDeg(kind));
      if (problems_.size() == before) limits[static_cast<int>(kind)] = value;
    }
  }

  void dynamics(const Json& j, RobotDynamics& d) {
    const std::string at = "robot.dynamics";
    if (!object(j, at,
                {"link_mass", "link_inertia", "payload", "damping", "friction", "rotor_inertia",
                 "gear_ratio", "torque_limit"}))
      return;
    pair(j, "link_mass", at, d.linkMass, "kg");
    pair(j, "link_inertia", at, d.linkInertia, "kg m^2");
    number(j, "payload", at, d.payload);
    pair(j, "damping", at, d.damping, "N m s/rad");
    pair(j, "friction", at, d.friction, "N m");
    pair(j, "rotor_inertia", at, d.rotorInertia, "kg m^2");
    pair(j, "gear_ratio", at, d.gearRatio, "motor turns per joint turn");
    pair(j, "torque_limit", at, d.torqueLimit, "N m");
  }

  void servo(const Json& j, ServoSettings& s) {
    if (!object(j, "servo",
                {"kp", "kd", "velocity_feedforward", "acceleration_feedforward", "pulses_per_rad",
                 "timestep"}))
      return;
    pair(j, "kp", "servo", s.kp, "N m/rad");
    pair(j, "kd", "servo", s.kd, "N m s/rad");
    boolean(j, "velocity_feedforward", "servo", s.velocityFeedForward);
    boolean(j, "acceleration_feedforward", "servo", s.accelerationFeedForward);
    number(j, "pulses_per_rad", "servo", s.pulsesPerRad);
    number(j, "timestep", "servo", s.timestep);
  }

  void points(const Json& j, std::vector<Vec2>& out) {
    if (!j.contains("points")) return missing("path.points");
    const Json& pts = j["points"];
    if (!pts.is_array()) return problem("path.points", pts, "must be an array of [x, y] points");
    if (pts.size() > static_cast<size_t>(limits::kMaxPathPoints))
      return problem("path.points", pts,
                     "TrajLab takes at most " + std::to_string(limits::kMaxPathPoints) + " points");
    out.clear();
    for (size_t i = 0; i < pts.size(); ++i) {
      Vec2 v;
      if (point(pts[i], "path.points[" + std::to_string(i) + "]", v)) out.push_back(v);
    }
  }

  // A compound path's pieces: {"line": [x, y]} or {"arc": [x, y], "center": [x, y], "ccw": b}.
  void pieces(const Json& j, std::vector<PathPiece>& out) {
    if (!j.contains("pieces")) return missing("path.pieces");
    const Json& list = j["pieces"];
    if (!list.is_array())
      return problem("path.pieces", list, "must be an array of {\"line\": …} and {\"arc\": …}");
    if (list.size() > static_cast<size_t>(limits::kMaxPathPoints))
      return problem("path.pieces", list,
                     "TrajLab takes at most " + std::to_string(limits::kMaxPathPoints) + " pieces");
    out.clear();
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string at = "path.pieces[" + std::to_string(i) + "]";
      const Json& item = list[i];
      PathPiece piece;
      if (item.is_object() && item.contains("line")) {
        object(item, at, {"line"});
        if (point(item["line"], at + ".line", piece.end)) out.push_back(piece);
      } else if (item.is_object() && item.contains("arc")) {
        object(item, at, {"arc", "center", "ccw"});
        piece.kind = PathPiece::Kind::Arc;
        for (const char* key : {"center", "ccw"})
          if (!item.contains(key)) missing(at + "." + key);
        const bool end = point(item["arc"], at + ".arc", piece.end);
        const bool center =
            item.contains("center") && point(item["center"], at + ".center", piece.center);
        boolean(item, "ccw", at, piece.ccw);
        if (end && center) out.push_back(piece);
      } else {
        problem(at, item,
                "must be {\"line\": [x, y]} or {\"arc\": [x, y], \"center\": [x, y], \"ccw\": "
                "true or false} [m]");
      }
    }
  }

  void path(const Json& j, PathSpec& p) {
    if (!j.is_object()) return problem("path", j, "must be an object");
    const int type = choice(j, "type", "path", {"polyline", "arc", "freehand", "compound"});
    if (type == -1) return missing("path.type");
    if (type < 0) return;
    p.type = static_cast<PathSpec::Type>(type);
    if (p.type == PathSpec::Type::Compound) {
      object(j, "path", {"type", "start", "pieces"});
      if (j.contains("start"))
        point(j["start"], "path.start", p.start);
      else
        missing("path.start");
      pieces(j, p.pieces);
      return;
    }
    if (p.type == PathSpec::Type::Arc) {
      object(j, "path", {"type", "center", "radius", "start_deg", "end_deg", "ccw"});
      for (const char* key : {"center", "radius", "start_deg", "end_deg"})
        if (!j.contains(key)) missing(std::string("path.") + key);
      if (j.contains("center")) point(j["center"], "path.center", p.center);
      number(j, "radius", "path", p.radius);
      number(j, "start_deg", "path", p.startDeg);
      number(j, "end_deg", "path", p.endDeg);
      boolean(j, "ccw", "path", p.ccw);
      return;
    }
    if (p.type == PathSpec::Type::Freehand) {
      object(j, "path", {"type", "points", "smoothing"});
      number(j, "smoothing", "path", p.smoothing);
    } else {
      object(j, "path", {"type", "points"});
    }
    points(j, p.points);
  }

  // Every mode's keys are known and range-checked in every mode (a --set of the mode keeps the
  // others; knotSpecProblems).
  void knots(const Json& j, KnotSpec& k) {
    if (!object(j, "knots", {"mode", "segments", "s", "tolerance_cm", "error"})) return;
    const int mode = choice(j, "mode", "knots", {"segments", "vertices", "deviation"});
    if (mode >= 0) k.mode = static_cast<KnotSpec::Mode>(mode);
    integer(j, "segments", "knots", k.segments, 1, limits::kMaxSegments);
    number(j, "s", "knots", k.s);
    if (k.mode == KnotSpec::Mode::Deviation && !j.contains("tolerance_cm"))
      missing("knots.tolerance_cm (the path error knots.mode = \"deviation\" keeps within [cm])");
    number(j, "tolerance_cm", "knots", k.toleranceCm);
    const int error = choice(j, "error", "knots",
                             {errorKindName(KnotSpec::ErrorKind::TimeSynchronous),
                              errorKindName(KnotSpec::ErrorKind::Geometric)});
    if (error >= 0) k.error = static_cast<KnotSpec::ErrorKind>(error);
  }

  void timing(const Json& j, TimingSpec& t) {
    if (!object(j, "timing", {"mode", "speed", "duration", "segment_time", "times"})) return;
    const int mode = choice(j, "mode", "timing", {"speed", "duration", "equal", "taught"});
    if (mode >= 0) t.mode = static_cast<TimingSpec::Mode>(mode);
    number(j, "speed", "timing", t.speed);
    number(j, "duration", "timing", t.duration);
    number(j, "segment_time", "timing", t.segmentTime);
    if (!j.contains("times")) return;
    // The taught times, one per path vertex (their rules: timingProblems).
    const Json& times = j["times"];
    if (!times.is_array()) return problem("timing.times", times, "must be an array of times [s]");
    if (times.size() > static_cast<size_t>(limits::kMaxPathPoints))
      return problem("timing.times", times,
                     "TrajLab takes at most " + std::to_string(limits::kMaxPathPoints) + " times");
    t.times.clear();
    for (size_t i = 0; i < times.size(); ++i) {
      if (times[i].is_number())
        t.times.push_back(times[i].get<double>());
      else
        problem("timing.times[" + std::to_string(i) + "]", times[i], "must be a number [s]");
    }
  }

  void planner(const Json& j, PlannerSettings& p) {
    if (!object(j, "planner", {"method", "blend_ratio", "alpha", "block_size"})) return;
    if (j.contains("method")) {
      const Json& v = j["method"];
      if (!v.is_string()) {
        problem("planner.method", v, "must be a string (a method id)");
      } else {
        try {
          p.method = methodFromId(v.get<std::string>());
        } catch (const Error& e) {
          problems_.push_back(std::string("planner.method: ") + e.what());
        }
      }
    }
    number(j, "blend_ratio", "planner", p.blendRatio);
    if (j.contains("alpha")) {
      double alpha = 0;
      number(j, "alpha", "planner", alpha);
      p.alpha = alpha;
    }
    integer(j, "block_size", "planner", p.blockSize, 1, limits::kMaxSegments);
  }

  void scenario(const Json& j, Scenario& s) {
    if (!object(j, "",
                {"trajlab", "name", "robot", "path", "knots", "timing", "planner", "servo_period",
                 "servo", "view"}))
      return;
    if (!j.contains("trajlab"))
      missing("trajlab (the file format version, 1)");
    else if (j["trajlab"] != 1)
      problem("trajlab", j["trajlab"], "this TrajLab reads format version 1");
    text(j, "name", "", s.name);
    if (j.contains("robot")) robot(j["robot"], s.robot);
    const size_t before = problems_.size();
    if (j.contains("path"))
      path(j["path"], s.path);
    else
      missing("path");
    pathUsable_ = problems_.size() == before;
    if (j.contains("knots")) knots(j["knots"], s.knots);
    if (j.contains("timing")) timing(j["timing"], s.timing);
    if (j.contains("planner")) planner(j["planner"], s.planner);
    number(j, "servo_period", "", s.servoPeriod);
    if (j.contains("servo")) servo(j["servo"], s.servo);
    if (j.contains("view")) {
      if (j["view"].is_object()) {
        // The window's view state, checked by the window's own reader.
        s.viewJson = j["view"].dump();
        try {
          viewStateFromJson(s.viewJson);
        } catch (const Error& e) {
          problems_.push_back(e.what());
        }
      } else {
        problem("view", j["view"], "must be an object");
      }
    }
  }

  // Whether the path was read without a problem (its default, no points, is not a path).
  bool pathUsable() const { return pathUsable_; }

 private:
  std::vector<std::string>& problems_;
  bool pathUsable_ = true;
};

// The keys whose value is text: a --set value that is not JSON is taken as a string for them
// (--set planner.method=lspb), and refused for every other key (robot.l1=0.3.5 is a typo, not
// the text "0.3.5").
const std::set<std::string> kTextKeys = {"name",        "path.type",   "knots.mode",
                                         "knots.error", "timing.mode", "planner.method"};

// A --set value: JSON when it is JSON; for a text key, other text as a string. JSON that breaks
// a rule (too deep, a number beyond double range) is an error, not a string.
Json overrideValue(const std::string& setting, const std::string& key,
                   const std::string& valueText) {
  try {
    return parseStrictJson(valueText);
  } catch (const JsonError& e) {
    if (e.kind() == JsonError::Kind::Rule)
      throw Error("--set " + printable(setting) + ": " + e.what());
  }
  if (!kTextKeys.count(key)) {
    std::string list;
    for (const std::string& k : kTextKeys) list += (list.empty() ? "" : ", ") + k;
    throw Error("--set " + printable(setting) + ": the value is not JSON (a number, true, false, " +
                "null, [ … ], { … } or \"text\" in quotes; bare text is a string only for " + list +
                ")");
  }
  if (!isValidUtf8(valueText))
    throw Error("--set " + printable(setting) + ": the value is not valid UTF-8 text");
  return valueText;
}

// How deep JSON nests: 0 for a number or text, 1 for [1, 2], 2 for [[1]]. `value` is within the
// file's depth limit (parseStrictJson checked it), so the recursion is too.
int nestingDepth(const Json& value) {
  int depth = 0;
  if (value.is_structured())
    for (const Json& item : value) depth = std::max(depth, nestingDepth(item));
  return value.is_structured() ? depth + 1 : 0;
}

// The scenario as saved with every default (Scenario{}), where a --set that reaches into an array
// the file does not hold finds the defaults (robot.dynamics.link_mass.0=1 without a dynamics
// block), as it does in a scenario the window or a sweep saved.
const Json& defaultTree() {
  static const Json tree = Json::parse(scenarioToJson(Scenario{}));
  return tree;
}

// Applies one "key.path=value" override to the JSON tree.
void applyOverride(Json& root, const std::string& setting) {
  const size_t eq = setting.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--set " + printable(setting) + ": expected key.path=value");
  const std::string key = setting.substr(0, eq);
  if (!isValidUtf8(key))
    throw Error("--set " + printable(setting) + ": the key is not valid UTF-8 text");
  const Json value = overrideValue(setting, key, setting.substr(eq + 1));
  // The file's nesting limit holds for what a --set makes: the root object and the objects and
  // arrays along the key path, then the value's own.
  const std::size_t parts = static_cast<std::size_t>(std::count(key.begin(), key.end(), '.')) + 1;
  const int depth = nestingDepth(value);
  if (parts + depth > static_cast<std::size_t>(limits::kMaxJsonDepth))
    throw Error("--set " + printable(setting) + ": nested deeper than " +
                std::to_string(limits::kMaxJsonDepth) + " levels (a key path of " +
                std::to_string(parts) + " parts" +
                (depth ? " and a value nested " + std::to_string(depth) + " deep" : "") + ")");

  Json* node = &root;
  const Json* defaults = &defaultTree();
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (part.empty())
      throw Error("--set " + printable(setting) + ": empty part in key '" + printable(key) + "'");
    // A missing array takes its default, so that an index into it means what it means there.
    if (node->is_null() && defaults && defaults->is_array()) *node = *defaults;
    const bool index = part.find_first_not_of("0123456789") == std::string::npos;
    if (index && node->is_array()) {
      // Compared as text first, so that an index of any length is refused, never converted.
      const std::string size = std::to_string(node->size());
      const std::string digits =
          part.substr(std::min(part.find_first_not_of('0'), part.size() - 1));
      if (digits.size() > size.size() || (digits.size() == size.size() && digits >= size))
        throw Error("--set " + printable(setting) + ": index " + printable(part) +
                    " is past the end (size " + size + ")");
      const std::size_t at = std::stoul(digits);
      node = &(*node)[at];
      defaults =
          defaults && defaults->is_array() && at < defaults->size() ? &(*defaults)[at] : nullptr;
    } else if (node->is_object() || node->is_null()) {
      node = &(*node)[part];
      defaults = defaults && defaults->is_object() && defaults->contains(part) ? &(*defaults)[part]
                                                                               : nullptr;
    } else {
      throw Error("--set " + printable(setting) + ": '" +
                  printable(key.substr(0, start ? start - 1 : 0)) + "' is not an object");
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  *node = value;
}

// Every message once, in order, with the source in front; at most kMaxProblems of them.
std::vector<std::string> prefixed(const std::string& source, const std::vector<std::string>& list) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  size_t more = 0;
  for (const auto& line : list) {
    if (!seen.insert(line).second) continue;
    if (out.size() == kMaxProblems) {
      ++more;
      continue;
    }
    out.push_back(source + ": " + line);
  }
  if (more > 0)
    out.push_back(source + ": … and " + std::to_string(more) + " more problem" +
                  (more == 1 ? "" : "s"));
  return out;
}

}  // namespace

namespace {

std::vector<std::string> meaningProblems(const Scenario& s, bool pathUsable);

// A file is only written when it reads back: every number finite (JSON has no NaN or infinity;
// they would be written as null) and every text valid UTF-8. Throws Error naming the key.
void requireWritable(const Json& value, const std::string& where) {
  if (value.is_number_float() && !std::isfinite(value.get<double>()))
    throw Error("cannot save: " + where + " = " + fmt(value.get<double>()) +
                " is not a finite number");
  if (value.is_string() && !isValidUtf8(value.get_ref<const std::string&>()))
    throw Error("cannot save: " + where + " = \"" + printable(value.get<std::string>()) +
                "\" is not valid UTF-8 text");
  if (value.is_array())
    for (size_t i = 0; i < value.size(); ++i)
      requireWritable(value[i], where + "[" + std::to_string(i) + "]");
  if (value.is_object())
    for (const auto& [key, item] : value.items()) requireWritable(item, jsonPath(where, key));
}

}  // namespace

ScenarioError::ScenarioError(std::vector<std::string> problems)
    : Error(joined(problems)), problems_(std::move(problems)) {}

Scenario parseScenario(const std::string& text, const std::string& source,
                       const std::vector<std::string>& overrides) {
  // Syntax first: a file that is not JSON has nothing more to say.
  Json root;
  try {
    root = parseStrictJson(text);
  } catch (const JsonError& e) {
    throw ScenarioError({source + ": " + e.what()});
  }
  for (const auto& setting : overrides) {
    try {
      applyOverride(root, setting);
    } catch (const Error& e) {
      throw ScenarioError({e.what()});
    }
  }

  // Form (types, unknown keys), then meaning (ranges, reach, planner fit).
  Scenario scenario;
  std::vector<std::string> problems;
  Reader reader(problems);
  reader.scenario(root, scenario);
  // A value with a form problem keeps its (valid) default, so the meaning checks still report
  // every other problem without knock-on errors; a path with one is not checked further.
  for (const std::string& p : meaningProblems(scenario, reader.pathUsable())) problems.push_back(p);
  if (!problems.empty()) throw ScenarioError(prefixed(source, problems));
  return scenario;
}

Scenario loadScenario(const std::string& file, const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = readFile(file);
  } catch (const Error& e) {
    throw ScenarioError({e.what()});
  }
  return parseScenario(text, file, overrides);
}

std::vector<std::string> checkScenario(const Scenario& s) {
  return meaningProblems(s, true);
}

namespace {

std::vector<std::string> meaningProblems(const Scenario& s, bool pathUsable) {
  std::vector<std::string> problems;
  const auto check = [&](auto&& step) {
    try {
      step();
      return true;
    } catch (const Error& e) {
      problems.push_back(e.what());
      return false;
    }
  };
  check([&] { checkServoPeriod(s.servoPeriod); });
  check([&] { validateSettings(s.planner); });
  for (const auto& list : {rateLimitProblems(s.robot.rateLimitsDeg),
                           dynamicsProblems(s.robot.dynamics), servoProblems(s.servo)})
    problems.insert(problems.end(), list.begin(), list.end());
  std::optional<Scara> robot;
  std::optional<Path> path;
  check([&] { robot.emplace(s.robot.params()); });
  if (pathUsable) check([&] { path.emplace(s.path.build()); });
  // Every knot and timing key, whichever mode uses it.
  const size_t before = problems.size();
  for (const auto& list : {knotSpecProblems(s.knots), timingProblems(s.timing)})
    problems.insert(problems.end(), list.begin(), list.end());
  if (!robot || !path || problems.size() > before) return problems;
  // A deviation spec: the path within reach and limits everywhere; its knots come from planning
  // (planningProblems).
  if (s.knots.mode == KnotSpec::Mode::Deviation) {
    check([&] { const JointPath walked(*path, *robot); });
    return problems;
  }
  // The path within reach and limits everywhere, every knot made one at a time (a 10⁵-knot
  // scenario is checked in flat memory).
  check([&] {
    KnotStream knots(*path, s.knots, s.timing, *robot);
    while (!knots.done()) knots.next();
  });
  return problems;
}

}  // namespace

std::string scenarioToJson(const Scenario& s) {
  Json root = Json::object();
  root["trajlab"] = 1;
  root["name"] = s.name;
  const RobotDynamics& d = s.robot.dynamics;
  root["robot"] = {{"l1", s.robot.l1},
                   {"l2", s.robot.l2},
                   {"elbow", s.robot.elbow},
                   {"joint_limits_deg", s.robot.jointLimitsDeg},
                   {"dynamics",
                    {{"link_mass", d.linkMass},
                     {"link_inertia", d.linkInertia},
                     {"payload", d.payload},
                     {"damping", d.damping},
                     {"friction", d.friction},
                     {"rotor_inertia", d.rotorInertia},
                     {"gear_ratio", d.gearRatio},
                     {"torque_limit", d.torqueLimit}}}};
  // Only the kinds the scenario limits (none: no "limits" key).
  for (RateKind kind : kRateKindList) {
    const auto& limit = s.robot.rateLimitsDeg[static_cast<int>(kind)];
    if (limit) root["robot"]["limits"][rateLimitKey(kind)] = *limit;
  }
  const auto pointJson = [](const Vec2& p) { return Json::array({p.x(), p.y()}); };
  Json path;
  switch (s.path.type) {
    case PathSpec::Type::Arc:
      path = {{"type", "arc"},
              {"center", pointJson(s.path.center)},
              {"radius", s.path.radius},
              {"start_deg", s.path.startDeg},
              {"end_deg", s.path.endDeg},
              {"ccw", s.path.ccw}};
      break;
    case PathSpec::Type::Compound: {
      Json pieces = Json::array();
      for (const PathPiece& piece : s.path.pieces) {
        if (piece.kind == PathPiece::Kind::Line)
          pieces.push_back({{"line", pointJson(piece.end)}});
        else
          pieces.push_back({{"arc", pointJson(piece.end)},
                            {"center", pointJson(piece.center)},
                            {"ccw", piece.ccw}});
      }
      path = {{"type", "compound"}, {"start", pointJson(s.path.start)}, {"pieces", pieces}};
      break;
    }
    case PathSpec::Type::Polyline:
    case PathSpec::Type::Freehand: {
      Json points = Json::array();
      for (const Vec2& p : s.path.points) points.push_back(pointJson(p));
      path = {{"type", s.path.type == PathSpec::Type::Polyline ? "polyline" : "freehand"},
              {"points", points}};
      if (s.path.type == PathSpec::Type::Freehand) path["smoothing"] = s.path.smoothing;
      break;
    }
  }
  root["path"] = path;
  // Each mode writes the keys it uses: a deviation spec, not the n it resolves to.
  static const char* knotModes[] = {"segments", "vertices", "deviation"};
  if (s.knots.mode == KnotSpec::Mode::Deviation)
    root["knots"] = {{"mode", knotModes[static_cast<int>(s.knots.mode)]},
                     {"tolerance_cm", s.knots.toleranceCm},
                     {"s", s.knots.s},
                     {"error", errorKindName(s.knots.error)}};
  else
    root["knots"] = {{"mode", knotModes[static_cast<int>(s.knots.mode)]},
                     {"segments", s.knots.segments},
                     {"s", s.knots.s}};
  static const char* timingModes[] = {"speed", "duration", "equal", "taught"};
  root["timing"] = {{"mode", timingModes[static_cast<int>(s.timing.mode)]},
                    {"speed", s.timing.speed},
                    {"duration", s.timing.duration},
                    {"segment_time", s.timing.segmentTime}};
  if (!s.timing.times.empty()) root["timing"]["times"] = s.timing.times;
  Json planner = {{"method", std::string(methodInfo(s.planner.method).id)},
                  {"blend_ratio", s.planner.blendRatio},
                  {"block_size", s.planner.blockSize}};
  if (s.planner.alpha) planner["alpha"] = *s.planner.alpha;
  root["planner"] = planner;
  root["servo_period"] = s.servoPeriod;
  root["servo"] = {{"kp", s.servo.kp},
                   {"kd", s.servo.kd},
                   {"velocity_feedforward", s.servo.velocityFeedForward},
                   {"acceleration_feedforward", s.servo.accelerationFeedForward},
                   {"pulses_per_rad", s.servo.pulsesPerRad},
                   {"timestep", s.servo.timestep}};
  if (!s.viewJson.empty()) root["view"] = parseStrictJson(s.viewJson);
  requireWritable(root, "");
  return root.dump(2) + "\n";
}

void saveScenario(const std::string& file, const Scenario& scenario) {
  writeFileAtomically(file, scenarioToJson(scenario));
}

}  // namespace trajlab
