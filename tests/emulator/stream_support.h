#pragma once
// A whole stream for tests: the emulated controller served on one end of an in-memory link (its
// own thread, the real loop), the host session on the other (the real loop).

#include <atomic>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "emulator/controller.h"
#include "emulator/controller_loop.h"
#include "host/host_loop.h"
#include "host/stream_job.h"
#include "support/memory_link.h"

namespace trajlab {

struct StreamRun {
  StreamJob job;                 // what was streamed
  StreamReport report;           // the host's report
  Status controllerStatus;       // the controller's state at the end
  ControllerTotals totals;       // what the controller counted
  std::vector<std::string> log;  // the controller's log
  long injected = 0;             // frames the fault injector dropped or corrupted
};

// `onProgress` and `stopRequests` as runSession takes them.
inline StreamRun streamToEmulator(const Scenario& scenario, const StreamSettings& settings,
                                  const EmulatorOptions& options, HostOptions host = {},
                                  const Hello& hardware = emulatedHardware(),
                                  const std::function<void(const StreamProgress&)>& onProgress = {},
                                  const std::atomic<int>* stopRequests = nullptr) {
  StreamRun run;
  auto [hostEnd, controllerEnd] = MemoryLink::pair();
  ControllerEmulator controller(hardware,
                                [&run](const std::string& line) { run.log.push_back(line); });
  FaultInjector faults(options.faults);
  std::atomic<bool> stop{false};
  std::thread server([&] { serveHost(*controllerEnd, controller, faults, options, stop); });
  try {
    FrameLink link(*hostEnd);
    const Hello hello = requestHello(link);
    run.job = makeStreamJob(scenario, settings, hello);
    HostSession session(run.job, hello, host, hostClockMs());
    run.report = runSession(link, session, onProgress, stopRequests);
  } catch (...) {
    stop = true;
    hostEnd->close();
    server.join();
    throw;
  }
  hostEnd->close();
  stop = true;
  server.join();
  run.controllerStatus = controller.status();
  run.totals = controller.totals();
  run.injected = faults.drops() + faults.corruptions();
  return run;
}

}  // namespace trajlab
