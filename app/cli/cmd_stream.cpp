// trajlab-cli stream: stream a scenario's plan (or a saved tick stream) to a pulse controller over
// TCP or a serial port, or to a local emulator it starts itself, and check that the controller's
// encoders end exactly where the plan does.

#include <signal.h>
#include <unistd.h>

#include <QCoreApplication>
#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cli/command.h"
#include "host/host_loop.h"
#include "host/stream_job.h"
#include "io/tick_file.h"
#include "plan/method_info.h"
#include "scenario/scenario.h"
#include "transport/local_emulator.h"
#include "transport/stream_driver.h"

namespace trajlab::cli {

namespace {

using json = nlohmann::ordered_json;

constexpr int kSafeStop = 3;  // exit status after a safe stop, a fault or a count mismatch

// SIGINT while streaming: the first asks for STOP, the next for ESTOP, a third ends the session at
// once (runSession).
std::atomic<int> gStopRequests{0};
void onInterrupt(int) {
  gStopRequests.fetch_add(1);
}

// SIGINT handled as a stop request while it lives; the previous handler restored after.
class InterruptAsStop {
 public:
  InterruptAsStop() {
    gStopRequests = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &previous_);
  }
  ~InterruptAsStop() { ::sigaction(SIGINT, &previous_, nullptr); }

 private:
  struct sigaction previous_ {};
};

std::string modeName(StreamMode mode) {
  return mode == StreamMode::Ticks ? "ticks" : "knots";
}

json reportJson(const StreamReport& report, const std::string& link) {
  json faults = json::array();
  for (const std::string& fault : report.faults) faults.push_back(fault);
  json out = {{"ok", report.ok},
              {"mode", modeName(report.mode)},
              {"link", link},
              {"expected_pulses", {report.expectedPulses[0], report.expectedPulses[1]}},
              {"controller_pulses", {report.controllerPulses[0], report.controllerPulses[1]}},
              {"frames_sent", report.framesSent},
              {"bytes_sent", report.bytesSent},
              {"resends", report.resends},
              {"naks", report.naks},
              {"underruns", report.underruns},
              {"faults", faults},
              {"duration_s", report.durationS}};
  if (!report.ok) out["error"] = report.error;
  return out;
}

std::string pair(const std::array<std::int64_t, kAxes>& v) {
  return "[" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + "]";
}

// The live line on a terminal: "ticks 1234/3172 · buffer 2048/4096 · pulses [a, b] · resends 0".
void printProgress(std::ostream& err, const StreamProgress& p) {
  err << "\r  executed " << p.executedTicks << "/" << p.ticks << " ticks · sent " << p.entriesSent
      << "/" << p.entries << " · buffer " << p.bufferFill << "/" << p.bufferCapacity
      << " · pulses [" << p.pulses[0] << ", " << p.pulses[1] << "] · resends " << p.resends << "   "
      << std::flush;
}

HostOptions hostOptions(const Args& args) {
  HostOptions options;
  if (args.has("--lookahead")) {
    const std::string text = args.value("--lookahead");
    char* end = nullptr;
    options.lookaheadS = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(options.lookaheadS >= 0.001) ||
        !(options.lookaheadS <= 600))
      throw UsageError("--lookahead " + printable(text) + ": must be from 0.001 to 600 [s]");
  }
  options.ackTimeoutMs = args.intValue("--ack-timeout", options.ackTimeoutMs, 10, 60000);
  options.deadlineFloorMs =
      args.intValue("--deadline-floor", options.deadlineFloorMs, 100, 3600000);
  return options;
}

