#include "board_sim/avr_sim_command.h"

#include <cmath>
#include <cstdlib>

#include "common/error.h"

namespace trajlab {

namespace {

constexpr double kMaxEstopAtS = 86400;

double seconds(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value) || value < 0 || value > kMaxEstopAtS)
    throw Error(option + " " + text + ": must be a number of seconds from 0 to 86400");
  return value;
}

}  // namespace

std::string avrSimUsage() {
  return "usage: trajlab-avr-sim [--firmware FILE.elf] --pty [--report FILE.json]\n"
         "                       [--estop-at SECONDS] [--vcd FILE]\n"
         "TrajLab's Mega 2560 + RAMPS firmware on simavr's ATmega2560 at 16 MHz, paced to\n"
         "wall-clock time, its USART0 on a pseudo-terminal. The first line on standard output is\n"
         "the address to stream to: serial:/dev/pts/N@500000. It ends when the host closes the\n"
         "port (once the board is at rest) or on SIGTERM/SIGINT, and then writes the report.\n"
         "  --firmware FILE.elf  the firmware (default: firmware/trajlab-mega2560.elf beside\n"
         "                       this program)\n"
         "  --pty                serve the board's serial port on a pseudo-terminal\n"
         "  --report FILE.json   write the report there (pulses counted on the pins, periods,\n"
         "                       late steps, step widths, DIR setup, ISR load, …)\n"
         "  --estop-at SECONDS   open the E-stop input (PE5 high) this long after the first\n"
         "                       step (the input is closed, low, from reset until then)\n"
         "  --vcd FILE           write the pins, the running ISR and the serial bytes as a VCD\n"
         "  --help               this text\n";
}

AvrSimCommand parseAvrSimCommand(const std::vector<std::string>& arguments) {
  AvrSimCommand command;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& option = arguments[i];
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= arguments.size()) throw Error(option + ": needs a value (see --help)");
      return arguments[++i];
    };
    const auto file = [&]() -> std::string {
      const std::string& name = value();
      if (name.empty()) throw Error(option + " \"\": must name a file");
      return name;
    };
    if (option == "--firmware") {
      command.board.firmware = file();
    } else if (option == "--report") {
      command.report = file();
    } else if (option == "--vcd") {
      command.board.vcdFile = file();
    } else if (option == "--estop-at") {
      command.board.estopAtS = seconds(option, value());
    } else if (option == "--pty") {
      command.pty = true;
    } else if (option == "--help" || option == "-h") {
      command.help = true;
    } else {
      throw Error("unknown option " + option + " (see --help)");
    }
  }
  if (!command.help && !command.pty)
    throw Error("give --pty: the board's serial port is served on a pseudo-terminal");
  return command;
}

std::string defaultFirmware(const std::string& programDir) {
  return programDir + "/firmware/trajlab-mega2560.elf";
}

}  // namespace trajlab
