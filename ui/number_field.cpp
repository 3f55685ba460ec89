#include "number_field.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

namespace trajlab {

NumberField::NumberField(double min, double max, int decimals, const QString& suffix,
                         QWidget* parent)
    : QWidget(parent),
      spin_(new QDoubleSpinBox(this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      message_(new QLabel(this)) {
  spin_->setRange(min, max);
  spin_->setDecimals(decimals);
  spin_->setSingleStep(decimals == 0 ? 1.0 : std::pow(10.0, -std::min(decimals, 2)));
  spin_->setSuffix(suffix);
  spin_->setKeyboardTracking(false);  // typing emits on Enter or focus loss, not per key
  spin_->setMinimumWidth(92);
  spin_->setAlignment(Qt::AlignRight);
  slider_->setRange(0, decimals == 0 ? static_cast<int>(max - min) : kSliderSteps);
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b00020;");
  message_->hide();

  auto* row = new QHBoxLayout;
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(slider_, 1);
  row->addWidget(spin_);
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(2);
  column->addLayout(row);
  column->addWidget(message_);

  // Slider → spin box (snapped to the spin box's precision) → edited.
  connect(slider_, &QSlider::valueChanged, this, [this](int position) {
    const double fraction = static_cast<double>(position) / slider_->maximum();
    const double v = spin_->minimum() + fraction * (spin_->maximum() - spin_->minimum());
    {
      const QSignalBlocker block(spin_);
      spin_->setValue(v);
    }
    emit edited(spin_->value());
  });
  // Spin box → slider → edited.
  connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    {
      const QSignalBlocker block(slider_);
      slider_->setValue(sliderPosition(v));
    }
    emit edited(v);
  });
}

int NumberField::sliderPosition(double value) const {
  const double span = spin_->maximum() - spin_->minimum();
  return static_cast<int>(std::lround((value - spin_->minimum()) / span * slider_->maximum()));
}

double NumberField::value() const {
  return spin_->value();
}

void NumberField::setValue(double value) {
  const QSignalBlocker blockSpin(spin_);
  const QSignalBlocker blockSlider(slider_);
  spin_->setValue(value);
  slider_->setValue(sliderPosition(value));
}

void NumberField::setMessage(const QString& text) {
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
}

QString NumberField::message() const {
  return message_->text();
}

}  // namespace trajlab
