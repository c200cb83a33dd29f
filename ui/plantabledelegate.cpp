#include "plantabledelegate.h"

#include "plandocument.h"
#include "plantablemodel.h"
#include "quantityspinbox.h"
#include "startedit.h"
#include "units.h"

#include <QComboBox>
#include <QSpinBox>

#include <algorithm>

namespace lpg::ui {

namespace {
using Column = PlanTableModel::Column;

const PlanTableModel* planModel(const QModelIndex& index) {
    return qobject_cast<const PlanTableModel*>(index.model());
}
} // namespace

PlanTableDelegate::PlanTableDelegate(QObject* parent)
    : QStyledItemDelegate(parent) {}

QWidget* PlanTableDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                                         const QModelIndex& index) const {
    const PlanTableModel* model = planModel(index);
    if (!model)
        return QStyledItemDelegate::createEditor(parent, option, index);
    const int row = index.row();
    const Column c = PlanTableModel::columnAt(index.column());
    const TaskKind* kind = model->taskKind(row);
    switch (c) {
    case Column::Task: {
        auto* box = new QComboBox(parent);
        if (const Machine* m = model->document()->machine())
            for (const TaskKind& k : m->taskKinds()) {
                box->addItem(taskKindLabel(k), toQString(k.name));
                box->setItemData(box->count() - 1, taskKindHelp(k), Qt::ToolTipRole);
            }
        return box;
    }
    case Column::Start:
        return new StartEdit(parent);
    case Column::Repeats: {
        auto* box = new QSpinBox(parent);
        box->setRange(1, 1000000);
        box->setPrefix(QStringLiteral("×"));
        return box;
    }
    case Column::Duration:
    case Column::From:
    case Column::To:
    case Column::VelocityMax:
    case Column::Ramp:
    case Column::Load: {
        auto* box = new QuantitySpinBox(parent);
        box->setDecimals(3);
        switch (c) {
        case Column::Duration:
            box->setUnit(QStringLiteral("s"));
            box->setRange(0.001, 1e6);
            box->setToolTip(tr("Set duration D [s], > 0"));
            break;
        case Column::From:
        case Column::To:
            box->setUnit(model->rowUnit(row, 0));
            box->setRange(-1e6, 1e6);
            if (kind && kind->values_optional)
                box->setUnsetText(tr("auto"));
            break;
        case Column::VelocityMax:
            box->setUnit(model->rowUnit(row, 1));
            box->setRange(0.001, 1e5);
            box->setToolTip(tr("Set peak speed, > 0"));
            break;
        case Column::Ramp:
            box->setRange(0, 0.5);
            box->setSingleStep(0.05);
            box->setUnsetText(tr("auto"));
            box->setToolTip(tr("Ramp fraction r of D for each ramp, 0 < r ≤ 0.5; auto = derived"));
            break;
        case Column::Load:
            box->setUnit(QStringLiteral("kg"));
            box->setDecimals(1);
            // One step below 0 kg means "keep the payload as it is".
            box->setRange(-100, 1e7);
            box->setSingleStep(100);
            box->setStepType(QAbstractSpinBox::DefaultStepType);
            box->setUnsetText(tr("keep"));
            box->setToolTip(tr("Payload from the task's start on [kg]; keep = unchanged"));
            break;
        default:
            break;
        }
        return box;
    }
    default:
        return nullptr;
    }
}

void PlanTableDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
    const QVariant value = index.data(Qt::EditRole);
    if (auto* box = qobject_cast<QComboBox*>(editor)) {
        const Machine* m = planModel(index) ? planModel(index)->document()->machine() : nullptr;
        const TaskKind* k = m ? m->findTaskKind(value.toString().toStdString()) : nullptr;
        const int i = box->findData(k ? toQString(k->name) : value.toString());
        if (i >= 0) {
            box->setCurrentIndex(i);
        } else {
            box->addItem(value.toString(), value.toString()); // unknown to this machine
            box->setCurrentIndex(box->count() - 1);
        }
    } else if (auto* start = qobject_cast<StartEdit*>(editor)) {
        start->setValue(value);
    } else if (auto* spin = qobject_cast<QuantitySpinBox*>(editor)) {
        if (value.isValid() && !value.isNull())
            spin->setEditValue(value.toDouble());
        else if (!spin->specialValueText().isEmpty())
            spin->setUnset();
        else
            spin->setValue(std::clamp(0.0, spin->minimum(), spin->maximum()));
    } else if (auto* ispin = qobject_cast<QSpinBox*>(editor)) {
        ispin->setValue(value.toInt());
    } else {
        QStyledItemDelegate::setEditorData(editor, index);
    }
}

void PlanTableDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                     const QModelIndex& index) const {
    if (auto* box = qobject_cast<QComboBox*>(editor)) {
        model->setData(index, box->currentData());
    } else if (auto* start = qobject_cast<StartEdit*>(editor)) {
        model->setData(index, start->value());
    } else if (auto* spin = qobject_cast<QuantitySpinBox*>(editor)) {
        spin->interpretText();
        model->setData(index, spin->isUnset() ? QVariant() : QVariant(spin->editValue()));
    } else if (auto* ispin = qobject_cast<QSpinBox*>(editor)) {
        ispin->interpretText();
        model->setData(index, ispin->value());
    } else {
        QStyledItemDelegate::setModelData(editor, model, index);
    }
}

void PlanTableDelegate::updateEditorGeometry(QWidget* editor, const QStyleOptionViewItem& option,
                                             const QModelIndex& index) const {
    Q_UNUSED(index)
    // Narrow columns ("To", "v max") would crush a spin box or the start editor: give the
    // editor the width it asks for, kept inside the view.
    QRect r = option.rect;
    r.setWidth(std::max(r.width(), editor->sizeHint().width()));
    if (const QWidget* area = editor->parentWidget(); area && r.right() > area->width())
        r.moveRight(std::max(area->width(), option.rect.right()));
    editor->setGeometry(r);
}

} // namespace lpg::ui
