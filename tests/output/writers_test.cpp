// Every writer (core's AtomicFileWriter, which the CLI's and the window's files go through) against
// what its target and its process can be: a file size limit (ulimit -f) used to kill trajlab-cli
// with SIGXFSZ (exit 153, no message, a temporary left); the SVG and PDF plots ignored write errors
// (a full disk left a truncated image, exit 0); the temporary was renamed over whatever the target
// was (a device, a FIFO, a symbolic link); with SIGXFSZ ignored, standard output cut short must
// not end in exit 0. The real programs run in child processes.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "common/error.h"
#include "common/file_io.h"
#include "common/resource_dir.h"
#include "support/device_node.h"
#include "support/error_of.h"
#include "support/program_run.h"
#include "support/test_folder.h"

namespace trajlab {
namespace {

const std::string kPaper = paperExampleFile();

// A limit below every file the commands write (the smallest, a JSON trajectory, is ~1 MB).
constexpr long long kLimitBytes = 1024;

const ProgramSetup kLimited{kLimitBytes, ""};

const std::string kLimitMessage =
    ": File too large (the file size limit, ulimit -f, is 1024 bytes)";

// A command that writes a file: its arguments but the file name that ends them, and that name.
struct FileWriter {
  std::vector<std::string> arguments;
  std::string name;
  // The arguments with `file` at their end.
  std::vector<std::string> writing(const std::string& file) const {
    std::vector<std::string> all = arguments;
    all.push_back(file);
    return all;
  }
};

// A sweep of two values, drawn with --plot.
const std::vector<std::string> kSweep{"sweep",     kPaper, "--param", "knots.s", "--from",
                                      "1",         "--to", "2",       "--steps", "2",
                                      "--methods", "lspb", "--plot"};

// The commands that write a file.
const std::vector<FileWriter> kFileWriters{{{"plan", kPaper, "--out"}, "trajectory.csv"},
                                           {{"plan", kPaper, "--stream", "--out"}, "stream.csv"},
                                           {{"simulate", kPaper, "--out"}, "simulation.csv"},
                                           {kSweep, "sweep.png"}};

// `writer` under the file size limit, its file holding "old" before: refused naming the limit,
// the old file kept, no temporary left.
void expectLimitReported(const FileWriter& writer) {
  SCOPED_TRACE(writer.arguments[0] + " " + writer.name);
  const TestFolder folder;
  const std::string file = folder.file(writer.name);
  writeFileAtomically(file, "old");
  const ProgramRun run = runProgram("trajlab-cli", writer.writing(file), kLimited);
  EXPECT_EQ(run.code(), 1) << "status " << run.status << ": " << run.err;
  EXPECT_EQ(run.lastErrorLine(), "cannot write " + file + kLimitMessage);
  EXPECT_EQ(readFile(file), "old");
  EXPECT_EQ(folder.names(), std::set<std::string>{writer.name});
}

// `writer` into a device like /dev/full (always full) in `folder`: the reason reported, the device
// kept.
void expectFullDeviceReported(const FileWriter& writer, const TestFolder& folder) {
  const std::string full = folder.file("full-" + writer.name);
  ASSERT_TRUE(makeDeviceNode(full, MemoryDevice::Full));
  const ProgramRun run = runProgram("trajlab-cli", writer.writing(full));
  EXPECT_EQ(run.code(), 1) << run.err;
  EXPECT_EQ(run.lastErrorLine(), "cannot write " + full + ": No space left on device");
  EXPECT_TRUE(isCharacterDevice(full));
}

bool isSymbolicLink(const std::string& file) {
  struct stat info {};
  return ::lstat(file.c_str(), &info) == 0 && S_ISLNK(info.st_mode);
}

TEST(Writers, AFileSizeLimitIsReportedNotKilled) {
  for (const FileWriter& writer : kFileWriters) expectLimitReported(writer);
}

// The plot used to exit 0 on a full disk with a truncated image in place of the old one.
TEST(Writers, SvgAndPdfPlotsOnAFullFileAreRefusedAndTheOldFileKept) {
  for (const FileWriter& plot :
       {FileWriter{kSweep, "sweep.svg"}, FileWriter{kSweep, "sweep.pdf"}}) {
    expectLimitReported(plot);
    const TestFolder folder;
    expectFullDeviceReported(plot, folder);
  }
}

// A device node like /dev/null in the test's folder (support/device_node.h: never the machine's
// own): the writers write through it, and it stays the device it was, alone in its folder. One
// like /dev/full shows that what is written through is reported.
TEST(Writers, ADeviceTargetIsNeverRenamedOver) {
  for (const FileWriter& writer : kFileWriters) {
    SCOPED_TRACE(writer.arguments[0] + " " + writer.name);
    const TestFolder folder;
    const std::string null = folder.file(writer.name);
    ASSERT_TRUE(makeDeviceNode(null, MemoryDevice::Null));
    const ProgramRun run = runProgram("trajlab-cli", writer.writing(null));
    EXPECT_EQ(run.code(), 0) << run.err;
    EXPECT_TRUE(isCharacterDevice(null));
    EXPECT_EQ(folder.names(), std::set<std::string>{writer.name});
    expectFullDeviceReported(writer, folder);
  }
}

// Standard output redirected to a file under the limit: it used to be killed (SIGXFSZ), and with
// the signal ignored it would have ended with exit 0 and the output cut short.
TEST(Writers, StandardOutputCutShortIsReported) {
  const TestFolder folder;
  const std::string file = folder.file("stream.csv");
  const ProgramRun run =
      runProgram("trajlab-cli", {"plan", kPaper, "--stream", "--out", "-"}, {kLimitBytes, file});
  EXPECT_EQ(run.code(), 1) << "status " << run.status << ": " << run.err;
  EXPECT_EQ(run.lastErrorLine(), "trajlab-cli: cannot write standard output" + kLimitMessage);
}

// Reads a FIFO (opened before any writer, without waiting) until its writer has closed it.
class FifoReader {
 public:
  explicit FifoReader(const std::string& fifo)
      : fd_(::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)), thread_([this] { read(); }) {}
  ~FifoReader() { finish(); }
  // Everything read, once the writer is done.
  const std::string& finish() {
    writerDone_ = true;
    if (thread_.joinable()) thread_.join();
    return text_;
  }

