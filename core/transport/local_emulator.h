#pragma once
// A controller emulator (trajlab-ctl-sim) run as a local process for the host to connect to: it
// is started with `--listen tcp://127.0.0.1:0`, its first stdout line gives its address, and it is
// stopped with the object. Blocking calls only (QProcess, no event loop or QCoreApplication).
//
// What the program must do: print "listening on tcp://HOST:PORT\n" first on stdout and flush it
// once it really listens; exit when its stdin closes (or on SIGTERM). It runs in a process group
// of its own, so that a terminal's Ctrl+C reaches the host only (stream: STOP). Its stdout and stderr go to
// files (not pipes), so a long log never blocks it however rarely `output` is called.

#include <memory>
#include <string>
#include <vector>

namespace trajlab {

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
  LocalEmulator(const LocalEmulator&) = delete;
  LocalEmulator& operator=(const LocalEmulator&) = delete;
  // Stops it (`stop`).
  ~LocalEmulator();

  // Its address as it printed it: "tcp://127.0.0.1:40123".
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

  // The program: $TRAJLAB_CTL_SIM when set and not empty, else trajlab-ctl-sim in the directory of
  // the running executable (/proc/self/exe).
  static std::string programPath();

  // The running process and its output files (local_emulator.cpp).
  struct Process;

 private:
  std::string program_;
  std::unique_ptr<Process> process_;
  std::string address_;
  std::size_t firstLineSize_ = 0;  // bytes of the first stdout line with its newline
};

}  // namespace trajlab
