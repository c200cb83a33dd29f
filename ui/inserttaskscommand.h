#pragma once

#include "plan/plan.h"

#include <QUndoCommand>

#include <vector>

namespace lpg::ui {

class PlanDocument;

//! Inserts consecutive tasks at one position (add, duplicate, paste, drop).
class InsertTasksCommand : public QUndoCommand {
public:
    InsertTasksCommand(PlanDocument* document, int index, std::vector<Task> tasks,
                       const QString& text, QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;

    int index() const { return index_; }
    int count() const { return static_cast<int>(tasks_.size()); }

private:
    PlanDocument* document_;
    int index_;
    std::vector<Task> tasks_;
};

} // namespace lpg::ui
