#include "machineeditor.h"

#include "boxtablemodel.h"
#include "machineparameterdelegate.h"
#include "machineparametermodel.h"
#include "plandocument.h"
#include "setmachinecommand.h"
#include "units.h"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QTreeView>
#include <QVBoxLayout>

namespace lpg::ui {

MachineEditor::MachineEditor(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , model_(new MachineParameterModel(document, this))
    , title_(new QLabel(this))
    , reset_(new QPushButton(tr("Reset to Preset"), this))
    , scale_(new QPushButton(tr("Scale to Operating Mass…"), this))
    , view_(new QTreeView(this))
    , boxArea_(new QWidget(this))
    , boxLayout_(new QVBoxLayout(boxArea_)) {
    title_->setWordWrap(true);
    title_->setTextFormat(Qt::RichText);
    title_->setContentsMargins(4, 2, 4, 2);
    reset_->setToolTip(tr("Discard every parameter change and the scaling: back to the preset"));
    scale_->setToolTip(tr("Derive the machine from its preset for another operating mass "
                          "(masses × k, lengths × k^(1/3), bores × k^(1/2); model.md §5)"));
    connect(reset_, &QPushButton::clicked, this, &MachineEditor::resetToPreset);
    connect(scale_, &QPushButton::clicked, this, &MachineEditor::scaleToOperatingMass);

    view_->setObjectName(QStringLiteral("machineParameterTree"));
    view_->setModel(model_);
    view_->setItemDelegate(new MachineParameterDelegate(view_));
    view_->setAlternatingRowColors(true);
    view_->setUniformRowHeights(true);
    view_->setIndentation(12);
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked | QAbstractItemView::AnyKeyPressed);
    view_->header()->setStretchLastSection(false);
    view_->header()->setSectionResizeMode(
        MachineParameterModel::column(MachineParameterModel::Column::Parameter),
        QHeaderView::Stretch);
    view_->header()->setSectionResizeMode(
        MachineParameterModel::column(MachineParameterModel::Column::Value),
        QHeaderView::ResizeToContents);
    view_->expandAll();
    connect(model_, &QAbstractItemModel::modelReset, view_, &QTreeView::expandAll);

    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(4, 0, 4, 0);
    buttons->addWidget(reset_);
    buttons->addWidget(scale_);
    buttons->addStretch(1);

    boxLayout_->setContentsMargins(0, 0, 0, 0);
    boxLayout_->setSpacing(2);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    layout->addWidget(title_);
    layout->addLayout(buttons);
    layout->addWidget(view_, 1);
    layout->addWidget(boxArea_);

    connect(document_, &PlanDocument::machineChanged, this, &MachineEditor::machineChanged);
    machineChanged();
}

void MachineEditor::machineChanged() {
    const Machine* m = document_->machine();
    const void* key = m ? static_cast<const void*>(m->parameterSpecs().data()) : nullptr;
    if (key != boxLayoutKey_)
        rebuildBoxTables();
    updateHeader();
}

void MachineEditor::rebuildBoxTables() {
    for (BoxTableModel* b : boxModels_)
        b->deleteLater();
    boxModels_.clear();
    while (QLayoutItem* item = boxLayout_->takeAt(0)) {
        if (QWidget* w = item->widget())
            w->deleteLater();
        delete item;
    }
    const Machine* m = document_->machine();
    boxLayoutKey_ = m ? static_cast<const void*>(m->parameterSpecs().data()) : nullptr;
    if (!m)
        return;
    const auto specs = m->parameterSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        if (specs[i].type != ParamType::Boxes)
            continue;
        auto* boxes = new BoxTableModel(document_, static_cast<int>(i), this);
        boxModels_.push_back(boxes);
        auto* label =
            new QLabel(QStringLiteral("<b>%1</b>")
                           .arg(MachineParameterModel::labelText(specs[i], m).toHtmlEscaped()),
                       boxArea_);
        label->setToolTip(MachineParameterModel::toolTipText(specs[i], m));
        label->setContentsMargins(4, 4, 4, 0);
        auto* table = new QTableView(boxArea_);
        table->setObjectName(QStringLiteral("boxTable"));
        table->setModel(boxes);
        table->setItemDelegate(new MachineParameterDelegate(table));
        table->verticalHeader()->hide();
        table->setSelectionBehavior(QAbstractItemView::SelectRows);
        table->setSelectionMode(QAbstractItemView::SingleSelection);
        table->setWordWrap(false);
        table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
        table->horizontalHeader()->setStretchLastSection(true);
        const int rowHeight = table->verticalHeader()->defaultSectionSize();
        table->setFixedHeight(table->horizontalHeader()->sizeHint().height() + 3 * rowHeight + 4);
        auto* add = new QPushButton(tr("Add Block"), boxArea_);
        auto* remove = new QPushButton(tr("Remove Block"), boxArea_);
        connect(add, &QPushButton::clicked, boxes, &BoxTableModel::addBox);
        connect(remove, &QPushButton::clicked, boxes, [boxes, table] {
            if (table->currentIndex().isValid())
                boxes->removeBox(table->currentIndex().row());
        });
        auto* row = new QHBoxLayout;
        row->setContentsMargins(4, 0, 4, 0);
        row->addWidget(add);
        row->addWidget(remove);
        row->addStretch(1);
        boxLayout_->addWidget(label);
        boxLayout_->addWidget(table);
        boxLayout_->addLayout(row);
    }
    boxArea_->setVisible(!boxModels_.empty());
}

