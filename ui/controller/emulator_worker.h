#pragma once
// The Controller dock's emulator thread: a worker object, moved to a QThread, that runs core's
// LocalEmulator (trajlab-ctl-sim next to the executable, or $TRAJLAB_CTL_SIM), whose start and
// stop block for a moment, so the window never waits. While it runs, its output (log lines, then
// the totals when it stops) is passed on whenever it grew. Destroying the worker stops it.

#include <QObject>
#include <QString>
#include <memory>
#include <string>
#include <vector>

class QTimer;

namespace trajlab {

class LocalEmulator;
struct LocalProgram;

class EmulatorWorker : public QObject {
  Q_OBJECT
 public:
  explicit EmulatorWorker(QObject* parent = nullptr);
  // Stops the emulator.
  ~EmulatorWorker() override;

  // Starts the local controller `kind` (kEmulatorProgram or kBoardSimProgram, of static storage)
  // with `arguments` (its options, "--fast", "--max-rate 10000"): `started` or `startFailed`. One
  // already running is stopped first.
  void start(const LocalProgram& kind, const std::vector<std::string>& arguments);
  // Stops it: `stopped` with all it printed (the totals last).
  void stop();

 signals:
  // It listens on `address` ("tcp://127.0.0.1:40123", "serial:/dev/pts/3@500000"); `program` is
  // its path.
  void started(const QString& address, const QString& program);
  // LocalEmulator's message: the program is missing, exited, printed no address…
  void startFailed(const QString& error);
  // What it printed so far (after its address line), whenever that grew.
  void output(const QString& text);
  // It stopped (asked, or it exited by itself): everything it printed.
  void stopped(const QString& text);

 private:
  void poll();

  std::unique_ptr<LocalEmulator> emulator_;
  QTimer* poll_;           // looks at its output and whether it still runs
  std::size_t shown_ = 0;  // bytes of output passed on [bytes]
};

}  // namespace trajlab
