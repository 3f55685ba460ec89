// trajlab-avr-sim: TrajLab's Mega 2560 firmware on simavr, its serial port on a pseudo-terminal,
// its pins audited; the report written when the host closes the port or on SIGTERM/SIGINT.

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "board_sim/avr_sim_command.h"
#include "board_sim/board_sim.h"
#include "common/error.h"
#include "common/file_io.h"
#include "common/last_resort.h"

namespace {

std::atomic<bool> gStop{false};
void onSignal(int) {
  gStop = true;
}

// The folder of the running program.
std::string programDir() {
  std::error_code failed;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", failed);
  return failed ? std::string(".") : self.parent_path().string();
}

int run(trajlab::AvrSimCommand command) {
  using namespace trajlab;
  if (command.board.firmware.empty()) command.board.firmware = defaultFirmware(programDir());
  // simavr prints to standard output (its UART's baud, its core's messages): those go to
  // standard error, and the address is the first line on the real standard output.
  std::fflush(stdout);
  const int out = ::dup(STDOUT_FILENO);
  ::dup2(STDERR_FILENO, STDOUT_FILENO);
  FILE* address = ::fdopen(out, "w");
  BoardSim sim(command.board);
  sim.setLog([](const std::string& line) { std::cerr << line << std::endl; });
  // The signals first: a parent may send SIGTERM as soon as it has read the address.
  struct sigaction action {};
  action.sa_handler = onSignal;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  ::signal(SIGPIPE, SIG_IGN);
  std::fprintf(address, "%s\n", sim.address().c_str());
  std::fflush(address);

  const std::string ended = sim.run(gStop);
  std::cerr << "trajlab-avr-sim: " << ended << "\n";
  if (!command.report.empty()) writeFileAtomically(command.report, sim.reportJson(ended));
  std::fclose(address);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return trajlab::runWithLastResort("trajlab-avr-sim", std::cerr, [&] {
    trajlab::AvrSimCommand command;
    try {
      command = trajlab::parseAvrSimCommand({argv + 1, argv + argc});
    } catch (const trajlab::Error& e) {
      std::cerr << "trajlab-avr-sim: " << e.what() << "\n";
      return 2;
    }
    if (command.help) {
      std::cout << trajlab::avrSimUsage();
      return 0;
    }
    try {
      return run(command);
    } catch (const trajlab::Error& e) {
      std::cerr << "trajlab-avr-sim: " << e.what() << "\n";
      return 1;
    }
  });
}
