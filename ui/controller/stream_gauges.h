#pragma once
// The live gauges of a stream: the controller's buffer fill (entries of its capacity), the ticks
// executed of the run's and the tick rate (ticks per second of wall time, over the consecutive
// progress updates of the last second: the counts are a STATUS's, up to 100 ms old, so two updates
// alone would jitter), the frames sent again, and the controller's state.

#include <QWidget>
#include <cstdint>
#include <deque>
#include <optional>

#include "host/host_session.h"

class QLabel;
class QProgressBar;

namespace trajlab {

class StreamGauges : public QWidget {
  Q_OBJECT
 public:
  explicit StreamGauges(QWidget* parent = nullptr);

  // A new stream: nothing executed, no rate yet.
  void reset();
  // A progress update, `elapsedMs` [ms] after the stream began.
  void show(const StreamProgress& progress, qint64 elapsedMs);
  // The state alone (after connecting: Idle), without a stream.
  void showState(ControllerState state);

  // The tick rate [ticks/s], none before two updates.
  std::optional<double> tickRate() const { return rate_; }
  // The shown values, for tests.
  QProgressBar* bufferBar() const { return buffer_; }
  QLabel* ticksLabel() const { return ticks_; }
  QLabel* stateLabel() const { return state_; }
  QLabel* resendsLabel() const { return resends_; }

 private:
  QProgressBar* buffer_;
  QLabel* ticks_;
  QLabel* rateLabel_;
  QLabel* resends_;
  QLabel* state_;
  std::optional<double> rate_;
  // The updates of the last kRateWindowMs: executed ticks, at [ms].
  std::deque<std::pair<std::uint32_t, qint64>> recent_;
};

}  // namespace trajlab
