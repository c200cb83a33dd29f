#include "quantityspinbox.h"

#include "units.h"

namespace lpg::ui {

QuantitySpinBox::QuantitySpinBox(QWidget* parent)
    : QDoubleSpinBox(parent) {
    setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
    setKeyboardTracking(false);
    setAccelerated(true);
}

void QuantitySpinBox::setUnit(const QString& unit) {
    setSuffix(unitSuffix(unit));
}

void QuantitySpinBox::setUnsetText(const QString& text) {
    setSpecialValueText(text);
}

bool QuantitySpinBox::isUnset() const {
    return !specialValueText().isEmpty() && value() == minimum();
}

void QuantitySpinBox::setUnset() {
    setValue(minimum());
}

void QuantitySpinBox::setEditValue(double value) {
    setValue(value);
    initial_ = value;
    hasInitial_ = true;
}

double QuantitySpinBox::editValue() const {
    if (hasInitial_ && value() == valueFromText(textFromValue(initial_)))
        return initial_;
    return value();
}

QString QuantitySpinBox::textFromValue(double value) const {
    QString s = locale().toString(value, 'f', decimals());
    const QChar point = locale().decimalPoint().front();
    if (s.contains(point)) {
        while (s.endsWith(QLatin1Char('0')))
            s.chop(1);
        if (s.endsWith(point))
            s.chop(1);
    }
    s.remove(locale().groupSeparator());
    return s;
}

} // namespace lpg::ui
