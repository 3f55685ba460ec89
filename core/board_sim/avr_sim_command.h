#pragma once
// The command line of trajlab-avr-sim. Strict: an unknown option, a missing or malformed value,
// or a value beyond its range is an Error naming the option, the value and the rule.

#include <string>
#include <vector>

#include "board_sim/board_sim.h"

namespace trajlab {

struct AvrSimCommand {
  BoardSimOptions board;  // firmware "": the default beside the program
  std::string report;     // the report's file ("": none)
  bool pty = false;       // --pty (the only way to reach the board; required)
  bool help = false;
};

// The usage text --help prints.
std::string avrSimUsage();

// Parses the arguments after the program name. Throws Error "--estop-at -1: must be a number of
// seconds from 0 to 86400", "unknown option --ptty (see --help)", "give --pty: the board's serial
// port is a pseudo-terminal".
AvrSimCommand parseAvrSimCommand(const std::vector<std::string>& arguments);

// The firmware a program in folder `programDir` runs by default: firmware/trajlab-mega2560.elf
// beside it.
std::string defaultFirmware(const std::string& programDir);

}  // namespace trajlab
