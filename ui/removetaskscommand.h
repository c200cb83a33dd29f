#pragma once

#include "plan/plan.h"

#include <QUndoCommand>

#include <vector>

namespace lpg::ui {

class PlanDocument;

//! Removes a set of tasks (any rows, not necessarily consecutive).
class RemoveTasksCommand : public QUndoCommand {
public:
    RemoveTasksCommand(PlanDocument* document, std::vector<int> rows,
                       QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;

private:
    struct Removed {
        int index; //!< row in the plan before the removal
        Task task;
    };
    PlanDocument* document_;
    std::vector<Removed> removed_; //!< ascending rows
};

} // namespace lpg::ui
