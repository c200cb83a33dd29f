#include "powertrainparameterdelegate.h"

#include "powertrainparametermodel.h"
#include "powertrainvariants.h"
#include "quantityspinbox.h"
#include "units.h"

#include "powertrain/powertrainconfig.h"

#include <QComboBox>

#include <cmath>

namespace lpg::ui {

PowertrainParameterDelegate::PowertrainParameterDelegate(QObject* parent)
    : MachineParameterDelegate(parent) {}

void PowertrainParameterDelegate::configure(QuantitySpinBox* box,
                                            const pt::PowertrainParam& param) {
    const ParamSpec& spec = param.spec;
    const QString unit = unitText(spec.unit);
    box->setUnit(unit);
    // Fractions and coefficients (0.95, 0.04) need more decimals than powers and pressures.
    const int decimals = unit.isEmpty() ? 4 : 2;
    box->setDecimals(decimals);
    const double step = std::pow(10.0, -decimals);
    constexpr double kHuge = 1e9; // stands for an unbounded side
    double lo = std::isfinite(spec.min) ? spec.min : -kHuge;
    double hi = std::isfinite(spec.max) ? spec.max : kHuge;
    if (spec.min_open && std::isfinite(spec.min))
        lo += step;
    if (spec.max_open && std::isfinite(spec.max))
        hi -= step;
    box->setRange(lo, hi);
    if (PowertrainVariants::isAutoKey(spec.key))
        box->setUnsetText(PowertrainParameterModel::autoText()); // 0 = "auto", the minimum
    box->setToolTip(PowertrainParameterModel::toolTipText(param));
}

QWidget* PowertrainParameterDelegate::createEditor(QWidget* parent,
                                                   const QStyleOptionViewItem& option,
                                                   const QModelIndex& index) const {
    const auto* model = qobject_cast<const PowertrainParameterModel*>(index.model());
    if (!model)
        return MachineParameterDelegate::createEditor(parent, option, index);
    const pt::PowertrainParam* param = model->paramAt(index);
    if (!param)
        return nullptr;
    if (param->spec.type == ParamType::Choice) {
        auto* box = new QComboBox(parent);
        for (std::string_view c : param->spec.choices)
            box->addItem(PowertrainParameterModel::choiceText(param->spec.key, c), toQString(c));
        box->setToolTip(PowertrainParameterModel::toolTipText(*param));
        return box;
    }
    auto* box = new QuantitySpinBox(parent);
    configure(box, *param);
    return box;
}

} // namespace lpg::ui
