// trajlab-cli sweep: one scenario key (or two) varied over evenly spaced values, the methods
// compared at each (core/tune/sweep.h).

#include <unistd.h>

#include <QApplication>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "cli/method_list.h"
#include "common/file_io.h"
#include "common/limits.h"
#include "io/number_text.h"
#include "io/text_table.h"
#include "plan/method_info.h"
#include "scenario/scenario.h"
#include "sweep/sweep_heat_map.h"
#include "sweep/sweep_plot.h"
#include "tune/metric_path.h"
#include "tune/sweep.h"
#include "tune/swept_key.h"

namespace trajlab::cli {

namespace {

using json = nlohmann::ordered_json;

// The bar on a terminal: "  sweep [#######.............] 12/41 values".
void printProgress(std::ostream& err, int done, int total) {
  constexpr int kWidth = 30;
  const int filled = done * kWidth / total;
  err << "\r  sweep [" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] "
      << done << "/" << total << " values" << (done == total ? "\n" : "") << std::flush;
}

// A value as its key took it: the integer's digits, or the shortest text of the double.
std::string valueText(double value, bool integer) {
  return integer ? keyValueText(value, true) : exactNumber(value);
}

// The sweep's points, each with its cells in the table and CSV and its text in messages: a value
// of the key, or for two keys a pair of values (the second key's along each of the first's).
struct Point {
  size_t i, j;
  std::vector<double> values;  // the point's value of each key
  std::string text;            // "2" or "(2, 12)"
};

std::vector<Point> points(const SweepResult& r) {
  std::vector<Point> out;
  for (size_t i = 0; i < r.values.size(); ++i) {
    if (!r.twoKeys()) {
      out.push_back({i, 0, {r.values[i]}, valueText(r.values[i], r.integer)});
      continue;
    }
    for (size_t j = 0; j < r.values2.size(); ++j)
      out.push_back({i,
                     j,
                     {r.values[i], r.values2[j]},
                     "(" + valueText(r.values[i], r.integer) + ", " +
                         valueText(r.values2[j], r.integer2) + ")"});
  }
  return out;
}

// The keys' header cells, and how messages name a point's keys ("knots.s", "(knots.s,
// knots.segments)").
std::vector<std::string> keyColumns(const SweepResult& r) {
  if (!r.twoKeys()) return {r.key};
  return {r.key, r.key2};
}
std::string keysText(const SweepResult& r) {
  return r.twoKeys() ? "(" + r.key + ", " + r.key2 + ")" : r.key;
}

// The table: a column per key, then per method the metric; a method's errors listed below it.
void printTable(std::ostream& out, const Scenario& scenario, const SweepResult& r,
                const std::string& metric) {
  out << printable(scenario.name, 200) << ": " << metric << " at "
      << (r.twoKeys() ? std::to_string(r.values.size()) + " × " + std::to_string(r.values2.size()) +
                            " values of " + r.key + " and " + r.key2
                      : std::to_string(r.values.size()) + " values of " + r.key)
      << "\n\n";
  std::vector<std::string> header = keyColumns(r);
  for (const SweptMethod& m : r.methods) header.emplace_back(methodInfo(m.method).id);
  TextTable table(header);
  // Each distinct error once, with the points and methods it came at, in order of appearance.
  std::vector<std::string> errors;
  std::map<std::string, std::pair<std::vector<std::string>, std::vector<std::string>>> where;
  for (const Point& p : points(r)) {
    std::vector<std::string> row;
    for (const double v : p.values) row.push_back(fmt(v));
    for (size_t k = 0; k < r.methods.size(); ++k) {
      const SweptMethod& m = r.methods[k];
      const json& cell = r.row(k, p.i, p.j);
      if (!cell.contains("error")) {
        row.push_back(fmt(metricValue(cell, metric)));
        continue;
      }
      row.emplace_back("–");
      const std::string message = cell["error"].get<std::string>();
      if (!where.count(message)) errors.push_back(message);
      auto& [values, methods] = where[message];
      const std::string id(methodInfo(m.method).id);
      if (values.empty() || values.back() != p.text) values.push_back(p.text);
      if (std::find(methods.begin(), methods.end(), id) == methods.end()) methods.push_back(id);
    }
    table.add(row);
  }
  table.print(out);
  for (const std::string& message : errors) {
    const auto& [values, methods] = where.at(message);
    const auto joined = [](const std::vector<std::string>& list) {
      std::string text;
      for (const std::string& item : list) text += (text.empty() ? "" : ", ") + item;
      return text;
    };
    out << "– " << keysText(r) << " = " << joined(values) << ", "
        << (methods.size() == r.methods.size() && methods.size() > 1 ? "every method"
                                                                     : joined(methods))
        << ": " << message << "\n";
  }
}

// The CSV: a line per point, a column per key, then one per method (empty where it has no row).
void printCsv(std::ostream& out, const SweepResult& r, const std::string& metric) {
  const std::vector<std::string> keys = keyColumns(r);
  for (size_t k = 0; k < keys.size(); ++k) out << (k ? "," : "") << keys[k];
  for (const SweptMethod& m : r.methods) out << "," << methodInfo(m.method).id;
  out << "\n";
  for (const Point& p : points(r)) {
    out << valueText(p.values[0], r.integer);
    if (r.twoKeys()) out << "," << valueText(p.values[1], r.integer2);
    for (size_t k = 0; k < r.methods.size(); ++k) {
      const json& cell = r.row(k, p.i, p.j);
      out << "," << (cell.contains("error") ? "" : exactNumber(metricValue(cell, metric)));
    }
    out << "\n";
  }
}

// The size of a --plot image, in logical pixels (a PNG has twice as many).
constexpr int kPlotWidth = 900, kPlotHeight = 560;

// A heat map's image: a panel of kPanelWidth × kPanelHeight per method, as many columns as rows
// (one more column when they do not come out even), and room for the colour scale.
constexpr int kPanelWidth = 560, kPanelHeight = 420, kScaleWidth = 110;
QSize heatMapSize(size_t methods) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(methods))));
  const int rows = (static_cast<int>(methods) + columns - 1) / columns;
  return {columns * kPanelWidth + kScaleWidth, rows * kPanelHeight};
}

