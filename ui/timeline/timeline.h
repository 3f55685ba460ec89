#pragma once
// The time cursor's control: play/pause, scrub, step from knot to knot, playback at real speed or
// slowed down, loop. Animates by wall clock, so playback keeps real time whatever the frame rate.

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace trajlab {

class Timeline : public QWidget {
  Q_OBJECT
 public:
  explicit Timeline(QWidget* parent = nullptr);

  void setRange(double t0, double t1);  // [s]
  void setKnotTimes(std::vector<double> times);
  double time() const { return time_; }
  void setTime(double t);  // clamped; emits timeChanged when it changes
  bool playing() const { return timer_.isActive(); }
  void setPlaying(bool on);
  void togglePlaying() { setPlaying(!playing()); }
  void stepKnot(int direction);  // to the previous (−1) or next (+1) knot

 signals:
  void timeChanged(double t);

 private:
  void advance();
  void showTime();
  double speedFactor() const;
  static constexpr int kSliderSteps = 10000;

  double t0_ = 0, t1_ = 1, time_ = 0;
  std::vector<double> knots_;
  QTimer timer_;
  QElapsedTimer clock_;
  QToolButton* play_;
  QSlider* slider_;
  QLabel* label_;
  QComboBox* speed_;
  QCheckBox* loop_;
};

}  // namespace trajlab
