#pragma once
// A number the user tunes: a spin box for exact values over the whole range the core accepts (in
// display units), a slider over the practical part of it (linear, or logarithmic for ranges over
// decades such as the knot count), and a message line below. The line is always there (blank
// without a message), so that the controls do not jump when a message appears. A typed value out of
// range is refused with a message that names the value and the bound, never dropped silently.

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace trajlab {

class NumberField : public QWidget {
  Q_OBJECT
 public:
  // `label` names the value in messages ("n", "speed").
  NumberField(const QString& label, double min, double max, int decimals, const QString& suffix,
              QWidget* parent = nullptr);

  // The slider's span (default: the whole range), logarithmic when `log` (needs lo > 0).
  void setSliderRange(double lo, double hi, bool log = false);

  double value() const;
  void setValue(double value);           // programmatic: emits nothing
  // Shows no number (a read-only value not known yet) until the next setValue; emits nothing.
  void setBlank();
  void setMessage(const QString& text);  // "" clears it
  QString message() const;
  QDoubleSpinBox* spinBox() const { return spin_; }
  QSlider* slider() const { return slider_; }
  // How many times the slider has been pressed (tells one held-slider gesture from the next).
  int sliderPresses() const { return sliderPresses_; }
  // Refuses a typed number outside the range: shows why and keeps the value (what typing Enter
  // after an out-of-range number does).
  void refuseTyped(double typed);

 signals:
  void edited(double value);  // by the user, through the slider or the spin box

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  void showMessage();
  int sliderPosition(double value) const;
  double sliderValue(int position) const;
  QString shown(double v) const;  // v with the field's decimals and unit
  static constexpr int kSliderSteps = 1000;

  QString label_;
  QDoubleSpinBox* spin_;
  QSlider* slider_;
  QLabel* message_;
  QString messageText_;
  double sliderLo_, sliderHi_;
  bool log_ = false;
  int sliderPresses_ = 0;
};

}  // namespace trajlab