// Refuses a --plot file whose extension names no image format, before anything is planned.
void checkPlotFile(const std::string& file) {
  std::string ext = fileExtension(file);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".png" && ext != ".svg" && ext != ".pdf")
    throw UsageError("--plot " + file + ": unknown image format '" + fileExtension(file) +
                     "' (use .png, .svg or .pdf)");
}

// Draws the sweep as the window's Sweep dock does into `file`: the metric against the key
// (ui/sweep/sweep_plot.h), or for two keys a heat map panel per method (ui/sweep/sweep_heat_map.h),
// its image larger with more panels. Makes the QApplication the widgets need when there is none,
// on the offscreen platform without a display.
void savePlot(const SweepResult& result, const std::string& metric, const std::string& file) {
  std::unique_ptr<QApplication> application;
  if (!QCoreApplication::instance()) {
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY") &&
        !std::getenv("QT_QPA_PLATFORM"))
      setenv("QT_QPA_PLATFORM", "offscreen", 1);
    static int argc = 1;
    static char name[] = "trajlab-cli";
    static char* argv[] = {name, nullptr};
    application = std::make_unique<QApplication>(argc, argv);
  } else if (!qobject_cast<QApplication*>(QCoreApplication::instance())) {
    throw Error("--plot " + file + ": this process has no QApplication to draw with");
  }
  if (result.twoKeys()) {
    const QSize size = heatMapSize(result.methods.size());
    SweepHeatMap map;
    map.resize(size);
    map.setResult(result, metric);
    map.exportTo(QString::fromStdString(file), size);  // atomically
    return;
  }
  SweepPlot plot;
  plot.resize(kPlotWidth, kPlotHeight);
  plot.setResult(result, metric);
  plot.exportTo(QString::fromStdString(file), QSize(kPlotWidth, kPlotHeight));  // atomically
}

