#include "removetaskscommand.h"

#include "plandocument.h"

#include <QCoreApplication>

#include <algorithm>

namespace lpg::ui {

RemoveTasksCommand::RemoveTasksCommand(PlanDocument* document, std::vector<int> rows,
                                       QUndoCommand* parent)
    : QUndoCommand(parent)
    , document_(document) {
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    for (int r : rows)
        if (r >= 0 && r < document->taskCount())
            removed_.push_back({r, document->task(r)});
    setText(removed_.size() == 1
                ? QCoreApplication::translate("RemoveTasksCommand", "Delete task %1")
                      .arg(removed_.front().index + 1)
                : QCoreApplication::translate("RemoveTasksCommand", "Delete %n task(s)", nullptr,
                                              static_cast<int>(removed_.size())));
    setObsolete(removed_.empty());
}

void RemoveTasksCommand::redo() {
    // From the last row up, in runs of consecutive rows, so earlier indices stay valid.
    std::size_t end = removed_.size();
    while (end > 0) {
        std::size_t begin = end - 1;
        while (begin > 0 && removed_[begin - 1].index + 1 == removed_[begin].index)
            --begin;
        document_->removeTasks(removed_[begin].index, static_cast<int>(end - begin));
        end = begin;
    }
}

void RemoveTasksCommand::undo() {
    std::size_t begin = 0;
    while (begin < removed_.size()) {
        std::size_t end = begin + 1;
        while (end < removed_.size() && removed_[end - 1].index + 1 == removed_[end].index)
            ++end;
        std::vector<Task> run;
        for (std::size_t i = begin; i < end; ++i)
            run.push_back(removed_[i].task);
        document_->insertTasks(removed_[begin].index, std::move(run));
        begin = end;
    }
}

} // namespace lpg::ui
