#pragma once
// The real trajlab-ctl-sim as a child process for tests: started with arguments, its first line
// ("listening on tcp://HOST:PORT" or "pty /dev/pts/N") parsed, its log and memory readable,
// stopped with SIGTERM at the end.

#include <gtest/gtest.h>
#include <signal.h>

#include <QProcess>
#include <fstream>
#include <string>

#include "support/built_program.h"
#include "support/hang_deadline.h"

namespace trajlab {

class EmulatorProcess {
 public:
  // Starts trajlab-ctl-sim with `arguments`; `prefix` is what its first line begins with.
  EmulatorProcess(const QStringList& arguments, const std::string& prefix) {
    process_.setProcessChannelMode(QProcess::MergedChannels);
    process_.start(QString::fromStdString(builtProgram("trajlab-ctl-sim")), arguments);
    EXPECT_TRUE(process_.waitForStarted(kHangMs));
    EXPECT_TRUE(process_.waitForReadyRead(kHangMs));
    const std::string first = process_.readLine().trimmed().toStdString();
    EXPECT_EQ(first.rfind(prefix, 0), 0u) << first;
    where_ = first.substr(std::min(first.size(), prefix.size()));
  }
  ~EmulatorProcess() { stop(); }

  // What followed the prefix: "tcp://127.0.0.1:PORT" or "/dev/pts/N".
  const std::string& where() const { return where_; }
  long pid() const { return static_cast<long>(process_.processId()); }
  bool running() const { return process_.state() == QProcess::Running; }

  // Everything it has logged so far (its standard output and error, merged as it printed them).
  const std::string& log() {
    process_.waitForReadyRead(0);
    log_ += process_.readAll().toStdString();
    return log_;
  }
  // Waits up to `ms` [ms] for `part` to appear in the log.
  bool waitForLog(const std::string& part, int ms) {
    for (int waited = 0; log().find(part) == std::string::npos; waited += 20) {
      if (waited >= ms) return false;
      process_.waitForReadyRead(20);
    }
    return true;
  }

  // Its resident memory now [KiB] (VmRSS), −1 when it is gone.
  long rssKiB() const {
    std::ifstream status("/proc/" + std::to_string(pid()) + "/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return -1;
  }

  // SIGTERM, then waits for it to end; the rest of its log stays readable.
  void stop() {
    if (process_.state() == QProcess::NotRunning) return;
    ::kill(static_cast<pid_t>(process_.processId()), SIGTERM);
    EXPECT_TRUE(process_.waitForFinished(kHangMs));
    log();
  }

 private:
  QProcess process_;
  std::string where_, log_;
};

}  // namespace trajlab
