#include "emulator/emulator_options.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "common/error.h"
#include "common/message_text.h"
#include "emulator/controller.h"

namespace trajlab {

namespace {

// The value of an option as a number within [lo, hi]; Error naming the option otherwise.
double number(const std::string& option, const std::string& text, double lo, double hi,
              const std::string& rule) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) ||
      value < lo || value > hi)
    throw Error(option + " " + printable(text) + ": " + rule);
  return value;
}

long long integer(const std::string& option, const std::string& text, long long lo, long long hi) {
  long long value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value < lo || value > hi)
    throw Error(option + " " + printable(text) + ": " + integerRangeRule(lo, hi));
  return value;
}

}  // namespace

std::string emulatorUsage() {
  // The hardware's defaults as emulatedHardware() announces them in HELLO.
  const Hello hardware = emulatedHardware();
  const AxisInfo& axis = hardware.axes[0];
  char resolution[32];
  std::snprintf(resolution, sizeof resolution, "%.2f", axis.pulsesPerRad);
  const long turn = std::lround(axis.pulsesPerRad * 2 * M_PI);
  const auto defaulted = [](const char* option, const std::string& value) {
    return std::string(option) + " (default " + value + ")\n";
  };
  return "usage: trajlab-ctl-sim [--listen tcp://HOST:PORT | --pty] [--fast] [--drop P]\n"
         "                       [--corrupt P] [--delay MS] [--disconnect-after N] [--stall MS]\n"
         "                       [--disconnect-every S]\n"
         "                       [--stall-after N] [--seed S] [--period-us US] [--buffer N]\n"
         "                       [--pulses-per-rad PPR] [--max-rate R] [--max-accel A]\n"
         "                       [--modes ticks|knots|both]\n"
         "                       [--simulate SCENARIO] [--quiet]\n"
         "\n"
         "Emulates TrajLab's dual-CPU pulse controller (resources/protocol/): a knot/IK CPU, a\n"
         "trajectory CPU planning with TrajLab's own planners, a shared ring buffer, a timer\n"
         "interrupt and two pulse generators with ramps. Prints \"listening on tcp://HOST:PORT\"\n"
         "(port 0 picks a free one) or \"pty /dev/pts/N\" first, then a log line per state "
         "change,\n"
         "and totals on exit (SIGINT, SIGTERM, or its standard input closing when it is a pipe).\n"
         "\n"
         "  --listen ADDRESS     TCP address to listen on (default tcp://127.0.0.1:0: loopback)\n"
         "  --pty                a pseudo-terminal instead (hosts open serial:/dev/pts/N)\n"
         "  --fast               timer interrupt as fast as it can instead of in real time\n"
         "  --drop P             drop each frame (either way) with probability P\n"
         "  --corrupt P          flip a bit of each frame's payload or CRC with probability P\n"
         "  --delay MS           deliver each frame MS milliseconds late\n"
         "  --disconnect-after N close the link after N received frames\n"
         "  --disconnect-every S close the link every S seconds of wall time (over all links)\n"
         "  --stall MS           stop reading for MS milliseconds once, after --stall-after\n"
         "  --stall-after N      … N received frames (default 20)\n"
         "  --seed S             seed of the faults (default 1): whether a frame is dropped or\n"
         "                       corrupted follows from the seed, the frame and its sendings "
         "before\n" +
         defaulted("  --period-us US       timer period [us]",
                   std::to_string(hardware.timerPeriodUs)) +
         defaulted("  --buffer N           ring buffer capacity [entries]",
                   std::to_string(hardware.bufferCapacity)) +
         defaulted("  --pulses-per-rad PPR resolution of both axes [pulses/rad]",
                   resolution + (": " + std::to_string(turn) + " a turn")) +
         defaulted("  --max-rate R         pulse rate limit of both axes [pulses/s]",
                   std::to_string(axis.maxPulseRate)) +
         defaulted("  --max-accel A        pulse ramp limit of both axes [pulses/s^2]",
                   std::to_string(axis.maxPulseAccel)) +
         "  --modes M            the stream modes HELLO announces: ticks, knots or both (default\n"
         "                       both; a CONFIG of another mode is answered NAK WrongMode)\n"
         "  --simulate SCENARIO  after each run, drive the simulated SCARA of SCENARIO (MuJoCo)\n"
         "                       with the encoder counts the pulses reached, and log how it\n"
         "                       tracked them\n"
         "  --quiet              no log lines\n";
}

