// trajlab-cli plan: plan one method and write the sampled trajectory (.csv or .json), or stream it
// (plan and sample on-line, the path never stored) as CSV.

#include <cstring>

#include "cli/command.h"
#include "cli/method_list.h"
#include "common/error.h"
#include "common/file_io.h"
#include "common/limits.h"
#include "io/export_meta.h"
#include "io/streamed_csv.h"
#include "io/trajectory_file.h"
#include "pipeline/knots_for_accuracy.h"
#include "pipeline/plan_result.h"
#include "pipeline/prepared_scenario.h"
#include "pipeline/stream_plan.h"
#include "plan/method_info.h"
#include "scenario/scenario.h"

namespace trajlab::cli {

namespace {

// --stream: rows written as they are sampled, to FILE.csv (atomically; through, when it is a FIFO
// or a device) or to standard output ("-").
// Everything that can be refused is refused before the first row: the size is bounded (and must
// fit in the file system), and standard output, which cannot be withdrawn, gets its rows only
// after the whole stream has been planned and checked once. What the scenario causes names it.
int runStream(const Args& args, const Scenario& given, std::optional<Method> method,
              std::ostream& out) {
  // A deviation spec resolved once: the checks and the stream (twice, to standard output) take
  // the knots it found.
  const Scenario scenario = onScenario(args, [&] { return resolveKnots(given).scenario; });
  const std::string file = args.value("--out");
  if (file == "-") {
    onScenario(args, [&] {
      return streamTrajectoryCsv(scenario, method, out, "standard output", StreamOutput::Final);
    });
    out.flush();
    return kOk;
  }
  if (fileExtension(file) != ".csv")
    throw UsageError("--stream writes CSV: --out must be FILE.csv or -, got " + file);
  const StreamSize size = onScenario(args, [&] { return checkStream(scenario, method, file); });
  AtomicFileWriter writer(file);
  writer.requireSpace(std::strlen(kTrajectoryCsvHeader) + size.samples * kMaxTrajectoryCsvRowBytes,
                      std::to_string(size.samples) + " samples of at most " +
                          fmt(kMaxTrajectoryCsvRowBytes) + " bytes");
  // A FIFO or a device (written through) cannot take rows back: planned and checked first, as
  // standard output is.
  const StreamOutput output =
      writer.writesThrough() ? StreamOutput::Final : StreamOutput::Withdrawable;
  const StreamSummary summary = onScenario(
      args, [&] { return streamTrajectoryCsv(scenario, method, writer.stream(), file, output); });
  writer.commit();
  out << file << ": " << summary.samples << " samples, " << summary.pieces << " pieces of "
      << methodInfo(method ? *method : scenario.planner.method).name << " over " << summary.segments
      << " knot segments (streamed)\n";
  return kOk;
}

// --methods: every listed method planned on the one prepared scenario and written to one file,
// its metadata first (io/trajectory_file.h: saveTrajectories).
int runMethods(const Args& args, const Scenario& scenario, std::ostream& out) {
  const std::vector<Method> methods = methodList(args);
  const PreparedScenario prepared = onScenario(args, [&] { return prepare(scenario); });
  std::vector<PlanResult> results;
  for (const Method m : methods)
    results.push_back(onScenario(args, [&] { return planMethod(prepared, m); }));
  std::vector<const PlanResult*> shown;
  size_t samples = 0;
  for (const PlanResult& r : results) shown.push_back(&r), samples += r.samples.size();
  const std::string file = args.value("--out");
  saveTrajectories(file, exportMeta(prepared.scenario, args.positional[0], methods, "trajectory"),
                   prepared, shown);
  out << file << ": " << samples << " samples of " << methods.size() << " methods\n";
  return kOk;
}

int runPlan(const Args& args, std::ostream& out, std::ostream&) {
  const Scenario scenario = scenarioArgument(args);
  if (!args.has("--out")) throw UsageError("missing --out FILE (.csv or .json)");
  if (args.has("--methods") && (args.has("--method") || args.has("--stream")))
    throw UsageError("--methods writes several methods to one file: not with --method or --stream");
  if (args.has("--methods")) return runMethods(args, scenario, out);
  std::optional<Method> method;
  if (args.has("--method")) method = methodFromId(args.value("--method"));
  if (args.has("--stream")) return runStream(args, scenario, method, out);
  const PreparedScenario prepared = onScenario(args, [&] { return prepare(scenario); });
  const PlanResult result = onScenario(args, [&] { return planMethod(prepared, method); });
  saveTrajectory(args.value("--out"), prepared, result);
  out << args.value("--out") << ": " << result.samples.size() << " samples, "
      << result.trajectory.pieces().size() << " pieces of "
      << methodInfo(result.settings.method).name << "\n";
  return kOk;
}

}  // namespace

Command planCommand() {
  return {
      "plan",
      "plan one method and write the sampled trajectory",
      "usage: trajlab-cli plan SCENARIO [--method ID | --methods id,id,…] --out FILE [--stream]\n"
      "                        [--set key.path=value]...\n\n"
      "Plans SCENARIO with its own method (or ID) and writes the trajectory:\n"
      "  FILE.csv   header t,q1,q2,dq1,dq2,ddq1,ddq2,x,y; one row per servo sample; SI units;\n"
      "             full double precision\n"
      "  FILE.json  the knots, the pieces (t0, duration, coefficients of τ^k per joint) and\n"
      "             the samples\n"
      "The file is written atomically. Method ids: trajlab-cli compare --help.\n\n"
      "--methods id,id,… writes every listed method into one file, beginning with what made it\n"
      "(\"# key: value\" lines in CSV, a \"meta\" object in JSON: trajlab version, content,\n"
      "scenario name, source file, scenario_fnv1a64 hash, methods, knots, planner, servo_period):\n"
      "  FILE.csv   the long format: header method,t,q1,q2,dq1,dq2,ddq1,ddq2,x,y, each row the\n"
      "             method's own CSV row with its id in front\n"
      "  FILE.json  {meta, methods: [each method's FILE.json as above]}\n\n"
      "--stream plans and samples on-line without storing the path: the knots are made one by\n"
      "one, the pieces sampled as they come and the CSV rows written at once (to FILE.csv, or\n"
      "to standard output for --out -), so memory stays flat however many knots there are\n"
      "(e.g. --set knots.segments=100000). The rows equal those of the CSV written without\n"
      "--stream; the file is written atomically too. Everything that can be refused is refused\n"
      "before the first row: more than " +
          std::to_string(static_cast<long>(limits::kMaxStreamedSamples)) +
          " samples, more than the free space of the file's\n"
          "file system (at 225 bytes a row), and for --out - (or a FIFO or a device, written\n"
          "through) whatever planning finds (the stream is planned once without writing first).\n",
      {{"--method", "--methods", "--out"}, {"--stream"}},
      runPlan};
}

}  // namespace trajlab::cli
