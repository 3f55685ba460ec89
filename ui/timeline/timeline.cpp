#include "timeline/timeline.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <algorithm>
#include <cmath>

namespace trajlab {

Timeline::Timeline(QWidget* parent)
    : QWidget(parent),
      play_(new QToolButton(this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      label_(new QLabel(this)),
      speed_(new QComboBox(this)),
      loop_(new QCheckBox(tr("loop"), this)) {
  auto* previous = new QToolButton(this);
  auto* next = new QToolButton(this);
  previous->setIcon(style()->standardIcon(QStyle::SP_MediaSkipBackward));
  next->setIcon(style()->standardIcon(QStyle::SP_MediaSkipForward));
  previous->setToolTip(tr("Previous knot (Page Up)"));
  next->setToolTip(tr("Next knot (Page Down)"));
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  play_->setToolTip(tr("Play / pause (Space)"));
  slider_->setRange(0, kSliderSteps);
  slider_->setToolTip(tr("Scrub the time cursor"));
  label_->setMinimumWidth(label_->fontMetrics().horizontalAdvance("t = 00.000 s / 00.000 s  "));
  speed_->addItem(tr("real speed"), 1.0);
  speed_->addItem(tr("½ × slower"), 0.5);
  speed_->addItem(tr("¼ × slower"), 0.25);
  speed_->addItem(tr("1/10 × slower"), 0.1);
  speed_->addItem(tr("1/100 × slower"), 0.01);
  speed_->setToolTip(tr("Playback speed"));
  loop_->setChecked(true);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  layout->addWidget(previous);
  layout->addWidget(play_);
  layout->addWidget(next);
  layout->addWidget(slider_, 1);
  layout->addWidget(label_);
  layout->addWidget(speed_);
  layout->addWidget(loop_);

  connect(play_, &QToolButton::clicked, this, &Timeline::togglePlaying);
  connect(previous, &QToolButton::clicked, this, [this] { stepKnot(-1); });
  connect(next, &QToolButton::clicked, this, [this] { stepKnot(+1); });
  connect(slider_, &QSlider::valueChanged, this,
          [this](int v) { setTime(t0_ + (t1_ - t0_) * v / kSliderSteps); });
  timer_.setInterval(15);
  connect(&timer_, &QTimer::timeout, this, &Timeline::advance);
  showTime();
}

void Timeline::setRange(double t0, double t1) {
  t0_ = t0;
  t1_ = std::max(t1, t0 + 1e-9);
  const double clamped = std::clamp(time_, t0_, t1_);
  if (clamped != time_) setTime(clamped);
  showTime();
}

void Timeline::setKnotTimes(std::vector<double> times) {
  knots_ = std::move(times);
}

void Timeline::setTime(double t) {
  t = std::clamp(t, t0_, t1_);
  if (t == time_) return;
  time_ = t;
  showTime();
  emit timeChanged(time_);
}

void Timeline::showTime() {
  {
    const QSignalBlocker block(slider_);
    slider_->setValue(static_cast<int>(std::lround((time_ - t0_) / (t1_ - t0_) * kSliderSteps)));
  }
  label_->setText(tr("t = %1 s / %2 s").arg(time_, 0, 'f', 3).arg(t1_, 0, 'f', 3));
}

double Timeline::speedFactor() const {
  return speed_->currentData().toDouble();
}

void Timeline::setPlaying(bool on) {
  if (on == playing()) return;
  if (on) {
    if (time_ >= t1_) setTime(t0_);
    clock_.start();
    timer_.start();
  } else {
    timer_.stop();
  }
  play_->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

// Wall-clock step: the time advances by the real time elapsed, times the speed factor.
void Timeline::advance() {
  const double dt = static_cast<double>(clock_.nsecsElapsed()) * 1e-9 * speedFactor();
  clock_.restart();
  double t = time_ + dt;
  if (t >= t1_) {
    if (loop_->isChecked()) {
      t = t0_;
    } else {
      t = t1_;
      setPlaying(false);
    }
  }
  setTime(t);
}

void Timeline::stepKnot(int direction) {
  constexpr double kEps = 1e-9;
  if (direction > 0) {
    const auto it = std::upper_bound(knots_.begin(), knots_.end(), time_ + kEps);
    setTime(it == knots_.end() ? t1_ : *it);
  } else {
    auto it = std::lower_bound(knots_.begin(), knots_.end(), time_ - kEps);
    setTime(it == knots_.begin() ? t0_ : *(it - 1));
  }
}

}  // namespace trajlab
