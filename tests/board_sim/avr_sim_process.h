#pragma once
// trajlab-avr-sim as a child process for tests: started with arguments (and --report into a test
// folder), its first line (the serial address) read, its standard error kept, and its report read
// once it has ended, by itself (the host closed the port) or by SIGTERM.

#include <gtest/gtest.h>
#include <signal.h>

#include <QProcess>
#include <nlohmann/json.hpp>
#include <string>

#include "common/file_io.h"
#include "support/built_program.h"
#include "support/hang_deadline.h"
#include "support/test_folder.h"

namespace trajlab {

class AvrSimProcess {
 public:
  AvrSimProcess(const std::string& firmware, QStringList arguments = {})
      : report_(folder_.file("board.json")) {
    arguments << "--firmware" << QString::fromStdString(firmware) << "--pty"
              << "--report" << QString::fromStdString(report_);
    process_.start(QString::fromStdString(builtProgram("trajlab-avr-sim")), arguments);
    EXPECT_TRUE(process_.waitForStarted(kHangMs));
    while (!process_.canReadLine() && process_.waitForReadyRead(kHangMs)) {
    }
    address_ = process_.readLine().trimmed().toStdString();
    EXPECT_EQ(address_.rfind("serial:/dev/pts/", 0), 0u) << address_ << err();
  }
  ~AvrSimProcess() { stop(); }

  // "serial:/dev/pts/N@500000", and the device alone.
  const std::string& address() const { return address_; }
  std::string device() const {
    const std::size_t at = address_.find('@');
    return address_.substr(7, at == std::string::npos ? std::string::npos : at - 7);
  }

  // Waits for it to end by itself (the host closed the port); false on a hang.
  bool waitForEnd() {
    const bool ended =
        process_.state() == QProcess::NotRunning || process_.waitForFinished(kHangMs);
    err();
    return ended;
  }
  // SIGTERM, then waits for it to end.
  void stop() {
    if (process_.state() == QProcess::NotRunning) return;
    ::kill(static_cast<pid_t>(process_.processId()), SIGTERM);
    EXPECT_TRUE(process_.waitForFinished(kHangMs));
    err();
  }
  int exitCode() const { return process_.exitCode(); }

  // What it printed on standard error so far.
  const std::string& err() {
    err_ += process_.readAllStandardError().toStdString();
    return err_;
  }
  // The report it wrote at its end.
  nlohmann::json report() {
    const nlohmann::json report = nlohmann::json::parse(readFile(report_), nullptr, false);
    EXPECT_FALSE(report.is_discarded()) << err();
    return report;
  }

 private:
  TestFolder folder_;
  std::string report_;
  QProcess process_;
  std::string address_, err_;
};

}  // namespace trajlab
