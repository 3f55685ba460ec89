// trajlab-cli sweep: one scenario key varied over evenly spaced values, the methods compared at
// each (core/tune/sweep.h).

#include <unistd.h>

#include <QApplication>
#include <algorithm>
#include <cctype>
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

// A value as the key took it: the integer's digits, or the shortest text of the double.
std::string valueText(const SweepResult& r, double value) {
  return r.integer ? keyValueText(value, true) : exactNumber(value);
}

// The table: a value column, then per method the metric; a method's errors listed below it.
void printTable(std::ostream& out, const Scenario& scenario, const SweepResult& r,
                const std::string& metric) {
  out << printable(scenario.name, 200) << ": " << metric << " at " << r.values.size()
      << " values of " << r.key << "\n\n";
  std::vector<std::string> header{r.key};
  for (const SweptMethod& m : r.methods) header.emplace_back(methodInfo(m.method).id);
  TextTable table(header);
  // Each distinct error once, with the values and methods it came at, in order of appearance.
  std::vector<std::string> errors;
  std::map<std::string, std::pair<std::vector<std::string>, std::vector<std::string>>> where;
  for (size_t v = 0; v < r.values.size(); ++v) {
    std::vector<std::string> row{fmt(r.values[v])};
    for (const SweptMethod& m : r.methods) {
      const json& cell = m.rows[v];
      if (!cell.contains("error")) {
        row.push_back(fmt(metricValue(cell, metric)));
        continue;
      }
      row.emplace_back("–");
      const std::string message = cell["error"].get<std::string>();
      if (!where.count(message)) errors.push_back(message);
      auto& [values, methods] = where[message];
      const std::string value = valueText(r, r.values[v]), id(methodInfo(m.method).id);
      if (values.empty() || values.back() != value) values.push_back(value);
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
    out << "– " << r.key << " = " << joined(values) << ", "
        << (methods.size() == r.methods.size() && methods.size() > 1 ? "every method"
                                                                     : joined(methods))
        << ": " << message << "\n";
  }
}

// The CSV: a line per value, a column per method (empty where it has no row).
void printCsv(std::ostream& out, const SweepResult& r, const std::string& metric) {
  out << r.key;
  for (const SweptMethod& m : r.methods) out << "," << methodInfo(m.method).id;
  out << "\n";
  for (size_t v = 0; v < r.values.size(); ++v) {
    out << valueText(r, r.values[v]);
    for (const SweptMethod& m : r.methods)
      out << ","
          << (m.rows[v].contains("error") ? "" : exactNumber(metricValue(m.rows[v], metric)));
    out << "\n";
  }
}

// The size of a --plot image, in logical pixels (a PNG has twice as many).
constexpr int kPlotWidth = 900, kPlotHeight = 560;

// Refuses a --plot file whose extension names no image format, before anything is planned.
void checkPlotFile(const std::string& file) {
  std::string ext = fileExtension(file);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".png" && ext != ".svg" && ext != ".pdf")
    throw UsageError("--plot " + file + ": unknown image format '" + fileExtension(file) +
                     "' (use .png, .svg or .pdf)");
}

// Draws the sweep as the window's Sweep dock does (ui/sweep/sweep_plot.h) into `file`. Makes the
// QApplication the widgets need when there is none, on the offscreen platform without a display.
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
      "On a terminal a progress bar runs on standard error.\n",
      {{"--param", "--from", "--to", "--steps", "--methods", "--metric", "--plot"},
       {"--json", "--csv"}},
      runSweep};
}

}  // namespace trajlab::cli
