#pragma once
// The command line of trajlab-ctl-sim (also what `trajlab-cli stream --emulate` passes after
// `--`): where to listen, the emulated hardware, the clock and the faults to inject. Parsing is
// strict: an unknown option, a missing or malformed value, or a value beyond its range is an
// Error naming the option, the value and the rule.

#include <string>
#include <vector>

#include "emulator/controller_loop.h"
#include "link/messages.h"

namespace trajlab {

struct EmulatorCommand {
  std::string listen = "tcp://127.0.0.1:0";  // a TCP address to listen on …
  bool pty = false;                          // … or a pseudo-terminal instead
  Hello hardware;                            // the emulated hardware (emulatedHardware())
  EmulatorOptions options;                   // clock and faults
  std::string simulate;                      // a scenario whose arm the pulses drive ("": none)
  bool quiet = false;                        // no log lines, only the address and the totals
  bool help = false;                         // --help: print the usage and exit
};

// The usage text --help prints.
std::string emulatorUsage();

// Parses the arguments after the program name. Throws Error "--drop 1.5: must be a probability
// from 0 to 1", "unknown option --dorp (see --help)".
EmulatorCommand parseEmulatorCommand(const std::vector<std::string>& arguments);

}  // namespace trajlab