EmulatorCommand parseEmulatorCommand(const std::vector<std::string>& arguments) {
  EmulatorCommand command;
  command.hardware = emulatedHardware();
  FaultSettings& faults = command.options.faults;
  const std::string probability = "must be a probability from 0 to 1";
  using Setter = std::function<void(const std::string& option, const std::string& value)>;
  const std::map<std::string, Setter> valued = {
      {"--listen", [&](auto&, auto& v) { command.listen = v; }},
      {"--simulate", [&](auto&, auto& v) { command.simulate = v; }},
      {"--drop", [&](auto& o, auto& v) { faults.drop = number(o, v, 0, 1, probability); }},
      {"--corrupt", [&](auto& o, auto& v) { faults.corrupt = number(o, v, 0, 1, probability); }},
      {"--delay",
       [&](auto& o, auto& v) { faults.delayMs = static_cast<int>(integer(o, v, 0, 10000)); }},
      {"--disconnect-after",
       [&](auto& o, auto& v) { faults.disconnectAfter = integer(o, v, 1, 1000000000); }},
      {"--disconnect-every",
       [&](auto& o, auto& v) { faults.disconnectEveryMs = 1000 * integer(o, v, 1, 1000000); }},
      {"--stall",
       [&](auto& o, auto& v) { faults.stallMs = static_cast<int>(integer(o, v, 0, 600000)); }},
      {"--stall-after",
       [&](auto& o, auto& v) { faults.stallAfter = integer(o, v, 1, 1000000000); }},
      {"--seed",
       [&](auto& o, auto& v) {
         std::uint64_t seed = 0;
         const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), seed);
         if (ec != std::errc() || end != v.data() + v.size())
           throw Error(o + " " + printable(v) + ": must be an integer from 0 to 2^64 - 1");
         faults.seed = seed;
       }},
      {"--period-us",
       [&](auto& o, auto& v) {
         command.hardware.timerPeriodUs =
             static_cast<std::uint32_t>(integer(o, v, 100, kMaxTimerPeriodUs));
       }},
      {"--buffer",
       [&](auto& o, auto& v) {
         command.hardware.bufferCapacity = static_cast<std::uint32_t>(integer(o, v, 16, 1000000));
       }},
      {"--pulses-per-rad",
       [&](auto& o, auto& v) {
         const double ppr = number(o, v, kMinPulsesPerRad, kMaxPulsesPerRad,
                                   "must be a number from 1 to 1e9 (what a HELLO may announce)");
         for (AxisInfo& axis : command.hardware.axes) axis.pulsesPerRad = ppr;
       }},
      {"--max-rate",
       [&](auto& o, auto& v) {
         const auto rate = static_cast<std::uint32_t>(integer(o, v, 1, 4000000000LL));
         for (AxisInfo& axis : command.hardware.axes) axis.maxPulseRate = rate;
       }},
      {"--modes",
       [&](auto& o, auto& v) {
         const std::map<std::string, std::uint8_t> modes = {
             {"ticks", kModeTicks}, {"knots", kModeKnots}, {"both", kModesAll}};
         const auto found = modes.find(v);
         if (found == modes.end())
           throw Error(o + " " + printable(v) + ": must be ticks, knots or both");
         command.hardware.modes = found->second;
       }},
      {"--max-accel",
       [&](auto& o, auto& v) {
         const auto accel = static_cast<std::uint32_t>(integer(o, v, 1, 4000000000LL));
         for (AxisInfo& axis : command.hardware.axes) axis.maxPulseAccel = accel;
       }},
  };
  std::set<std::string> given;  // the options seen: each may come once
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    std::string option = arguments[i], value;
    bool inlineValue = false;
    if (const std::size_t eq = option.find('='); option.rfind("--", 0) == 0 && eq != option.npos) {
      value = option.substr(eq + 1);
      option = option.substr(0, eq);
      inlineValue = true;
    }
    const bool known =
        option == "--fast" || option == "--pty" || option == "--quiet" || valued.count(option) != 0;
    if (known && !given.insert(option).second)
      throw Error(option + " is given twice: give it once");
    if (option == "--help" || option == "-h") {
      command.help = true;
    } else if (option == "--fast" || option == "--pty" || option == "--quiet") {
      if (inlineValue) throw Error(option + " takes no value");
      (option == "--fast"  ? command.options.fast
       : option == "--pty" ? command.pty
                           : command.quiet) = true;
    } else if (const auto setter = valued.find(option); setter != valued.end()) {
      if (!inlineValue) {
        if (i + 1 >= arguments.size()) throw Error(option + " needs a value");
        value = arguments[++i];
      }
      setter->second(option, value);
    } else {
      throw Error("unknown " + std::string(option.rfind("-", 0) == 0 ? "option " : "argument ") +
                  printable(option) + " (see --help)");
    }
  }
  if (command.pty && given.count("--listen"))
    throw Error("--listen and --pty exclude each other: a controller has one link");
  return command;
}

}  // namespace trajlab
