#pragma once
// A number the user tunes: a slider for sweeping, a spin box for exact values (in display units),
// and a message line below for when the value does not fit the rest of the scenario.

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace trajlab {

class NumberField : public QWidget {
  Q_OBJECT
 public:
  NumberField(double min, double max, int decimals, const QString& suffix,
              QWidget* parent = nullptr);

  double value() const;
  void setValue(double value);           // programmatic: emits nothing
  void setMessage(const QString& text);  // "" hides it
  QString message() const;
  QDoubleSpinBox* spinBox() const { return spin_; }
  QSlider* slider() const { return slider_; }

 signals:
  void edited(double value);  // by the user, through the slider or the spin box

 private:
  int sliderPosition(double value) const;
  static constexpr int kSliderSteps = 1000;

  QDoubleSpinBox* spin_;
  QSlider* slider_;
  QLabel* message_;
};

}  // namespace trajlab
