// trajlab-cli import: a scenario whose path follows a drawing (G-code, a CSV of taught points).

#include "cli/command.h"
#include "common/limits.h"
#include "import/import_format.h"
#include "import/scenario_from_drawing.h"
#include "scenario/scenario.h"
#include "scenario/scenario_file.h"

namespace trajlab::cli {

namespace {

// --origin X,Y [m].
Vec2 originValue(const Args& args) {
  const std::string text = args.value("--origin");
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos)
    throw UsageError("--origin " + printable(text) + ": expected X,Y in metres (e.g. 0.4,0)");
  return Vec2(parseReal(text.substr(0, comma), "--origin " + printable(text)),
              parseReal(text.substr(comma + 1), "--origin " + printable(text)));
}

// A positive option value, or 0 when it is not given.
double positiveValue(const Args& args, const std::string& option) {
  if (!args.has(option)) return 0;
  const double value = args.realValue(option);
  if (!(value > 0)) throw UsageError(option + " " + args.value(option) + ": must be positive");
  return value;
}

int runImport(const Args& args, std::ostream& out, std::ostream&) {
  if (args.positional.empty()) throw UsageError("missing FILE (the drawing to import)");
  if (args.positional.size() > 1) throw UsageError("unexpected argument " + args.positional[1]);
  if (!args.has("--out")) throw UsageError("missing --out SCENARIO.json");
  if (!args.sets.empty() && !args.has("--base"))
    throw UsageError("--set changes the base scenario: give it with --base");
  const std::string file = args.positional[0];
  const ImportFormat& format = [&]() -> const ImportFormat& {
    if (!args.has("--format")) return requireImportFormatOf(file);
    try {
      return importFormatNamed(args.value("--format"));
    } catch (const Error& e) {
      throw UsageError(e.what());
    }
  }();
  ImportOptions options;
  options.scale = positiveValue(args, "--scale");
  if (args.has("--origin")) options.origin = originValue(args);
  DrawingImport request;
  request.source = file;
  request.speed = positiveValue(args, "--speed");
  request.path = args.intValue("--path", 0, 1, limits::kMaxPathPoints);
  const Scenario base =
      args.has("--base") ? loadScenario(args.value("--base"), args.sets) : paperExample();

  const Drawing drawing = format.read(file, options);
  const Scenario scenario = scenarioFromDrawing(drawing, request, base);
  saveScenario(args.value("--out"), scenario);

  // What was made, and what else the file holds.
  const int k = std::max(request.path, 1);
  const std::size_t count = drawing.paths.size();
  out << printable(args.value("--out"), 200) << ": " << printable(scenario.name, 200) << ", a "
      << (scenario.path.type == PathSpec::Type::Compound ? "compound path of " : "polyline of ")
      << drawing.paths[k - 1].pieces.size() << " pieces\n";
  if (count > 1)
    out << printable(file, 200) << " holds " << count << " sub-paths (--path K chooses one):\n"
        << drawingSummary(drawing) << "\n";
  return kOk;
}

}  // namespace

Command importCommand() {
  std::string formats;
  for (const ImportFormat& format : importFormats())
    formats +=
        "  " + std::string(format.name) + "  " + format.summary + " (" + format.extensions + ")\n";
  return {"import",
          "make a scenario whose path follows a drawing (G-code, CSV of taught points)",
          "usage: trajlab-cli import FILE [--format NAME] [--scale M_PER_UNIT] [--origin X,Y]\n"
          "                          [--speed V] [--path K] [--base SCENARIO.json [--set k=v]...]\n"
          "                          --out SCENARIO.json\n\n"
          "Reads FILE's sub-paths and writes a scenario (the robot, knots, planner and servo of\n"
          "--base, default the paper example) whose path follows sub-path K (1-based, default\n"
          "the first; the output lists the others): a polyline when it is all lines, a compound\n"
          "path of lines and arcs otherwise. Points become p = origin + scale * p_file [m];\n"
          "without --scale, the file's own unit (G20/G21, a CSV unit header), else mm for\n"
          "G-code and m for CSV. Timing: --speed V [m/s], else the file's feed (G-code F),\n"
          "else the base's; a CSV with a t column gives knots at its points at its times\n"
          "(timing.mode \"taught\"). The scenario is checked as validate checks it (reach,\n"
          "joint limits, planning) before it is written (atomically).\n\n"
          "Formats (the extension chooses, --format overrides):\n" +
              formats,
          {{"--format", "--scale", "--origin", "--speed", "--path", "--base", "--out"}, {}},
          runImport};
}

}  // namespace trajlab::cli