int runStream(const Args& args, std::ostream& out, std::ostream& err) {
  // What to stream, and where to.
  const bool replay = args.has("--replay");
  if (replay && !args.positional.empty())
    throw UsageError("--replay FILE streams a saved tick stream: give no SCENARIO");
  if (replay && (args.has("--mode") || args.has("--method") || args.has("--knot-space") ||
                 !args.sets.empty()))
    throw UsageError(
        "--replay sends the file's ticks as they are: no --mode, --method, "
        "--knot-space or --set");
  if (args.has("--to") == args.has("--emulate"))
    throw UsageError("give --to tcp://HOST:PORT | serial:DEVICE[@BAUD], or --emulate");
  if (!args.rest.empty() && !args.has("--emulate"))
    throw UsageError("options after -- are the emulator's: they need --emulate");
  const std::optional<Scenario> scenario =
      replay ? std::nullopt : std::optional<Scenario>(scenarioArgument(args));
  const std::optional<TickStream> saved =
      replay ? std::optional<TickStream>(loadTickStream(args.value("--replay"))) : std::nullopt;
  StreamSettings settings;
  const std::string mode = args.value("--mode", "ticks");
  if (mode != "ticks" && mode != "knots")
    throw UsageError("--mode " + printable(mode) + ": must be ticks or knots");
  settings.mode = mode == "ticks" ? StreamMode::Ticks : StreamMode::Knots;
  const std::string space = args.value("--knot-space", "joint");
  if (space != "joint" && space != "cartesian")
    throw UsageError("--knot-space " + printable(space) + ": must be joint or cartesian");
  if (args.has("--knot-space") && settings.mode != StreamMode::Knots)
    throw UsageError("--knot-space is for --mode knots");
  settings.space = space == "joint" ? KnotSpace::Joint : KnotSpace::Cartesian;
  if (args.has("--method")) settings.method = methodFromId(args.value("--method"));
  settings.linkTimeoutMs =
      static_cast<std::uint32_t>(args.intValue("--link-timeout", 500, 20, 60000));
  HostOptions options = hostOptions(args);

  // The link: a serial port needs an application object for Qt's notifiers.
  std::unique_ptr<QCoreApplication> application;
  if (!QCoreApplication::instance()) {
    static int argc = 1;
    static char name[] = "trajlab-cli";
    static char* argv[] = {name, nullptr};
    application = std::make_unique<QCoreApplication>(argc, argv);
  }
  std::unique_ptr<LocalEmulator> emulator;
  if (args.has("--emulate")) emulator = std::make_unique<LocalEmulator>(args.rest);
  const std::string address = emulator ? emulator->address() : args.value("--to");
  auto driver = std::make_unique<StreamDriver>(address, options,
                                               args.intValue("--connect-timeout", 3000, 1, 60000));

  // The job, checked before the first frame (a mode the controller runs first); the ticks saved
  // when asked.
  driver->requireMode(replay ? StreamMode::Ticks : settings.mode);
  const StreamJob job =
      replay
          ? replayJob(*saved, driver->hello(), settings.linkTimeoutMs)
          : onScenario(args, [&] { return makeStreamJob(*scenario, settings, driver->hello()); });
  if (args.has("--export-ticks")) saveTickStream(job.ticks, args.value("--export-ticks"));

  // The stream, with a live line on a terminal and Ctrl+C as STOP (twice: ESTOP; a third time:
  // the end, with the report).
  const bool live = !args.has("--json") && ::isatty(STDERR_FILENO);
  StreamReport report;
  {
    InterruptAsStop interrupts;
    report = driver->stream(job,
                            live ? std::function<void(const StreamProgress&)>(
                                       [&](const StreamProgress& p) { printProgress(err, p); })
                                 : std::function<void(const StreamProgress&)>(),
                            &gStopRequests);
    if (live) err << "\n";
  }
  driver.reset();  // the link closed
  if (emulator) {
    emulator->stop();
    std::istringstream lines(emulator->output());
    for (std::string line; std::getline(lines, line);)
      if (args.has("--emulator-log") || line.rfind("totals", 0) == 0)
        err << "emulator: " << line << "\n";
  }

  // The report.
  if (args.has("--json")) {
    out << reportJson(report, address).dump(2) << "\n";
  } else {
    out << "streamed " << (replay ? args.value("--replay") : args.positional[0]) << " to "
        << address << " (" << (job.config.mode == StreamMode::Ticks ? "tick" : "knot")
        << " mode): " << (report.ok ? "ok" : "FAILED") << "\n"
        << "  expected pulses " << pair(report.expectedPulses) << ", controller "
        << pair(report.controllerPulses) << "\n"
        << "  " << job.ticks.pulses.size() << " ticks of " << job.ticks.timerPeriodUs << " us in "
        << fmt(report.durationS) << " s; " << report.framesSent << " frames, " << report.bytesSent
        << " bytes, " << report.resends << " resends, " << report.naks << " NAKs\n";
    if (!report.ok) out << "  " << report.error << "\n";
  }
  return report.ok ? kOk : kSafeStop;
}

}  // namespace

