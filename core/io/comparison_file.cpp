#include "io/comparison_file.h"

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/file_io.h"
#include "io/finite_values.h"
#include "io/number_text.h"

namespace trajlab {

using json = nlohmann::ordered_json;

namespace {

constexpr double kCmPerM = 100.0;

json jointJson(const JointMetrics& jm, bool listed) {
  json impulses = listed ? json::array() : json();
  for (const Impulse& i : jm.impulses)
    impulses.push_back({{"t", i.t}, {"dv_deg_s", radToDeg(i.dv)}});
  return {{"max_path_error_deg", radToDeg(jm.pathError.max)},
          {"mean_path_error_deg", radToDeg(jm.pathError.mean)},
          {"max_vel_deg_s", radToDeg(jm.maxVel)},
          {"mean_vel_deg_s", radToDeg(jm.meanVel)},
          {"max_acc_deg_s2", radToDeg(jm.maxAcc)},
          {"mean_acc_deg_s2", radToDeg(jm.meanAcc)},
          {"mean_acc_incl_impulses_deg_s2", radToDeg(jm.meanAccInclImpulses)},
          {"impulses", impulses},
          {"impulse_count", jm.impulseCount},
          {"max_jerk_deg_s3", radToDeg(jm.maxJerk)}};
}

// One method's entry of the JSON file, every number checked finite.
json methodJson(const MethodOutcome& o) {
  const MethodInfo& info = methodInfo(o.method);
  json entry = {{"id", std::string(info.id)}, {"name", std::string(info.name)}};
  if (!o.result) {
    entry["error"] = o.error;
    return entry;
  }
  entry.update(metricsJson(o.result->metrics));
  requireFiniteJson(entry, info.id);
  return entry;
}

}  // namespace

json metricsJson(const Metrics& m) {
  json entry;
  entry["duration_s"] = m.duration;
  entry["max_path_error_cm"] = kCmPerM * m.cartesianError.max;
  entry["mean_path_error_cm"] = kCmPerM * m.cartesianError.mean;
  json geometricJoints = json::array();
  for (const JointMetrics& jm : m.joints)
    geometricJoints.push_back({{"max_path_error_deg", radToDeg(jm.geometricPathError.max)},
                               {"mean_path_error_deg", radToDeg(jm.geometricPathError.mean)}});
  entry["geometric"] = {{"max_path_error_cm", kCmPerM * m.geometricCartesianError.max},
                        {"mean_path_error_cm", kCmPerM * m.geometricCartesianError.mean},
                        {"joints", geometricJoints}};
  json joints = json::array();
  for (const JointMetrics& jm : m.joints) joints.push_back(jointJson(jm, m.listed));
  entry["joints"] = joints;
  json continuity = m.listed ? json::array() : json();
  for (Continuity c : m.continuity) continuity.push_back(continuityName(c));
  entry["continuity"] = continuity;
  json counts = json::object();
  for (Continuity c : {Continuity::C0, Continuity::C1, Continuity::C2})
    counts[continuityName(c)] = m.continuityCount[static_cast<int>(c)];
  entry["continuity_counts"] = counts;
  return entry;
}

std::string comparisonJson(const std::vector<MethodOutcome>& outcomes) {
  json methods = json::array();
  for (const MethodOutcome& o : outcomes) methods.push_back(methodJson(o));
  return json{{"methods", methods}}.dump(2) + "\n";
}

std::string comparisonCsv(const std::vector<MethodOutcome>& outcomes) {
  std::string text =
      "id,name,joint,duration_s,max_path_error_deg,max_path_error_cm,mean_path_error_deg,"
      "mean_path_error_cm,geometric_max_path_error_deg,geometric_max_path_error_cm,"
      "geometric_mean_path_error_deg,geometric_mean_path_error_cm,max_vel_deg_s,mean_vel_deg_s,"
      "max_acc_deg_s2,mean_acc_deg_s2,mean_acc_incl_impulses_deg_s2,impulses,max_jerk_deg_s3,"
      "error\n";
  for (const MethodOutcome& o : outcomes) {
    const MethodInfo& info = methodInfo(o.method);
    const std::string head = std::string(info.id) + ",\"" + std::string(info.name) + "\",";
    if (!o.result) {
      std::string quoted = o.error;
      for (size_t at = quoted.find('"'); at != std::string::npos; at = quoted.find('"', at + 2))
        quoted.insert(at, "\"");
      text += head + ",,,,,,,,,,,,,,,,,\"" + quoted + "\"\n";
      continue;
    }
    methodJson(o);  // every number finite (the CSV holds the same ones)
    const Metrics& m = o.result->metrics;
    for (int j = 0; j < kJoints; ++j) {
      const JointMetrics& jm = m.joints[j];
      const double values[] = {m.duration,
                               radToDeg(jm.pathError.max),
                               kCmPerM * m.cartesianError.max,
                               radToDeg(jm.pathError.mean),
                               kCmPerM * m.cartesianError.mean,
                               radToDeg(jm.geometricPathError.max),
                               kCmPerM * m.geometricCartesianError.max,
                               radToDeg(jm.geometricPathError.mean),
                               kCmPerM * m.geometricCartesianError.mean,
                               radToDeg(jm.maxVel),
                               radToDeg(jm.meanVel),
                               radToDeg(jm.maxAcc),
                               radToDeg(jm.meanAcc),
                               radToDeg(jm.meanAccInclImpulses),
                               static_cast<double>(jm.impulseCount),
                               radToDeg(jm.maxJerk)};
      text += head + std::to_string(j + 1);
      for (double v : values) text += "," + exactNumber(v);
      text += ",\n";
    }
  }
  return text;
}

void saveComparison(const std::string& file, const std::vector<MethodOutcome>& outcomes) {
  const std::string ext = fileExtension(file);
  if (ext == ".json")
    writeFileAtomically(file, comparisonJson(outcomes));
  else if (ext == ".csv")
    writeFileAtomically(file, comparisonCsv(outcomes));
  else
    throw Error(file + ": unknown comparison format '" + ext + "' (use .json or .csv)");
}

}  // namespace trajlab
