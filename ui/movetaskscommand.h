#pragma once

#include <QUndoCommand>

#include <vector>

namespace lpg::ui {

class PlanDocument;

//! Moves a set of tasks one row up (delta −1) or down (+1), keeping their order.
class MoveTasksCommand : public QUndoCommand {
public:
    MoveTasksCommand(PlanDocument* document, std::vector<int> rows, int delta,
                     QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;

    //! The rows the moved tasks occupy after redo().
    std::vector<int> movedRows() const;
    //! False when the move is impossible (a task is already at the edge).
    static bool canMove(const std::vector<int>& rows, int delta, int taskCount);

private:
    void apply(const std::vector<int>& rows, int delta);
    PlanDocument* document_;
    std::vector<int> rows_; //!< ascending, before the move
    int delta_;
};

} // namespace lpg::ui
