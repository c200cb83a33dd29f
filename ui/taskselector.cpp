#include "taskselector.h"

#include "machinevariant.h"
#include "plandocument.h"
#include "setmachinecommand.h"
#include "taskselectormodel.h"

#include <QHeaderView>
#include <QLabel>
#include <QTreeView>
#include <QVBoxLayout>

namespace lpg::ui {

TaskSelector::TaskSelector(PlanDocument* document, QWidget* parent)
    : QWidget(parent)
    , document_(document)
    , model_(new TaskSelectorModel(document, this))
    , view_(new QTreeView(this)) {
    view_->setObjectName(QStringLiteral("taskSelectorTree"));
    view_->setModel(model_);
    view_->setHeaderHidden(true);
    view_->setUniformRowHeights(true);
    view_->setIndentation(14);
    view_->setDragEnabled(true);
    view_->setDragDropMode(QAbstractItemView::DragOnly);
    view_->setDefaultDropAction(Qt::CopyAction);
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view_->expandAll();

    auto* hint = new QLabel(tr("Double-click a machine to use it. Double-click a function, press "
                               "Enter or drag it into the plan to add a task."),
                            this);
    hint->setWordWrap(true);
    hint->setContentsMargins(4, 2, 4, 2);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(view_, 1);
    layout->addWidget(hint);

    connect(view_, &QTreeView::activated, this, &TaskSelector::activate);
    connect(model_, &QAbstractItemModel::modelReset, view_, &QTreeView::expandAll);
}

void TaskSelector::activate(const QModelIndex& index) {
    if (!index.isValid())
        return;
    const MachineType* type = TaskSelectorModel::machineTypeOf(index);
    switch (TaskSelectorModel::nodeOf(index)) {
    case TaskSelectorModel::Node::Category:
        view_->setExpanded(index, !view_->isExpanded(index));
        return;
    case TaskSelectorModel::Node::Machine: {
        if (!type)
            return;
        const std::string variant =
            index.data(TaskSelectorModel::VariantRole).toString().toStdString();
        MachineRef ref =
            machineRefForSelection(document_->machineRef(), document_->presets(), *type, variant);
        if (!ref.machine) {
            emit statusMessage(tr("The preset of %1 is missing.").arg(index.data().toString()));
            return;
        }
        document_->undoStack()->push(new SetMachineCommand(
            document_, std::move(ref), tr("Use machine %1").arg(index.data().toString())));
        return;
    }
    case TaskSelectorModel::Node::Function: {
        const Machine* m = document_->machine();
        if (!m || !type || m->type().id != type->id) {
            const QModelIndex machineNode = index.parent();
            emit statusMessage(tr("This function belongs to the %1: double-click the machine first "
                                  "to use it for the plan.")
                                   .arg(machineNode.data().toString()));
            return;
        }
        emit taskActivated(index.data(TaskSelectorModel::TaskNameRole).toString());
        return;
    }
    }
}

} // namespace lpg::ui
