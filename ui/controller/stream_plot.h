#pragma once
// Commanded against reported axis positions over time, one row per axis (θ1, θ2): commanded as
// lines, from the job's ticks (the start count plus every period's pulses, at the end of each
// period), reported as markers, from the controller's STATUS encoder counts (at executed ticks ×
// period). Both in degrees (pulses / pulses-per-rad). qcustomplot.h is included only in the .cpp.

#include <QWidget>
#include <array>
#include <cstdint>

#include "host/host_session.h"
#include "host/tick_stream.h"

class QCustomPlot;
class QCPAxisRect;
class QCPGraph;
class QCPLegend;

namespace trajlab {

class StreamPlot : public QWidget {
  Q_OBJECT
 public:
  explicit StreamPlot(QWidget* parent = nullptr);

  // The run to be streamed: its commanded positions; clears the reported ones.
  void setCommanded(const TickStream& ticks);
  // A progress update's encoder counts, at its executed ticks (one marker per axis; an update
  // with no new tick adds none).
  void addReported(const StreamProgress& progress);
  // Empties both.
  void clear();

  // For tests: the plot, and per axis (0: θ1, 1: θ2) its commanded and reported graphs [s, °].
  QCustomPlot* plot() const { return plot_; }
  QCPGraph* commanded(int axis) const { return commanded_[axis]; }
  QCPGraph* reported(int axis) const { return reported_[axis]; }

 protected:
  // The legend wraps to two columns when the plot is narrow.
  void resizeEvent(QResizeEvent* event) override;

 private:
  void fit();

  QCustomPlot* plot_;
  QCPLegend* legend_ = nullptr;
  std::array<QCPAxisRect*, kAxes> rows_{};
  std::array<QCPGraph*, kAxes> commanded_{};
  std::array<QCPGraph*, kAxes> reported_{};
  std::uint32_t periodUs_ = 0;                // of the commanded run [µs]
  std::array<double, kAxes> pulsesPerRad_{};  // of the commanded run [pulses/rad]
  std::int64_t lastTick_ = -1;                // executed ticks of the last marker
};

}  // namespace trajlab