 private:
  void read() {
    char buffer[1 << 16];
    while (fd_ >= 0) {
      const ssize_t n = ::read(fd_, buffer, sizeof buffer);
      if (n > 0) text_.append(buffer, static_cast<size_t>(n));
      if (n == 0 && writerDone_) break;  // before any writer came, 0 too: wait for it
      if (n <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (fd_ >= 0) ::close(fd_);
  }
  int fd_;
  std::atomic<bool> writerDone_{false};
  std::string text_;
  std::thread thread_;
};

TEST(Writers, AFifoIsWrittenThroughNotReplaced) {
  for (const FileWriter& writer : {kFileWriters[0], kFileWriters[1]}) {  // plan, plan --stream
    SCOPED_TRACE(writer.name);
    const TestFolder folder;
    const std::string fifo = folder.file(writer.name), file = folder.file("file.csv");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    ASSERT_EQ(runProgram("trajlab-cli", writer.writing(file)).code(), 0);
    FifoReader reader(fifo);
    const ProgramRun run = runProgram("trajlab-cli", writer.writing(fifo));
    EXPECT_EQ(run.code(), 0) << run.err;
    EXPECT_EQ(reader.finish(), readFile(file));  // what a file gets, row for row
    struct stat info {};
    ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
    EXPECT_TRUE(S_ISFIFO(info.st_mode));
    EXPECT_EQ(folder.names(), (std::set<std::string>{writer.name, "file.csv"}));
  }
}

// Opening a FIFO for writing waits until a program reads it: the writer refuses instead (the
// window would hang).
TEST(Writers, AFifoNoProgramReadsIsRefusedNotWaitedFor) {
  const TestFolder folder;
  const std::string fifo = folder.file("ticks.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(
      errorOf([&] { writeFileAtomically(fifo, "x"); }),
      "cannot write " + fifo + ": it is a FIFO no program is reading (start the reader first)");
  EXPECT_EQ(folder.names(), std::set<std::string>{"ticks.csv"});
}

// The window ignores SIGPIPE (trajlab-cli ends by it, as any program in a pipeline): a FIFO whose
// reader goes away is then an error, reported.
TEST(Writers, AFifoWhoseReaderLeavesIsReported) {
  const TestFolder folder;
  const std::string fifo = folder.file("plots.svg");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  ASSERT_GE(reader, 0);
  AtomicFileWriter writer(fifo);
  ::close(reader);
  const auto previous = ::signal(SIGPIPE, SIG_IGN);
  EXPECT_EQ(errorOf([&] { writer.stream() << std::string(1 << 17, 'x') << std::flush; }),
            "cannot write " + fifo + ": Broken pipe");
  ::signal(SIGPIPE, previous);
}

TEST(Writers, AFolderOrASocketIsRefusedNamingWhatItIs) {
  const TestFolder folder;
  const std::string dir = folder.file("plots.svg");
  ASSERT_EQ(::mkdir(dir.c_str(), 0700), 0);
  EXPECT_EQ(errorOf([&] { writeFileAtomically(dir, "x"); }),
            "cannot write " + dir + ": it is a folder");

  const std::string socketFile = folder.file("socket.csv");
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(socketFile.size(), sizeof address.sun_path);
  std::copy(socketFile.begin(), socketFile.end(), address.sun_path);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(errorOf([&] { writeFileAtomically(socketFile, "x"); }),
            "cannot write " + socketFile +
                ": it is a socket; TrajLab replaces regular files and writes through FIFOs and "
                "character devices (such as /dev/null) only");
  ::close(fd);
  EXPECT_EQ(folder.names(), (std::set<std::string>{"plots.svg", "socket.csv"}));
}

// A symbolic link used to be replaced by the file written; the file it names is replaced instead
// (atomically, its temporary beside it).
TEST(Writers, ASymbolicLinkKeepsPointingAtTheFileItNames) {
  const TestFolder folder;
  const std::filesystem::path elsewhere = folder.file("elsewhere");
  std::filesystem::create_directory(elsewhere);
  const std::string link = folder.file("scenario.json");
  const std::string real = (elsewhere / "real.json").string();
  writeFileAtomically(real, "old");
  ASSERT_EQ(::chmod(real.c_str(), 0600), 0);
  ASSERT_EQ(::symlink(real.c_str(), link.c_str()), 0);
  writeFileAtomically(link, "new");
  EXPECT_TRUE(isSymbolicLink(link));
  EXPECT_EQ(readFile(real), "new");
  EXPECT_EQ(folder.names(), (std::set<std::string>{"scenario.json", "elsewhere"}));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(elsewhere),
                          std::filesystem::directory_iterator()),
            1);  // no temporary beside the file either
  struct stat info {};
  ASSERT_EQ(::stat(real.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);
}

}  // namespace
}  // namespace trajlab
