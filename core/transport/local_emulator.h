#pragma once
// A local controller run as a process for the host to connect to — the controller emulator
// (trajlab-ctl-sim, started with `--listen tcp://127.0.0.1:0`) or the simulated board
// (trajlab-avr-sim, started with `--pty`): its first stdout line gives its address, and it is
// stopped with the object. Blocking calls only (QProcess, no event loop or QCoreApplication).
//
// What the program must do: print its address line first on stdout ("listening on
// tcp://HOST:PORT\n", or "serial:/dev/pts/N@BAUD\n") and flush it once it really listens; exit
// when its stdin closes (or on SIGTERM). It runs in a process group
// of its own, so that a terminal's Ctrl+C reaches the host only (stream: STOP). Its stdout and
// stderr go to files (not pipes), so a long log never blocks it however rarely `output` is called.

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace trajlab {

// A program that can run as a local controller: what messages call it, how it is found and
// started, and the address line it prints first.
struct LocalProgram {
  std::string_view what;                   // "controller emulator", "simulated board"
  std::string_view program;                // the file name beside the executable
  std::string_view environment;            // the variable that chooses another path
  std::array<std::string_view, 2> listen;  // the arguments that make it print an address ("": none)
  std::string_view prefix;                 // what comes before the address on its line
  std::string_view expected;               // the line, as messages show it
  bool serial;                             // a serial address (else TCP)
};
// trajlab-ctl-sim: "listening on tcp://127.0.0.1:40123".
inline constexpr LocalProgram kEmulatorProgram{"controller emulator",
                                               "trajlab-ctl-sim",
                                               "TRAJLAB_CTL_SIM",
                                               {"--listen", "tcp://127.0.0.1:0"},
                                               "listening on ",
                                               "\"listening on tcp://HOST:PORT\"",
                                               false};
// trajlab-avr-sim (the firmware on a simulated Mega 2560): "serial:/dev/pts/3@500000".
inline constexpr LocalProgram kBoardSimProgram{"simulated board",
                                               "trajlab-avr-sim",
                                               "TRAJLAB_AVR_SIM",
                                               {"--pty"},
                                               "",
                                               "\"serial:/dev/pts/N@BAUD\"",
                                               true};

// The longest the emulator may take to print its address [ms].
inline constexpr int kEmulatorStartTimeoutMs = 10000;
// After its stdin closed, how long it may take to exit before SIGTERM [ms].
inline constexpr int kEmulatorStdinGraceMs = 1000;
// From stdin closed to SIGKILL [ms].
inline constexpr int kEmulatorStopTimeoutMs = 5000;

class LocalEmulator {
 public:
  // Starts `programPath()` with `arguments` followed by "--listen tcp://127.0.0.1:0" and waits up
  // to `startTimeoutMs` [ms] for its address. Throws Error (PROGRAM is the program's path):
  //  - "cannot start the controller emulator PROGRAM: execvp: No such file or directory (set
  //    TRAJLAB_CTL_SIM to the program's path)";
  //  - "controller emulator PROGRAM printed "hello" where "listening on tcp://HOST:PORT" belongs;
  //    its stderr: "…"";
  //  - "controller emulator PROGRAM exited with code 2 before it printed "listening on
  //    tcp://HOST:PORT"; its stderr: "…"" (or "crashed before …");
  //  - "controller emulator PROGRAM did not print "listening on tcp://HOST:PORT" within 10 s; its
  //    stderr: "…"" (the process is then stopped).
  // "its stderr is empty" when it printed nothing there.
  explicit LocalEmulator(const std::vector<std::string>& arguments = {},
                         int startTimeoutMs = kEmulatorStartTimeoutMs);
  // The same for another local program (kBoardSimProgram); messages name it ("cannot start the
  // simulated board PROGRAM: …", "… (set TRAJLAB_AVR_SIM to the program's path)").
  LocalEmulator(const LocalProgram& kind, const std::vector<std::string>& arguments,
                int startTimeoutMs = kEmulatorStartTimeoutMs);
  LocalEmulator(const LocalEmulator&) = delete;
  LocalEmulator& operator=(const LocalEmulator&) = delete;
  // Stops it (`stop`).
  ~LocalEmulator();

  // Its address as it printed it: "tcp://127.0.0.1:40123", "serial:/dev/pts/3@500000".
  const std::string& address() const { return address_; }

  // The program that runs.
  const std::string& program() const { return program_; }

  // Whether the process is still running.
  bool running() const;

  // Closes its stdin; if it has not exited after kEmulatorStdinGraceMs sends SIGTERM, and if it
  // has not exited kEmulatorStopTimeoutMs after stdin closed, SIGKILL. Stopping twice is harmless.
  void stop();

  // What it printed after its first line: the rest of its stdout, then its stderr (its log and
  // totals). Complete after `stop`; before, what it has printed so far.
  std::string output() const;

  // The program: $TRAJLAB_CTL_SIM (the kind's variable) when set and not empty, else
  // trajlab-ctl-sim (the kind's program) in the directory of the running executable
  // (/proc/self/exe).
  static std::string programPath(const LocalProgram& kind = kEmulatorProgram);

  // The running process and its output files (local_emulator.cpp).
  struct Process;

 private:
  std::string program_;
  std::unique_ptr<Process> process_;
  std::string address_;
  std::size_t firstLineSize_ = 0;  // bytes of the first stdout line with its newline
};

}  // namespace trajlab
