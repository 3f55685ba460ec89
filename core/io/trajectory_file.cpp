#include "io/trajectory_file.h"

#include <array>
#include <iterator>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/file_io.h"
#include "io/export_meta.h"
#include "io/finite_values.h"
#include "io/number_text.h"
#include "pipeline/prepared_scenario.h"
#include "plan/method_info.h"

namespace trajlab {

using json = nlohmann::ordered_json;

namespace {

// A sample's row, in the order of the CSV header's columns.
constexpr const char* kColumns[] = {"t", "q1", "q2", "dq1", "dq2", "ddq1", "ddq2", "x", "y"};
std::array<double, std::size(kColumns)> rowOf(const Sample& s) {
  return {s.t, s.q[0], s.q[1], s.dq[0], s.dq[1], s.ddq[0], s.ddq[1], s.tool.x(), s.tool.y()};
}

}  // namespace

void appendCsvRow(std::string& text, const Sample& s) {
  const auto row = rowOf(s);
  for (size_t c = 0; c < row.size(); ++c) {
    if (c) text += ',';
    text += exactNumber(row[c]);
  }
  text += '\n';
}

void requireFiniteSample(const Sample& sample, Method method) {
  const auto row = rowOf(sample);
  for (size_t c = 0; c < row.size(); ++c)
    requireFinite(row[c], methodInfo(method).id, kColumns[c], sample.t);
}

std::string trajectoryCsv(const PlanResult& result) {
  for (const Sample& s : result.samples) requireFiniteSample(s, result.settings.method);
  std::string text = kTrajectoryCsvHeader;
  text.reserve(result.samples.size() * 160);
  for (const Sample& s : result.samples) appendCsvRow(text, s);
  return text;
}

std::string trajectoryJson(const PreparedScenario& prepared, const PlanResult& result) {
  const std::string_view method = methodInfo(result.settings.method).id;
  for (const Sample& s : result.samples) requireFiniteSample(s, result.settings.method);
  json root;
  root["scenario"] = prepared.scenario.name;
  root["method"] = std::string(methodInfo(result.settings.method).id);
  root["servo_period"] = prepared.scenario.servoPeriod;

  // Knots, as `trajlab-cli knots --json` prints them.
  const KnotSet& knots = prepared.knots;
  json knotList = json::array();
  for (int k = 0; k <= knots.segments(); ++k)
    knotList.push_back({{"t", knots.time[k]},
                        {"x", knots.point[k].x()},
                        {"y", knots.point[k].y()},
                        {"q", {knots.q[k][0], knots.q[k][1]}}});
  root["knots"] = knotList;

  // Pieces: coefficients of τ^0 … τ^degree per joint, τ = t − t0 [s].
  json pieces = json::array();
  for (const Piece<double>& p : result.trajectory.pieces()) {
    json coefficients = json::array();
    for (int j = 0; j < kJoints; ++j)
      coefficients.push_back(std::vector<double>(p.c[j].begin(), p.c[j].begin() + p.degree + 1));
    pieces.push_back({{"t0", p.t0},
                      {"duration", p.duration},
                      {"degree", p.degree},
                      {"segment", p.segment},
                      {"block", p.block},
                      {"coefficients", coefficients}});
  }
  root["pieces"] = pieces;
  requireFiniteJson(root, method);  // the knots and pieces; the samples are checked above

  // Samples, column by column.
  json samples;
  const auto column = [&](const char* name, auto get) {
    std::vector<double> values;
    values.reserve(result.samples.size());
    for (const Sample& s : result.samples) values.push_back(get(s));
    samples[name] = values;
  };
  column("t", [](const Sample& s) { return s.t; });
  column("q1", [](const Sample& s) { return s.q[0]; });
  column("q2", [](const Sample& s) { return s.q[1]; });
  column("dq1", [](const Sample& s) { return s.dq[0]; });
  column("dq2", [](const Sample& s) { return s.dq[1]; });
  column("ddq1", [](const Sample& s) { return s.ddq[0]; });
  column("ddq2", [](const Sample& s) { return s.ddq[1]; });
  column("x", [](const Sample& s) { return s.tool.x(); });
  column("y", [](const Sample& s) { return s.tool.y(); });
  root["samples"] = samples;
  return root.dump(1) + "\n";
}

std::string trajectoriesCsv(const ExportMeta& meta, const std::vector<const PlanResult*>& results) {
  std::string text = metaCsvLines(meta) + kTrajectoriesCsvHeader;
  for (const PlanResult* r : results) {
    for (const Sample& s : r->samples) requireFiniteSample(s, r->settings.method);
    const std::string id(methodInfo(r->settings.method).id);
    for (const Sample& s : r->samples) {
      text += id + ',';
      appendCsvRow(text, s);
    }
  }
  return text;
}

std::string trajectoriesJson(const ExportMeta& meta, const PreparedScenario& prepared,
                             const std::vector<const PlanResult*>& results) {
  json methods = json::array();
  for (const PlanResult* r : results) methods.push_back(json::parse(trajectoryJson(prepared, *r)));
  return json{{"meta", metaJson(meta)}, {"methods", methods}}.dump(1) + "\n";
}

namespace {

// Writes `toCsv()` or `toJson()` by the file's extension, atomically.
template <class Csv, class Json>
void saveByExtension(const std::string& file, const Csv& toCsv, const Json& toJson) {
  const std::string ext = fileExtension(file);
  if (ext == ".csv")
    writeFileAtomically(file, toCsv());
  else if (ext == ".json")
    writeFileAtomically(file, toJson());
  else
    throw Error(file + ": unknown trajectory format '" + ext + "' (use .csv or .json)");
}

}  // namespace

void saveTrajectories(const std::string& file, const ExportMeta& meta,
                      const PreparedScenario& prepared,
                      const std::vector<const PlanResult*>& results) {
  saveByExtension(
      file, [&] { return trajectoriesCsv(meta, results); },
      [&] { return trajectoriesJson(meta, prepared, results); });
}

void saveTrajectory(const std::string& file, const PreparedScenario& prepared,
                    const PlanResult& result) {
  saveByExtension(
      file, [&] { return trajectoryCsv(result); },
      [&] { return trajectoryJson(prepared, result); });
}

}  // namespace trajlab
