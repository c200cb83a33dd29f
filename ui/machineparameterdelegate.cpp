#include "machineparameterdelegate.h"

#include "boxtablemodel.h"
#include "machineparametermodel.h"
#include "plandocument.h"
#include "quantityspinbox.h"
#include "units.h"

#include "machines/parameters.h"

#include <QComboBox>
#include <QLineEdit>

#include <algorithm>
#include <cmath>

namespace lpg::ui {

namespace {
//! Decimals a spin box offers for a unit: enough for the presets' precision.
int decimalsFor(const QString& unit) {
    if (unit == QLatin1StringView("kg") || unit == QLatin1StringView("mm"))
        return 1;
    if (unit == QLatin1StringView("bar") || unit.startsWith(QChar(u'°')))
        return 2;
    return 4;
}
} // namespace

MachineParameterDelegate::MachineParameterDelegate(QObject* parent)
    : QStyledItemDelegate(parent) {}

void MachineParameterDelegate::configure(QuantitySpinBox* box, const ParamSpec& spec,
                                         const Machine* machine) {
    const QString unit = unitText(spec.unit);
    box->setUnit(unit);
    const int decimals = spec.integer ? 0 : decimalsFor(unit);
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
    box->setToolTip(MachineParameterModel::toolTipText(spec, machine));
}

QWidget* MachineParameterDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                                                const QModelIndex& index) const {
    if (const auto* model = qobject_cast<const MachineParameterModel*>(index.model())) {
        const ParamSpec* spec = model->specAt(index);
        if (!spec)
            return nullptr;
        if (spec->type == ParamType::Choice) {
            auto* box = new QComboBox(parent);
            for (std::string_view c : spec->choices)
                box->addItem(toQString(c), toQString(c));
            return box;
        }
        auto* box = new QuantitySpinBox(parent);
        configure(box, *spec, model->document()->machine());
        return box;
    }
    if (qobject_cast<const BoxTableModel*>(index.model())) {
        const auto c = static_cast<BoxTableModel::Column>(index.column());
        if (c == BoxTableModel::Column::Name)
            return new QLineEdit(parent);
        auto* box = new QuantitySpinBox(parent);
        box->setUnit(c == BoxTableModel::Column::Mass ? QStringLiteral("kg") : QStringLiteral("m"));
        box->setDecimals(c == BoxTableModel::Column::Mass ? 1 : 3);
        box->setRange(c == BoxTableModel::Column::Offset ? -1e4 : 0,
                      c == BoxTableModel::Column::Mass ? 1e7 : 1e4);
        return box;
    }
    return QStyledItemDelegate::createEditor(parent, option, index);
}

void MachineParameterDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
    const QVariant value = index.data(Qt::EditRole);
    if (auto* box = qobject_cast<QComboBox*>(editor))
        box->setCurrentIndex(std::max(0, box->findData(value.toString())));
    else if (auto* spin = qobject_cast<QuantitySpinBox*>(editor))
        spin->setEditValue(value.toDouble());
    else
        QStyledItemDelegate::setEditorData(editor, index);
}

void MachineParameterDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                            const QModelIndex& index) const {
    if (auto* box = qobject_cast<QComboBox*>(editor)) {
        model->setData(index, box->currentData());
    } else if (auto* spin = qobject_cast<QuantitySpinBox*>(editor)) {
        spin->interpretText();
        model->setData(index, spin->editValue());
    } else {
        QStyledItemDelegate::setModelData(editor, model, index);
    }
}

QSize MachineParameterDelegate::sizeHint(const QStyleOptionViewItem& option,
                                         const QModelIndex& index) const {
    QSize size = QStyledItemDelegate::sizeHint(option, index);
    size.setHeight(std::max(size.height(), option.fontMetrics.height() + 6));
    return size;
}

void MachineParameterDelegate::updateEditorGeometry(QWidget* editor,
                                                    const QStyleOptionViewItem& option,
                                                    const QModelIndex& index) const {
    Q_UNUSED(index)
    // The value column is sized to its text; the editor needs room for arrows and unit. It
    // grows to the left, since the value column is the last one.
    QRect r = option.rect;
    const int wanted = editor->sizeHint().width();
    if (wanted > r.width())
        r.setLeft(std::max(0, r.right() - wanted));
    editor->setGeometry(r);
}

} // namespace lpg::ui
