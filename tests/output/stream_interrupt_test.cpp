// A signal that ends trajlab-cli during plan --stream: the temporary file is removed and the
// program ends by the signal (SIGINT and SIGTERM used to leave a temporary of up to gigabytes
// behind; SIGQUIT, SIGUSR1, SIGPIPE and the other ending signals still did). The program runs in a
// child process; the test waits for its temporary to appear, then sends the signal.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

#include "common/resource_dir.h"
#include "support/built_program.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

const std::string kPaper = paperExampleFile();

// Starts trajlab-cli streaming about 3 million samples into `file`, every signal at its default
// action, no core dump (SIGQUIT's and others' default dumps core).
pid_t startLongStream(const std::string& file) {
  const std::string cli = builtProgram("trajlab-cli");
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlimit noCore{0, 0};
    ::setrlimit(RLIMIT_CORE, &noCore);
    for (int signal = 1; signal < NSIG; ++signal) ::signal(signal, SIG_DFL);
    ::execl(cli.c_str(), cli.c_str(), "plan", kPaper.c_str(), "--stream", "--out", file.c_str(),
            "--set", "timing.speed=0.0002", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Whether the child is still running.
bool running(pid_t pid) {
  int status = 0;
  return ::waitpid(pid, &status, WNOHANG) == 0;
}

void expectSignalRemovesTemporary(int signal) {
  SCOPED_TRACE(strsignal(signal));
  const TestFolder folder;
  const std::string file = folder.file("long.csv");
  const pid_t pid = startLongStream(file);
  ASSERT_GT(pid, 0);
  // Wait (no time limit of the test's own: ctest's applies) until the temporary holds rows.
  bool writing = false;
  while (!writing && running(pid)) {
    for (const std::string& name : folder.names())
      writing = writing || (name.rfind(".long.csv.tmp-", 0) == 0 &&
                            std::filesystem::file_size(folder.file(name)) > 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(writing) << "the stream ended before it could be interrupted";
  ASSERT_EQ(::kill(pid, signal), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status)) << "status " << status;
  if (WIFSIGNALED(status)) {
    EXPECT_EQ(WTERMSIG(status), signal);
  }
  EXPECT_TRUE(folder.names().empty());  // neither the temporary nor the file
}

TEST(StreamInterrupt, StreamRemovesTemporaryOnSigint) {
  expectSignalRemovesTemporary(SIGINT);
}

TEST(StreamInterrupt, StreamRemovesTemporaryOnSigterm) {
  expectSignalRemovesTemporary(SIGTERM);
}

TEST(StreamInterrupt, SigquitRemovesTheTemporary) {
  expectSignalRemovesTemporary(SIGQUIT);
}

TEST(StreamInterrupt, Sigusr1RemovesTheTemporary) {
  expectSignalRemovesTemporary(SIGUSR1);
}

TEST(StreamInterrupt, SigpipeRemovesTheTemporary) {
  expectSignalRemovesTemporary(SIGPIPE);
}

// AddressSanitizer handles SIGSEGV, SIGBUS and SIGFPE itself (its report, exit 1), and
// guardFileWrites keeps a handler it finds: under the sanitizers those are not asked.
#ifdef __SANITIZE_ADDRESS__
constexpr bool kSanitizerHandlesFaults = true;
#else
constexpr bool kSanitizerHandlesFaults = false;
#endif

// Every signal whose default action ends the program and that can be caught (signal(7)), SIGXFSZ
// apart (ignored: a file size limit is reported as an error, tests/output/writers_test.cpp).
TEST(StreamInterrupt, EveryEndingSignalRemovesTheTemporary) {
  std::vector<int> signals{SIGHUP,  SIGILL,    SIGTRAP, SIGABRT, SIGUSR2, SIGALRM, SIGSTKFLT,
                           SIGXCPU, SIGVTALRM, SIGPROF, SIGIO,   SIGPWR,  SIGSYS};
  if (!kSanitizerHandlesFaults) signals.insert(signals.end(), {SIGBUS, SIGFPE, SIGSEGV});
  for (int signal = SIGRTMIN; signal <= SIGRTMAX; ++signal) signals.push_back(signal);
  for (int signal : signals) expectSignalRemovesTemporary(signal);
}

}  // namespace
}  // namespace trajlab
