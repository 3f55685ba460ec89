#pragma once
// A program of this build run to its end in a child process, for what only a real process shows
// (its signals, a file size limit): how it ended and what it printed. The child starts with every
// signal at its default action, whatever the test's own process does with them.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <vector>

#include "support/built_program.h"

namespace trajlab {

struct ProgramRun {
  int status = 0;   // as waitpid gives it
  std::string out;  // standard output
  std::string err;  // standard error
  // The exit status, or -1 when a signal ended the program.
  int code() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
  // The last line of standard error (without its newline): the program's own message, after
  // anything a library printed first.
  std::string lastErrorLine() const {
    std::string text = err;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text.substr(text.find_last_of('\n') + 1);
  }
};

// How the child's process is set up before the program starts.
struct ProgramSetup {
  long long fileSizeBytes = -1;  // RLIMIT_FSIZE (ulimit -f) [bytes]; -1: none set
  std::string outputFile;        // standard output into this file (made or emptied), not read
};

// Runs the built program `name` with `arguments` (standard input empty) and waits for its end.
inline ProgramRun runProgram(const std::string& name, const std::vector<std::string>& arguments,
                             const ProgramSetup& setup = {}) {
  const std::string program = builtProgram(name);
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0) return {-1, "", "no pipe"};
  const pid_t pid = ::fork();
  if (pid == 0) {
    // The child: its outputs into the pipes, the limits, the default signal actions, the program.
    const int output = setup.outputFile.empty()
                           ? out[1]
                           : ::open(setup.outputFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(output, STDOUT_FILENO);
    ::dup2(err[1], STDERR_FILENO);
    const int none = ::open("/dev/null", O_RDONLY);
    ::dup2(none, STDIN_FILENO);
    if (setup.fileSizeBytes >= 0) {
      const rlimit size{static_cast<rlim_t>(setup.fileSizeBytes),
                        static_cast<rlim_t>(setup.fileSizeBytes)};
      ::setrlimit(RLIMIT_FSIZE, &size);
    }
    for (int signal = 1; signal < NSIG; ++signal) ::signal(signal, SIG_DFL);
    sigset_t all;
    sigemptyset(&all);
    ::sigprocmask(SIG_SETMASK, &all, nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  // Both outputs read as they come (either could fill its pipe), to their ends.
  ProgramRun run;
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  std::string* texts[2] = {&run.out, &run.err};
  for (int open = 2; open > 0;) {
    if (::poll(fds, 2, -1) < 0) continue;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        texts[i]->append(buffer, static_cast<size_t>(n));
      } else {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
  ::waitpid(pid, &run.status, 0);
  return run;
}

}  // namespace trajlab