int runSweep(const Args& args, std::ostream& out, std::ostream& err) {
  // The options, then the scenario and what it is compared for.
  if (args.has("--json") && args.has("--csv"))
    throw UsageError("--json and --csv exclude each other");
  if (!args.has("--param")) throw UsageError("missing --param KEY");
  if (!args.has("--steps")) throw UsageError("missing --steps N");
  SweepSpec spec;
  spec.key = args.value("--param");
  spec.from = args.realValue("--from");
  spec.to = args.realValue("--to");
  spec.steps = args.intValue("--steps", 0, 2, limits::kMaxSweepSteps);
  // The second key, all or nothing.
  if (args.has("--param2")) {
    if (!args.has("--steps2")) throw UsageError("missing --steps2 M (with --param2)");
    spec.second =
        SweepAxis{args.value("--param2"), args.realValue("--from2"), args.realValue("--to2"),
                  args.intValue("--steps2", 0, 2, limits::kMaxSweepSteps)};
  } else {
    for (const char* option : {"--from2", "--to2", "--steps2"})
      if (args.has(option))
        throw UsageError(std::string(option) + " needs --param2 KEY (the second swept key)");
  }
  const std::string metric = args.value("--metric", "max_path_error_cm");
  if (args.has("--plot")) checkPlotFile(args.value("--plot"));
  const Scenario scenario = scenarioArgument(args);
  spec.methods = methodList(args);
  checkMetric(metric);

  // The sweep, with a bar on a terminal.
  const bool live = ::isatty(STDERR_FILENO);
  const SweepResult result =
      sweep(scenario, args.positional[0], spec,
            live ? SweepProgress([&](int done, int total) { printProgress(err, done, total); })
                 : SweepProgress());
  if (args.has("--json"))
    out << sweepJson(result).dump(2) << "\n";
  else if (args.has("--csv"))
    printCsv(out, result, metric);
  else
    printTable(out, scenario, result, metric);
  if (args.has("--plot")) savePlot(result, metric, args.value("--plot"));
  return kOk;
}

}  // namespace

Command sweepCommand() {
  return {
      "sweep",
      "vary one scenario key over evenly spaced values and compare methods at each",
      "usage: trajlab-cli sweep SCENARIO --param KEY --from A --to B --steps N\n"
      "                         [--param2 KEY2 --from2 A2 --to2 B2 --steps2 M]\n"
      "                         [--methods id,id,…] [--metric M] [--json | --csv]\n"
      "                         [--plot OUT.png|OUT.svg|OUT.pdf]\n"
      "                         [--set key.path=value]...\n\n"
      "Plans SCENARIO at N values of KEY (any numeric key --set takes: knots.s, knots.segments,\n"
      "planner.blend_ratio, planner.block_size, timing.speed, servo_period, …) from A to B,\n"
      "evenly spaced (the first exactly A, the last exactly B; B below A sweeps downwards;\n"
      "N from 2 to 1001), each value loaded as --set KEY=value, and compares the methods\n"
      "(default: every method) at each. An integer key (knots.segments, planner.block_size)\n"
      "takes each value rounded half away from zero; repeated values are kept.\n"
      "The table shows, per value, each method's metric M (default max_path_error_cm): a key\n"
      "path of a compare --json row, e.g. mean_path_error_cm, geometric.max_path_error_cm,\n"
      "joints.1.max_acc_deg_s2 (joints.0 is θ1, joints.1 θ2; deg, cm, s); – where the method\n"
      "cannot run at that value (why, below the table).\n"
      "--json: {param, values, methods: [{id, name, rows}]}, a row per value: exactly the\n"
      "compare --json row without id and name, or {error} when the method (or the scenario)\n"
      "is refused at that value. --csv: a line per value, a column per method for M.\n"
      "--plot OUT also draws M against KEY, a line per method (gaps where it cannot run), as the\n"
      "window's Sweep dock draws it, into OUT by its extension: .png (1800×1120 pixels), .svg or\n"
      ".pdf (900×560 points), written atomically; without a display on the offscreen platform.\n"
      "--param2 KEY2 (another key than KEY, with --from2, --to2, --steps2 as for KEY) sweeps\n"
      "two keys: the N × M points, KEY2's M values along each value of KEY, each loaded as\n"
      "--set KEY=a --set KEY2=b. --json then has param2 and values2, and each method's rows\n"
      "are a grid [N][M]: rows[i][j] exactly the compare --json row at values[i], values2[j];\n"
      "the table and --csv have a line per point (KEY, KEY2, a column per method); --plot\n"
      "draws a heat map of M per method (KEY across, KEY2 up, one colour scale with M's unit),\n"
      "each method's minimum ringed and named in its title (560×420 points per panel).\n"
      "All the points together are bounded as any sweep's values are (refused before planning).\n"
      "On a terminal a progress bar runs on standard error.\n",
      {{"--param", "--from", "--to", "--steps", "--param2", "--from2", "--to2", "--steps2",
        "--methods", "--metric", "--plot"},
       {"--json", "--csv"}},
      runSweep};
}

}  // namespace trajlab::cli
