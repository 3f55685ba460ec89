// Fuzz target `tick_file`: the bytes as a tick stream file (`stream --export-ticks`), read as
// `stream --replay` reads it (parseTickStream: loadTickStream once the file is read), then made
// into the replay job for the emulated controller's HELLO (replayJob). TrajLab reads no other file
// back: trajectories and simulations are only written. Bad input must end in trajlab::Error.

#include "emulator/controller.h"
#include "host/stream_job.h"
#include "io/tick_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trajlab;
  try {
    const TickStream ticks =
        parseTickStream(std::string(reinterpret_cast<const char*>(data), size), "fuzz.ticks");
    replayJob(ticks, emulatedHardware(), 500);
  } catch (const Error&) {
  }
  return 0;
}
