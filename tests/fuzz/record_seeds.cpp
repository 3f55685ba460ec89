// record_seeds OUT: writes the seeds the fuzz targets start from that are not files of resources/
// (./trajlab.sh fuzz copies those itself) into OUT/TARGET/ (tests/fuzz/seeds is OUT):
// - host_link/, emulator_link/: real sessions of the link targets' run (link_job.h: ticks, joint
//   knots, Cartesian knots, and a STOP half-way), HostSession and ControllerEmulator exchanging
//   frames on a 1 ms clock, each side's input recorded as a link script (link_script.h);
// - tick_file/: the tick stream of the tick session, as `stream --export-ticks` saves it;
// - scenario/, mjcf/: the paper example as TrajLab saves it (every key, robot.dynamics and servo
//   included).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "emulator/controller.h"
#include "fuzz/link_job.h"
#include "fuzz/link_script.h"
#include "host/host_session.h"
#include "io/tick_file.h"
#include "scenario/scenario_file.h"

namespace {

using namespace trajlab;

// One side's input as a script: each frame after the wait since the one before.
struct Recording {
  std::vector<std::uint8_t> script;
  long lastMs = 0;
  void add(const Frame& frame, long nowMs) {
    fuzz::appendWaitStep(script, nowMs - lastMs);
    fuzz::appendFrameStep(script, frame);
    lastMs = nowMs;
  }
};

void write(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  std::cout << file.string() << ": " << bytes.size() << " bytes\n";
}

// A session of the link targets' run `flags` (host_link's first byte), to its end; with
// `stopAtMs` the host asks for a STOP then [ms]. Writes both sides' scripts as NAME.
void recordSession(const std::filesystem::path& out, const std::string& name, std::uint8_t flags,
                   std::optional<long> stopAtMs = std::nullopt) {
  const Hello hello = emulatedHardware();
  const StreamSettings settings = fuzz::linkSettings(flags);
  ControllerEmulator controller(hello);
  const StreamJob job = makeStreamJob(fuzz::linkScenario(), settings, hello);
  HostSession host(job, hello, HostOptions{}, 0);
  Recording toHost, toController;
  toHost.script.push_back(flags);
  toHost.lastMs = 0;
  controller.linkUp();
  for (long nowMs = 0; !host.finished() && nowMs < 600'000; ++nowMs) {
    if (nowMs == stopAtMs) host.requestStop();
    for (const Frame& frame : host.poll(nowMs)) {
      toController.add(frame, nowMs);
      controller.receive(frame);
    }
    if (controller.moving()) controller.timerInterrupt();
    if (nowMs % 100 == 99) controller.statusTimer();
    for (const Frame& frame : controller.takeOutput()) {
      toHost.add(frame, nowMs);
      host.receive(frame, nowMs);
    }
  }
  if (!host.report().ok && !stopAtMs)
    throw Error(name + ": the recorded session did not end ok: " + host.report().error);
  write(out / "host_link" / name, toHost.script);
  write(out / "emulator_link" / name, toController.script);
  if (!stopAtMs && settings.mode == StreamMode::Ticks) {
    const std::filesystem::path file = out / "tick_file" / (name + ".ticks");
    std::filesystem::create_directories(file.parent_path());
    saveTickStream(job.ticks, file);
    std::cout << file.string() << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: record_seeds OUT (tests/fuzz/seeds)\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  try {
    recordSession(out, "ticks", 0);
    recordSession(out, "knots-joint", 1);
    recordSession(out, "knots-cartesian", 3);
    recordSession(out, "ticks-stop", 0, 300);
    const std::string saved = scenarioToJson(paperExample());
    for (const char* target : {"scenario", "mjcf"})
      write(out / target / "paper-example-saved.json", {saved.begin(), saved.end()});
  } catch (const Error& e) {
    std::cerr << "record_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
