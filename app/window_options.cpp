#include "window_options.h"

#include <algorithm>

#include "cli/args.h"
#include "common/message_text.h"

namespace trajlab {

namespace {

using cli::UsageError;

// `option`'s value, one of `words`; UsageError "--view top: must be main, 3d, …" otherwise.
std::string oneOf(const cli::Args& args, const std::string& option,
                  const std::vector<std::string>& words) {
  const std::string value = args.value(option);
  if (std::find(words.begin(), words.end(), value) != words.end()) return value;
  std::string rule;
  for (std::size_t i = 0; i < words.size(); ++i)
    rule += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  throw UsageError(option + " " + printable(value) + ": must be " + rule);
}

}  // namespace

std::string windowUsage() {
  return "usage: trajlab [FILE] [--set KEY=VALUE]... [--recovery ask|restore|discard|keep]\n"
         "               [--screenshot OUT.png [--view "
         "main|3d|compare|stream|sweep|explain|tour]]\n"
         "               [--time SECONDS] [--help] [--version]\n\n"
         "TrajLab: on-line trajectory planners for a 2-axis SCARA. Opens FILE (default: the\n"
         "paper's example).\n"
         "  --set KEY=VALUE     set KEY on the scenario as trajlab-cli --set does, as one unsaved\n"
         "                      edit (Undo takes it back); repeatable\n"
         "  --recovery WHAT     unsaved work a TrajLab that did not exit cleanly left: ask (the\n"
         "                      default), restore it (instead of FILE and --set), discard it, or\n"
         "                      keep it for the next start (the default with --screenshot)\n"
         "  --screenshot OUT    render the window to OUT.png and exit\n"
         "  --view VIEW         what --screenshot renders, at the screen's available size: main\n"
         "                      (Draw & tune), compare, stream (workspaces), sweep, explain or\n"
         "                      tour (Learn, the sweep or tour raised), or 3d (the 3D view alone)\n"
         "  --time SECONDS      put the time cursor at SECONDS (within the motion)\n"
         "Exit status: 0 ok, 1 a file or a screenshot failed, 2 usage error.\n";
}

WindowOptions parseWindowOptions(const std::vector<std::string>& arguments) {
  const cli::Args args = cli::parseArgs(
      arguments, {{"--screenshot", "--view", "--time", "--recovery"}, {"--version"}});
  WindowOptions options;
  options.help = args.help;
  options.version = args.has("--version");
  for (const std::string& argument : args.positional)
    if (argument.size() > 1 && argument[0] == '-')
      throw UsageError("unknown option " + printable(argument));
  if (args.positional.size() > 1)
    throw UsageError("unexpected argument " + printable(args.positional[1]) +
                     ": the window opens one FILE");
  if (!args.positional.empty()) options.file = args.positional[0];
  if (args.has("--screenshot")) options.screenshot = args.value("--screenshot");
  if (args.has("--view"))
    options.view =
        oneOf(args, "--view", {"main", "3d", "compare", "stream", "sweep", "explain", "tour"});
  if (args.has("--view") && !options.screenshot)
    throw UsageError("--view says what --screenshot renders: give --screenshot OUT.png");
  if (args.has("--time")) options.time = args.realValue("--time");
  if (args.has("--recovery"))
    options.recovery = oneOf(args, "--recovery", {"ask", "restore", "discard", "keep"});
  options.sets = args.sets;
  return options;
}

}  // namespace trajlab
