#pragma once

#include "plan/plan.h"

#include <QUndoCommand>

namespace lpg::ui {

class PlanDocument;

//! The field of a task an edit changes; repeated edits of one field of one task merge.
enum class TaskField {
    Name,
    Start,
    Duration,
    ValueIni,
    ValueFin,
    VelocityMax,
    Ramp,
    Load,
    Repeats,
    Whole //!< the task as a whole (never merges)
};

//! Replaces one task of the plan by an edited copy.
class SetTaskCommand : public QUndoCommand {
public:
    SetTaskCommand(PlanDocument* document, int index, Task newTask, TaskField field,
                   QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    PlanDocument* document_;
    int index_;
    Task old_;
    Task new_;
    TaskField field_;
};

//! Undo text of an edit of `field` ("Change duration of task 3").
QString taskFieldCommandText(TaskField field, int index);

} // namespace lpg::ui
