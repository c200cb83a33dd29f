#pragma once

// The working-task selector (the paper's Fig. 3 and 4) as a tree: category → machine type (one
// entry per variant) → operational functions. Built from lpg::machineTypes(); a category
// without a machine type is not shown.

#include <QStandardItemModel>

namespace lpg {
struct MachineType;
}

namespace lpg::ui {

class PlanDocument;

class TaskSelectorModel : public QStandardItemModel {
    Q_OBJECT

public:
    enum class Node { Category, Machine, Function };
    enum Role {
        NodeRole = Qt::UserRole + 1, //!< Node as int
        MachineTypeRole,             //!< MachineType::id (Machine and Function nodes)
        VariantRole,                 //!< variant keyword, empty for none
        TaskNameRole,                //!< canonical task name (Function nodes)
        CurrentRole                  //!< bool: the plan's machine (Machine nodes) or its function
    };

    explicit TaskSelectorModel(PlanDocument* document, QObject* parent = nullptr);

    static Node nodeOf(const QModelIndex& index);
    //! The machine type of a Machine or Function node, or null.
    static const MachineType* machineTypeOf(const QModelIndex& index);

    //! Machine node of a type and variant, or an invalid index.
    QModelIndex findMachine(const QString& typeId, const QString& variant = {}) const;
    //! Function node under the given machine node.
    QModelIndex findFunction(const QModelIndex& machine, const QString& taskName) const;

    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    Qt::DropActions supportedDragActions() const override;

private:
    void build();
    //! Marks the plan's machine and enables dragging of its functions.
    void updateCurrent();

    PlanDocument* document_;
};

} // namespace lpg::ui
