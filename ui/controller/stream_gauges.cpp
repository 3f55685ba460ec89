#include "controller/stream_gauges.h"

#include <QGridLayout>
#include <QLabel>
#include <QProgressBar>
#include <algorithm>

#include "controller/controller_text.h"

namespace trajlab {

namespace {

constexpr qint64 kRateWindowMs = 1000;  // the tick rate is measured over this long [ms]

// A value label, selectable (to copy a count).
QLabel* valueLabel() {
  auto* label = new QLabel("—");
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  return label;
}

}  // namespace

StreamGauges::StreamGauges(QWidget* parent)
    : QWidget(parent),
      buffer_(new QProgressBar),
      ticks_(valueLabel()),
      rateLabel_(valueLabel()),
      resends_(valueLabel()),
      state_(valueLabel()) {
  buffer_->setRange(0, 1);
  buffer_->setValue(0);
  buffer_->setFormat("—");
  buffer_->setMinimumHeight(buffer_->sizeHint().height());
  buffer_->setToolTip(tr("Entries buffered in the controller, of its capacity"));
  state_->setToolTip(tr("The controller's state, from its last STATUS"));
  // The buffer and the state, then the ticks, their rate and the resends.
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  grid->setVerticalSpacing(2);
  grid->addWidget(new QLabel(tr("buffer")), 0, 0);
  grid->addWidget(buffer_, 0, 1, 1, 3);
  grid->addWidget(new QLabel(tr("state")), 0, 4);
  grid->addWidget(state_, 0, 5);
  grid->addWidget(new QLabel(tr("executed")), 1, 0);
  grid->addWidget(ticks_, 1, 1);
  grid->addWidget(new QLabel(tr("rate")), 1, 2);
  grid->addWidget(rateLabel_, 1, 3);
  grid->addWidget(new QLabel(tr("resends")), 1, 4);
  grid->addWidget(resends_, 1, 5);
  grid->setColumnStretch(1, 3);
  grid->setColumnStretch(3, 2);
  grid->setColumnStretch(5, 1);
  grid->setColumnMinimumWidth(5, fontMetrics().horizontalAdvance("Configured") + 8);
}

void StreamGauges::reset() {
  rate_.reset();
  recent_.clear();
  buffer_->setRange(0, 1);
  buffer_->setValue(0);
  buffer_->setFormat("—");
  ticks_->setText("—");
  rateLabel_->setText("—");
  resends_->setText("0");
  state_->setText("—");
  state_->setStyleSheet({});
}

void StreamGauges::showState(ControllerState state) {
  state_->setText(stateText(state));
  const bool fault = state == ControllerState::Faulted;
  state_->setStyleSheet(fault ? "font-weight: bold; color: #b00020;" : "font-weight: bold;");
}

void StreamGauges::show(const StreamProgress& progress, qint64 elapsedMs) {
  // The buffer: entries of the capacity.
  const int capacity = static_cast<int>(std::max<std::uint32_t>(progress.bufferCapacity, 1));
  buffer_->setRange(0, capacity);
  buffer_->setValue(static_cast<int>(std::min<std::uint32_t>(progress.bufferFill, capacity)));
  buffer_->setFormat(tr("%1 / %2 entries").arg(progress.bufferFill).arg(progress.bufferCapacity));

  // Ticks executed, and their rate over the last updates (a repeated update at rest says nothing
  // of the rate).
  const bool moving =
      progress.state == ControllerState::Running || progress.state == ControllerState::Stopping;
  if (recent_.empty() || (elapsedMs > recent_.back().second &&
                          (moving || progress.executedTicks != recent_.back().first))) {
    recent_.emplace_back(progress.executedTicks, elapsedMs);
    while (recent_.size() > 2 && elapsedMs - recent_[1].second >= kRateWindowMs)
      recent_.pop_front();
  }
  if (recent_.size() >= 2 && recent_.back().first >= recent_.front().first)
    rate_ = (recent_.back().first - recent_.front().first) * 1000.0 /
            (recent_.back().second - recent_.front().second);
  const double percent = progress.ticks ? 100.0 * progress.executedTicks / progress.ticks : 0;
  ticks_->setText(
      tr("%1 / %2 (%3 %)").arg(progress.executedTicks).arg(progress.ticks).arg(percent, 0, 'f', 0));
  rateLabel_->setText(rate_ ? tr("%1 ticks/s").arg(*rate_, 0, 'f', 0) : QString("—"));
  resends_->setText(QString::number(progress.resends));
  showState(progress.state);
}

}  // namespace trajlab
