#include "movetaskscommand.h"

#include "plandocument.h"

#include <QCoreApplication>

#include <algorithm>

namespace lpg::ui {

MoveTasksCommand::MoveTasksCommand(PlanDocument* document, std::vector<int> rows, int delta,
                                   QUndoCommand* parent)
    : QUndoCommand(parent)
    , document_(document)
    , delta_(delta < 0 ? -1 : 1) {
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    rows_ = std::move(rows);
    setText(delta_ < 0 ? QCoreApplication::translate("MoveTasksCommand", "Move %n task(s) up",
                                                     nullptr, static_cast<int>(rows_.size()))
                       : QCoreApplication::translate("MoveTasksCommand", "Move %n task(s) down",
                                                     nullptr, static_cast<int>(rows_.size())));
    setObsolete(!canMove(rows_, delta_, document->taskCount()));
}

bool MoveTasksCommand::canMove(const std::vector<int>& rows, int delta, int taskCount) {
    if (rows.empty())
        return false;
    const auto [lo, hi] = std::minmax_element(rows.begin(), rows.end());
    return delta < 0 ? *lo > 0 : *hi < taskCount - 1;
}

std::vector<int> MoveTasksCommand::movedRows() const {
    std::vector<int> out;
    for (int r : rows_)
        out.push_back(r + delta_);
    return out;
}

void MoveTasksCommand::apply(const std::vector<int>& rows, int delta) {
    // Up: move the top task first; down: the bottom one, so the moved tasks never swap with
    // each other.
    if (delta < 0) {
        for (int r : rows)
            document_->moveTask(r, r - 1);
    } else {
        for (auto it = rows.rbegin(); it != rows.rend(); ++it)
            document_->moveTask(*it, *it + 1);
    }
}

void MoveTasksCommand::redo() {
    apply(rows_, delta_);
}

void MoveTasksCommand::undo() {
    apply(movedRows(), -delta_);
}

} // namespace lpg::ui
