#include "taskselectormodel.h"

#include "machinevariant.h"
#include "plandocument.h"
#include "taskclipboard.h"
#include "units.h"

#include <QApplication>
#include <QCoreApplication>
#include <QFont>
#include <QMimeData>
#include <QPalette>

namespace lpg::ui {

namespace {

constexpr Category kCategories[] = {Category::Construction, Category::Industry, Category::Forestry,
                                    Category::Agriculture};

QString categoryText(Category c) {
    // The core's English names, translated in this context.
    const std::string name(categoryName(c));
    return QCoreApplication::translate("MachineCategory", name.c_str());
}

QString capitalized(QString s) {
    if (!s.isEmpty())
        s[0] = s[0].toUpper();
    return s;
}

} // namespace

TaskSelectorModel::TaskSelectorModel(PlanDocument* document, QObject* parent)
    : QStandardItemModel(parent)
    , document_(document) {
    build();
    connect(document_, &PlanDocument::machineChanged, this, &TaskSelectorModel::updateCurrent);
}

void TaskSelectorModel::build() {
    clear();
    setHorizontalHeaderLabels({tr("Machine and function")});
    const PresetCatalog& presets = document_->presets();
    for (Category category : kCategories) {
        QStandardItem* categoryItem = nullptr;
        for (const MachineType* type : machineTypes()) {
            if (type->category != category)
                continue;
            if (!categoryItem) {
                categoryItem = new QStandardItem(categoryText(category));
                categoryItem->setData(static_cast<int>(Node::Category), NodeRole);
                categoryItem->setFlags(Qt::ItemIsEnabled);
                QFont f = categoryItem->font();
                f.setBold(true);
                categoryItem->setFont(f);
                appendRow(categoryItem);
            }
            const std::unique_ptr<Machine> prototype = type->create();
            std::vector<std::string_view> variants;
            for (const MachineVariant& v : type->variants)
                variants.push_back(v.name);
            if (variants.empty())
                variants.push_back({});
            const bool hasPreset = presets.find(type->default_preset) != nullptr;
            for (std::string_view variant : variants) {
                const QString typeName =
                    QCoreApplication::translate("MachineType", std::string(type->name).c_str());
                const QString text =
                    variant.empty()
                        ? typeName
                        : tr("%1 (%2)").arg(
                              typeName, QCoreApplication::translate("MachineVariant",
                                                                    std::string(variant).c_str()));
                auto* machineItem = new QStandardItem(text);
                machineItem->setData(static_cast<int>(Node::Machine), NodeRole);
                machineItem->setData(toQString(type->id), MachineTypeRole);
                machineItem->setData(toQString(variant), VariantRole);
                machineItem->setData(false, CurrentRole);
                machineItem->setFlags(hasPreset ? Qt::ItemIsEnabled | Qt::ItemIsSelectable
                                                : Qt::ItemFlags());
                machineItem->setToolTip(
                    hasPreset ? tr("%1 — preset %2.\nDouble-click or press Enter to use this "
                                   "machine for the plan.")
                                    .arg(text, toQString(type->default_preset))
                              : tr("%1: its preset %2 was not found in the data directory.")
                                    .arg(text, toQString(type->default_preset)));
                for (const TaskKind& kind : prototype->taskKinds()) {
                    auto* f = new QStandardItem(capitalized(taskKindLabel(kind)));
                    f->setData(static_cast<int>(Node::Function), NodeRole);
                    f->setData(toQString(type->id), MachineTypeRole);
                    f->setData(toQString(variant), VariantRole);
                    f->setData(toQString(kind.name), TaskNameRole);
                    f->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
                    f->setToolTip(tr("%1 (%2)\nDouble-click, press Enter or drag it into the plan "
                                     "to add it after the selected task.")
                                      .arg(taskKindHelp(kind), toQString(kind.name)));
                    machineItem->appendRow(f);
                }
                categoryItem->appendRow(machineItem);
            }
        }
    }
    updateCurrent();
}

void TaskSelectorModel::updateCurrent() {
    const Machine* machine = document_->machine();
    const QBrush disabled = QApplication::palette().brush(QPalette::Disabled, QPalette::Text);
    for (int c = 0; c < rowCount(); ++c) {
        QStandardItem* category = item(c);
        for (int m = 0; m < category->rowCount(); ++m) {
            QStandardItem* machineItem = category->child(m);
            const MachineType* type = machineTypeOf(machineItem->index());
            const std::string variant = machineItem->data(VariantRole).toString().toStdString();
            const bool current = machine && type && isMachineVariant(*machine, *type, variant);
            const bool sameType = machine && type && machine->type().id == type->id;
            if (machineItem->data(CurrentRole).toBool() != current) {
                machineItem->setData(current, CurrentRole);
                QFont f = machineItem->font();
                f.setBold(current);
                machineItem->setFont(f);
            }
            for (int i = 0; i < machineItem->rowCount(); ++i) {
                QStandardItem* f = machineItem->child(i);
                if (f->data(CurrentRole).isValid() && f->data(CurrentRole).toBool() == sameType)
                    continue; // unchanged (only the first pass finds it unset)
                f->setData(sameType, CurrentRole);
                f->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable |
                            (sameType ? Qt::ItemIsDragEnabled : Qt::NoItemFlags));
                if (sameType)
                    f->setData(QVariant(), Qt::ForegroundRole);
                else
                    f->setForeground(disabled);
            }
        }
    }
}

TaskSelectorModel::Node TaskSelectorModel::nodeOf(const QModelIndex& index) {
    return static_cast<Node>(index.data(NodeRole).toInt());
}

const MachineType* TaskSelectorModel::machineTypeOf(const QModelIndex& index) {
    const QString id = index.data(MachineTypeRole).toString();
    return id.isEmpty() ? nullptr : findMachineType(id.toStdString());
}

QModelIndex TaskSelectorModel::findMachine(const QString& typeId, const QString& variant) const {
    for (int c = 0; c < rowCount(); ++c) {
        const QModelIndex category = index(c, 0);
        for (int m = 0; m < rowCount(category); ++m) {
            const QModelIndex mi = index(m, 0, category);
            if (mi.data(MachineTypeRole).toString() == typeId &&
                (variant.isEmpty() || mi.data(VariantRole).toString() == variant))
                return mi;
        }
    }
    return {};
}

QModelIndex TaskSelectorModel::findFunction(const QModelIndex& machine,
                                            const QString& taskName) const {
    for (int i = 0; i < rowCount(machine); ++i) {
        const QModelIndex fi = index(i, 0, machine);
        if (fi.data(TaskNameRole).toString() == taskName)
            return fi;
    }
    return {};
}

QStringList TaskSelectorModel::mimeTypes() const {
    return {QString::fromLatin1(kTaskKindMimeType)};
}

QMimeData* TaskSelectorModel::mimeData(const QModelIndexList& indexes) const {
    for (const QModelIndex& i : indexes) {
        if (nodeOf(i) != Node::Function || !(flags(i) & Qt::ItemIsDragEnabled))
            continue;
        auto* data = new QMimeData;
        const QString name = i.data(TaskNameRole).toString();
        data->setData(QString::fromLatin1(kTaskKindMimeType), name.toUtf8());
        data->setText(name);
        return data;
    }
    return nullptr;
}

Qt::DropActions TaskSelectorModel::supportedDragActions() const {
    return Qt::CopyAction;
}

} // namespace lpg::ui