int MachineEditor::changedParameterCount() const {
    const Machine* m = document_->machine();
    const Machine* base = document_->machineRef().base.get();
    if (!m || !base || &m->type() != &base->type())
        return 0;
    int n = 0;
    const auto specs = m->parameterSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        switch (specs[i].type) {
        case ParamType::Number:
            n += m->number(i) != base->number(i);
            break;
        case ParamType::Choice:
            n += m->choice(i) != base->choice(i);
            break;
        case ParamType::Boxes:
            n += m->boxes(i) != base->boxes(i);
            break;
        }
    }
    return n;
}

void MachineEditor::updateHeader() {
    const Machine* m = document_->machine();
    const MachineRef& ref = document_->machineRef();
    if (!m) {
        title_->setText(tr("<b>No machine</b>"));
        reset_->setEnabled(false);
        scale_->setEnabled(false);
        return;
    }
    QStringList facts;
    facts << QCoreApplication::translate("MachineType", std::string(m->type().name).c_str());
    if (!ref.preset.empty())
        facts << tr("preset %1").arg(QString::fromStdString(ref.preset));
    else
        facts << tr("own parameter set");
    if (ref.scale_to_mass)
        facts << tr("scaled to %1").arg(formatQuantity(*ref.scale_to_mass, QStringLiteral("kg")));
    const int changed = changedParameterCount();
    if (changed > 0)
        facts << tr("%n parameter(s) changed (bold)", nullptr, changed);
    title_->setText(QStringLiteral("<b>%1</b><br>%2")
                        .arg(QString::fromStdString(m->name).toHtmlEscaped(),
                             facts.join(QStringLiteral(" · ")).toHtmlEscaped()));
    reset_->setEnabled(!ref.preset.empty() && (changed > 0 || ref.scale_to_mass.has_value()));
    scale_->setEnabled(true);
}

void MachineEditor::resetToPreset() {
    const MachineRef& current = document_->machineRef();
    if (current.preset.empty())
        return;
    MachineRef ref;
    ref.preset = current.preset;
    ref.base = document_->presets().find(current.preset);
    ref.machine = ref.base;
    if (!ref.machine)
        return;
    document_->undoStack()->push(
        new SetMachineCommand(document_, std::move(ref), tr("Reset the machine to its preset")));
}

void MachineEditor::scaleToOperatingMass() {
    const Machine* m = document_->machine();
    if (!m)
        return;
    const MachineRef& ref = document_->machineRef();
    const auto preset = ref.preset.empty() ? nullptr : document_->presets().find(ref.preset);
    QString text = preset
                       ? tr("Operating mass of the scaled machine [kg].\nIt is derived from the "
                            "preset %1 (%2); masses scale with k = m / m_ref, lengths with "
                            "k^(1/3), cylinder bores with k^(1/2).")
                             .arg(QString::fromStdString(ref.preset),
                                  formatQuantity(preset->operatingMass(), QStringLiteral("kg")))
                       : tr("Operating mass of the scaled machine [kg] (masses scale with k = m / "
                            "m_ref, lengths with k^(1/3), cylinder bores with k^(1/2)).");
    if (changedParameterCount() > 0)
        text += QLatin1Char('\n') + tr("Your %n parameter change(s) will be replaced by the scaled "
                                       "values (Undo brings them back).",
                                       nullptr, changedParameterCount());
    bool ok = false;
    const double mass = QInputDialog::getDouble(this, tr("Scale to Operating Mass"), text,
                                                m->operatingMass(), 100, 1e7, 0, &ok, {}, 100);
    if (ok)
        scaleTo(mass);
}

bool MachineEditor::scaleTo(double mass) {
    const Machine* m = document_->machine();
    if (!m || !(mass > 0))
        return false;
    const MachineRef& current = document_->machineRef();
    MachineRef ref;
    if (const auto preset =
            current.preset.empty() ? nullptr : document_->presets().find(current.preset)) {
        ref.preset = current.preset;
        ref.scale_to_mass = mass;
        ref.base = std::shared_ptr<const Machine>(scaleMachine(*preset, mass));
        ref.machine = ref.base;
    } else {
        ref.machine = std::shared_ptr<const Machine>(scaleMachine(*m, mass)); // an inline machine
    }
    document_->undoStack()->push(new SetMachineCommand(
        document_, std::move(ref),
        tr("Scale the machine to %1").arg(formatQuantity(mass, QStringLiteral("kg")))));
    return true;
}

} // namespace lpg::ui
