// trajlab-ctl-sim: the emulated dual-CPU pulse controller on a TCP port or a pseudo-terminal,
// serving one host at a time until SIGINT, SIGTERM or (when it is a pipe) its stdin closing.

#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <thread>

#include "common/error.h"
#include "common/last_resort.h"
#include "emulator/controller.h"
#include "emulator/emulator_options.h"
#include "link/message_names.h"
#include "pipeline/prepared_scenario.h"
#include "scenario/scenario_file.h"
#include "sim/executed_simulation.h"
#include "transport/link_listener.h"

namespace {

std::atomic<bool> gStop{false};
void onSignal(int) {
  gStop = true;
}

// The seconds since start, for log lines.
double elapsed() {
  static const auto start = std::chrono::steady_clock::now();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void say(const std::string& line) {
  std::printf("[%9.3f s] %s\n", elapsed(), line.c_str());
  std::fflush(stdout);
}

// Watches a piped stdin: its end is the parent's way to stop the emulator.
void watchStdin() {
  struct stat info {};
  if (::fstat(STDIN_FILENO, &info) != 0 || !S_ISFIFO(info.st_mode)) return;
  std::thread([] {
    char buffer[256];
    while (!gStop) {
      pollfd fd{STDIN_FILENO, POLLIN, 0};
      if (::poll(&fd, 1, 100) > 0 && ::read(STDIN_FILENO, buffer, sizeof buffer) <= 0) gStop = true;
    }
  }).detach();
}

// The simulated arm the pulses drive (--simulate): its scenario and model, loaded before the
// link opens so that a bad file is refused at once.
struct SimulatedArm {
  trajlab::Scenario scenario;
  trajlab::SimModel model;
};

// Runs the arm on what the pulse generators emitted in the last run and logs how it followed.
void driveArm(SimulatedArm& arm, const trajlab::TickStream& periods) {
  using namespace trajlab;
  if (periods.pulses.empty()) return;
  try {
    const PreparedScenario prepared = prepareForTicks(arm.scenario, periods);
    const SimulationResult result = simulateTicks(arm.model, prepared, periods);
    const TrackingStats& t = result.tracking;
    char line[400];
    std::snprintf(line, sizeof line,
                  "simulated arm: %zu periods; tracking error max %.4f, %.4f deg (rms %.4f, "
                  "%.4f deg); path error max %.4f cm; torque max %.3f, %.3f N m%s",
                  periods.pulses.size(), radToDeg(t.maxError[0]), radToDeg(t.maxError[1]),
                  radToDeg(t.rmsError[0]), radToDeg(t.rmsError[1]),
                  100 * result.tracked.cartesianError.max, t.maxTorque[0], t.maxTorque[1],
                  t.saturated ? "; a torque limit was reached" : "");
    say(line);
  } catch (const Error& e) {
    say(std::string("simulated arm: cannot run: ") + e.what());
  }
}

int serve(const trajlab::EmulatorCommand& command) {
  using namespace trajlab;
  std::optional<SimulatedArm> arm;
  if (!command.simulate.empty()) {
    Scenario scenario = loadScenario(command.simulate);
    arm.emplace(SimulatedArm{scenario, SimModel(scenario)});
  }
  // The link first: its address is the first line a parent reads.
  Listener listener = command.pty ? Listener::openPty() : Listener::listenTcp(command.listen);
  std::printf("%s %s\n", command.pty ? "pty" : "listening on", listener.address().c_str());
  std::fflush(stdout);
  struct sigaction action {};
  action.sa_handler = onSignal;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  ::signal(SIGPIPE, SIG_IGN);
  watchStdin();

  // One host at a time, each on the same controller (its counters carry over, as hardware's).
  ControllerEmulator controller(command.hardware,
                                command.quiet ? std::function<void(const std::string&)>()
                                              : std::function<void(const std::string&)>(say));
  controller.recordPeriods(arm.has_value());
  FaultInjector faults(command.options.faults);
  while (!gStop) {
    const std::unique_ptr<ByteLink> link = listener.accept(100);
    if (!link) continue;
    if (!command.quiet) say("host on " + link->name());
    serveHost(*link, controller, faults, command.options, gStop);
    link->close();
    if (arm) driveArm(*arm, controller.recordedPeriods());
  }

  // The totals.
  const ControllerTotals& t = controller.totals();
  const Status status = controller.status();
  std::printf(
      "totals: frames received %ld, rejected %ld, duplicates %ld, NAKs %ld; faults %ld (%s); "
      "ticks executed %ld; final pulses [%d, %d]; injected: dropped %ld, corrupted %ld\n",
      t.framesReceived, t.framesRejected, t.duplicates, t.naks, t.faults,
      faultText(t.faultBits).c_str(), t.ticksExecuted, status.pulses[0], status.pulses[1],
      faults.drops(), faults.corruptions());
  std::fflush(stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return trajlab::runWithLastResort("trajlab-ctl-sim", std::cerr, [&] {
    trajlab::EmulatorCommand command;
    try {
      command = trajlab::parseEmulatorCommand({argv + 1, argv + argc});
    } catch (const trajlab::Error& e) {
      std::cerr << "trajlab-ctl-sim: " << e.what() << "\n";
      return 2;
    }
    if (command.help) {
      std::cout << trajlab::emulatorUsage();
      return 0;
    }
    try {
      return serve(command);
    } catch (const trajlab::Error& e) {
      std::cerr << "trajlab-ctl-sim: " << e.what() << "\n";
      return 1;
    }
  });
}