Command streamCommand() {
  return {
      "stream",
      "stream a plan to the pulse controller (or its emulator) and check the final counts",
      "usage: trajlab-cli stream SCENARIO (--to ADDRESS | --emulate) [--mode ticks|knots]\n"
      "                          [--knot-space joint|cartesian] [--method ID] [--json]\n"
      "                          [--export-ticks FILE] [--lookahead S] [--ack-timeout MS]\n"
      "                          [--link-timeout MS] [--connect-timeout MS] [--deadline-floor MS]\n"
      "                          [--emulator-log]\n"
      "                          [--set key.path=value]... [-- EMULATOR OPTIONS]\n"
      "       trajlab-cli stream --replay FILE (--to ADDRESS | --emulate) [...]\n\n"
      "Streams SCENARIO planned with its own method (or ID) to a controller that speaks\n"
      "resources/protocol/trajlab-controller-protocol.md. ADDRESS: tcp://HOST:PORT or\n"
      "serial:DEVICE[@BAUD][,PARITY][,FLOW] (BAUD 500000 unless given; a pty's /dev/pts/N\n"
      "works). --emulate starts\n"
      "trajlab-ctl-sim on a free loopback port, with the options after -- (its --help lists\n"
      "them), and prints its totals.\n"
      "Tick mode sends pulses per timer period; knot mode sends the knots and the controller\n"
      "plans with TrajLab's planner (--knot-space cartesian: it solves the IK too). The plan is\n"
      "sampled at the controller's timer period and checked against its axis limits before the\n"
      "first frame: what `validate` refuses or the axes cannot follow is never sent.\n"
      "--export-ticks FILE saves the ticks the controller executes; --replay FILE sends such a\n"
      "file again. --lookahead S is kept buffered ahead (default 0.5 s) and buffered before "
      "START.\n"
      "Ctrl+C stops the axes (STOP); a second Ctrl+C is an emergency stop (ESTOP); a third\n"
      "ends the stream at once with its report (exit 3), whatever the controller does.\n"
      "Each phase of the session (configuring, filling the buffer, running, stopping, the\n"
      "final STATUS) has a deadline derived from the controller's HELLO and the run, at least\n"
      "--deadline-floor MS (default 5000): a controller that answers but does not progress\n"
      "ends the stream with the phase named (exit 3).\n"
      "--json prints {ok, mode, link, expected_pulses, controller_pulses, frames_sent,\n"
      "bytes_sent, resends, naks, underruns, faults, duration_s[, error]}.\n"
      "Exit status: 0 when the controller ends at rest with exactly the expected pulse counts;\n"
      "3 after a safe stop (the fault named), a lost link, a phase past its deadline, a third\n"
      "Ctrl+C or other counts; 1 when nothing was streamed (bad input, a plan the axes cannot\n"
      "follow, no controller, a HELLO refused); 2 usage error.\n",
      {{"--to", "--mode", "--knot-space", "--method", "--export-ticks", "--replay", "--lookahead",
        "--ack-timeout", "--link-timeout", "--connect-timeout", "--deadline-floor"},
       {"--emulate", "--json", "--emulator-log"},
       true},
      runStream};
}

}  // namespace trajlab::cli
