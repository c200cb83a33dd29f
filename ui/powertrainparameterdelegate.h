#pragma once

#include "machineparameterdelegate.h"

namespace lpg::pt {
struct PowertrainParam;
} // namespace lpg::pt

namespace lpg::ui {

//! Editors of the powertrain panel, as the machine editor's: a spin box with the parameter's
//! unit and valid range ("auto" at 0 where the key allows it), a combo box for choices.
class PowertrainParameterDelegate : public MachineParameterDelegate {
    Q_OBJECT

public:
    explicit PowertrainParameterDelegate(QObject* parent = nullptr);

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override;

    //! Configures a spin box for a Number parameter (unit, range, decimals, "auto", tooltip).
    static void configure(QuantitySpinBox* box, const pt::PowertrainParam& param);
};

} // namespace lpg::ui
