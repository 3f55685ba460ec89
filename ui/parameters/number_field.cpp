#include "parameters/number_field.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace trajlab {

namespace {

// Lets a number outside the range be typed (Intermediate instead of Invalid), so that Enter can
// refuse it with a message instead of the keystroke vanishing.
class RangeSpinBox : public QDoubleSpinBox {
 public:
  explicit RangeSpinBox(NumberField* field) : QDoubleSpinBox(field), field_(field) {}

  QValidator::State validate(QString& text, int& pos) const override {
    const QValidator::State state = QDoubleSpinBox::validate(text, pos);
    if (state != QValidator::Invalid) return state;
    bool ok = false;
    const double v = number(text, &ok);
    return ok && std::isfinite(v) ? QValidator::Intermediate : QValidator::Invalid;
  }
  void fixup(QString& text) const override {
    bool ok = false;
    const double v = number(text, &ok);
    if (ok && (v < minimum() || v > maximum())) field_->refuseTyped(v);
    text = textFromValue(value());
  }

 private:
  double number(QString text, bool* ok) const {
    if (!suffix().isEmpty() && text.endsWith(suffix())) text.chop(suffix().size());
    return locale().toDouble(text.trimmed(), ok);
  }
  NumberField* field_;
};

}  // namespace

NumberField::NumberField(const QString& label, double min, double max, int decimals,
                         const QString& suffix, QWidget* parent)
    : QWidget(parent),
      label_(label),
      spin_(new RangeSpinBox(this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      message_(new QLabel(this)),
      sliderLo_(min),
      sliderHi_(max) {
  spin_->setRange(min, max);
  spin_->setDecimals(decimals);
  spin_->setSingleStep(decimals == 0 ? 1.0 : std::pow(10.0, -std::min(decimals, 2)));
  spin_->setSuffix(suffix);
  spin_->setKeyboardTracking(false);  // typing emits on Enter or focus loss, not per key
  spin_->setMinimumWidth(92);
  spin_->setAlignment(Qt::AlignRight);
  spin_->setToolTip(tr("%1 … %2").arg(shown(min), shown(max)));
  slider_->setRange(0, kSliderSteps);
  // One line, always there (blank without a message): elided to the field's width, in full as
  // its tooltip.
  QFont small = font();
  small.setPointSizeF(small.pointSizeF() * 0.9);
  message_->setFont(small);
  message_->setStyleSheet("color: #b00020;");
  message_->setFixedHeight(QFontMetrics(small).lineSpacing());
  message_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);

  auto* row = new QHBoxLayout;
  row->setContentsMargins(0, 0, 0, 0);
  row->addWidget(slider_, 1);
  row->addWidget(spin_);
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(2);
  column->addLayout(row);
  column->addWidget(message_);

  connect(slider_, &QSlider::sliderPressed, this, [this] { ++sliderPresses_; });
  // Slider → spin box (snapped to the spin box's precision) → edited.
  connect(slider_, &QSlider::valueChanged, this, [this](int position) {
    {
      const QSignalBlocker block(spin_);
      spin_->setValue(sliderValue(position));
    }
    setMessage({});
    emit edited(spin_->value());
  });
  // Spin box → slider → edited.
  connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    {
      const QSignalBlocker block(slider_);
      slider_->setValue(sliderPosition(v));
    }
    setMessage({});
    emit edited(v);
  });
}

void NumberField::setSliderRange(double lo, double hi, bool log) {
  sliderLo_ = lo;
  sliderHi_ = hi;
  log_ = log && lo > 0;
  const QSignalBlocker block(slider_);
  slider_->setValue(sliderPosition(spin_->value()));
}

QString NumberField::shown(double v) const {
  return QString::number(v, 'f', spin_->decimals()) + spin_->suffix();
}

int NumberField::sliderPosition(double value) const {
  const double v = std::clamp(value, sliderLo_, sliderHi_);
  const double f = log_ ? std::log(v / sliderLo_) / std::log(sliderHi_ / sliderLo_)
                        : (v - sliderLo_) / (sliderHi_ - sliderLo_);
  return static_cast<int>(std::lround(f * kSliderSteps));
}

double NumberField::sliderValue(int position) const {
  const double f = static_cast<double>(position) / kSliderSteps;
  const double v = log_ ? sliderLo_ * std::pow(sliderHi_ / sliderLo_, f)
                        : sliderLo_ + f * (sliderHi_ - sliderLo_);
  return spin_->decimals() == 0 ? std::round(v) : v;
}

double NumberField::value() const {
  return spin_->value();
}

void NumberField::setValue(double value) {
  const QSignalBlocker blockSpin(spin_);
  const QSignalBlocker blockSlider(slider_);
  spin_->setSpecialValueText({});
  spin_->setValue(value);
  slider_->setValue(sliderPosition(value));
}

void NumberField::setBlank() {
  // The spin box shows its special text at its minimum.
  setValue(spin_->minimum());
  spin_->setSpecialValueText(" ");
}

void NumberField::refuseTyped(double typed) {
  const bool low = typed < spin_->minimum();
  setMessage(low ? tr("%1 = %2 refused: the least is %3")
                       .arg(label_, shown(typed), shown(spin_->minimum()))
                 : tr("%1 = %2 refused: the most is %3")
                       .arg(label_, shown(typed), shown(spin_->maximum())));
}

void NumberField::setMessage(const QString& text) {
  messageText_ = text;
  message_->setToolTip(text);
  showMessage();
}

void NumberField::showMessage() {
  message_->setText(
      message_->fontMetrics().elidedText(messageText_, Qt::ElideRight, std::max(1, width())));
}

void NumberField::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  showMessage();
}

QString NumberField::message() const {
  return messageText_;
}

}  // namespace trajlab
