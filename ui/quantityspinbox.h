#pragma once

#include <QDoubleSpinBox>

namespace lpg::ui {

//! A QDoubleSpinBox for physical quantities: the unit as suffix, no trailing zeros ("3 s"
//! rather than "3.000 s"), adaptive steps. With an "unset" text (setUnsetText), the minimum
//! stands for "no value" ("auto", "keep"), as QAbstractSpinBox::specialValueText does.
class QuantitySpinBox : public QDoubleSpinBox {
    Q_OBJECT

public:
    explicit QuantitySpinBox(QWidget* parent = nullptr);

    //! Sets the unit shown after the number ("°", "m", "kg").
    void setUnit(const QString& unit);
    //! Text for "no value", shown at the minimum.
    void setUnsetText(const QString& text);
    bool isUnset() const;
    //! Shows "no value" (requires an unset text).
    void setUnset();

    //! Shows `value` and remembers it exactly: editValue() returns it unchanged unless the
    //! user changed the (rounded) number, so opening and closing an editor never rounds data.
    void setEditValue(double value);
    double editValue() const;

    QString textFromValue(double value) const override;

private:
    double initial_ = 0;
    bool hasInitial_ = false;
};

} // namespace lpg::ui
