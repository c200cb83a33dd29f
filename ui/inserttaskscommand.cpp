#include "inserttaskscommand.h"

#include "plandocument.h"

#include <algorithm>

namespace lpg::ui {

InsertTasksCommand::InsertTasksCommand(PlanDocument* document, int index, std::vector<Task> tasks,
                                       const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent)
    , document_(document)
    , index_(std::clamp(index, 0, document->taskCount()))
    , tasks_(std::move(tasks)) {
    setObsolete(tasks_.empty());
}

void InsertTasksCommand::undo() {
    document_->removeTasks(index_, count());
}

void InsertTasksCommand::redo() {
    document_->insertTasks(index_, tasks_);
}

} // namespace lpg::ui
