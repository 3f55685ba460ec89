#include "transport/local_emulator.h"

#include <unistd.h>

#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "common/message_text.h"
#include "transport/link_address.h"

namespace trajlab {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kPollStepMs = 20;  // how often the first line is looked for [ms]

int msLeft(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::max<long long>(0, left.count()));
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The address a first line of a `kind` program gives, or an empty string when it gives none.
std::string listeningAddress(std::string line, const LocalProgram& kind) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.compare(0, kind.prefix.size(), kind.prefix) != 0) return "";
  try {
    const LinkAddress address = parseLinkAddress(line.substr(kind.prefix.size()));
    const LinkKind expected = kind.serial ? LinkKind::Serial : LinkKind::Tcp;
    return address.kind == expected ? address.text() : "";
  } catch (const Error&) {
    return "";
  }
}

}  // namespace

// --- The process, with its stdout and stderr in files of a temporary folder ---
struct LocalEmulator::Process {
  QTemporaryDir folder;
  QProcess process;
  std::string stdoutPath = folder.filePath("stdout").toStdString();
  std::string stderrPath = folder.filePath("stderr").toStdString();

  ~Process() { stop(); }

  void stop() {
    if (process.state() == QProcess::NotRunning) return;
    process.closeWriteChannel();
    if (process.waitForFinished(kEmulatorStdinGraceMs)) return;
    process.terminate();
    if (process.waitForFinished(kEmulatorStopTimeoutMs - kEmulatorStdinGraceMs)) return;
    process.kill();
    process.waitForFinished(kEmulatorStdinGraceMs);
  }

  // "; its stderr: "…"" or "; its stderr is empty".
  std::string stderrPart() const {
    std::string text = readAll(stderrPath);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    if (text.empty()) return "; its stderr is empty";
    return "; its stderr: \"" + printable(text, 200) + "\"";
  }
};

std::string LocalEmulator::programPath(const LocalProgram& kind) {
  if (const char* chosen = std::getenv(std::string(kind.environment).c_str());
      chosen != nullptr && *chosen != '\0')
    return chosen;
  std::error_code failed;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", failed);
  if (failed) return std::string(kind.program);
  return (self.parent_path() / kind.program).string();
}

// --- Starting: run it, then wait for its first stdout line ---
LocalEmulator::LocalEmulator(const std::vector<std::string>& arguments, int startTimeoutMs)
    : LocalEmulator(kEmulatorProgram, arguments, startTimeoutMs) {}

LocalEmulator::LocalEmulator(const LocalProgram& kind, const std::vector<std::string>& arguments,
                             int startTimeoutMs)
    : program_(programPath(kind)), process_(std::make_unique<Process>()) {
  const std::string shown = printable(program_, 200);
  const std::string what(kind.what), expected(kind.expected);
  const auto cannotStart = [&](const std::string& why) {
    return Error("cannot start the " + what + " " + shown + ": " + why);
  };
  if (!process_->folder.isValid())
    throw cannotStart("no temporary folder: " + process_->folder.errorString().toStdString());
  QProcess& process = process_->process;
  process.setStandardOutputFile(QString::fromStdString(process_->stdoutPath));
  process.setStandardErrorFile(QString::fromStdString(process_->stderrPath));
  QStringList qtArguments;
  for (const std::string& argument : arguments) qtArguments << QString::fromStdString(argument);
  for (std::string_view argument : kind.listen)
    if (!argument.empty())
      qtArguments << QString::fromUtf8(argument.data(), static_cast<qsizetype>(argument.size()));
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(startTimeoutMs);
  // A process group of its own: a terminal's Ctrl+C is the host's STOP, not the emulator's end.
  process.setChildProcessModifier([] { ::setpgid(0, 0); });
  process.start(QString::fromStdString(program_), qtArguments);
  if (!process.waitForStarted(std::max(startTimeoutMs, 1)))
    throw cannotStart(process.errorString().toStdString() + " (set " +
                      std::string(kind.environment) + " to the program's path)");

  const std::string emulator = what + " " + shown;
  std::string line;
  for (;;) {
    const bool exited = process.state() == QProcess::NotRunning;
    const std::string out = readAll(process_->stdoutPath);
    if (const std::size_t newline = out.find('\n'); newline != std::string::npos) {
      line = out.substr(0, newline);
      firstLineSize_ = newline + 1;
      break;
    }
    if (exited) {
      const std::string how = process.exitStatus() == QProcess::CrashExit
                                  ? "crashed"
                                  : "exited with code " + std::to_string(process.exitCode());
      throw Error(emulator + " " + how + " before it printed " + expected + process_->stderrPart());
    }
    if (msLeft(deadline) == 0)
      throw Error(emulator + " did not print " + expected + " within " +
                  fmt(startTimeoutMs / 1000.0) + " s" + process_->stderrPart());
    process.waitForFinished(std::min(kPollStepMs, std::max(msLeft(deadline), 1)));
  }
  address_ = listeningAddress(line, kind);
  if (address_.empty())
    throw Error(emulator + " printed \"" + printable(line) + "\" where " + expected + " belongs" +
                process_->stderrPart());
}

LocalEmulator::~LocalEmulator() = default;

bool LocalEmulator::running() const {
  if (process_->process.state() == QProcess::NotRunning) return false;
  return !process_->process.waitForFinished(0);
}

void LocalEmulator::stop() {
  process_->stop();
}

std::string LocalEmulator::output() const {
  const std::string out = readAll(process_->stdoutPath);
  return out.substr(std::min(firstLineSize_, out.size())) + readAll(process_->stderrPath);
}

}  // namespace trajlab
