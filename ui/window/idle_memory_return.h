#pragma once
// Gives the memory the allocator keeps for bursts of re-planning (keepFreedMemory) back to the
// system once the window has gone quiet: no input from the user and no result from a background
// job for a while. A slider drag re-plans every method on each move and reuses what the move
// before freed; a user who stopped gets the memory back.

#include <QObject>
#include <QTimer>
#include <chrono>
#include <functional>

#include "common/memory_policy.h"

namespace trajlab {

class IdleMemoryReturn : public QObject {
 public:
  // Watches every event of the application (user input, queued results from worker threads) and
  // runs `giveBack` once after `quiet` without any; activity after that arms it again.
  explicit IdleMemoryReturn(std::chrono::milliseconds quiet,
                            std::function<void()> giveBack = giveBackFreedMemory,
                            QObject* parent = nullptr);
  ~IdleMemoryReturn() override;

  // Whether a give-back is due (activity since the last one).
  bool armed() const { return timer_.isActive(); }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  std::function<void()> giveBack_;
  QTimer timer_;  // single shot, restarted by each activity
};

}  // namespace trajlab
