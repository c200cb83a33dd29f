#include "setvariabilitycommand.h"

#include "plandocument.h"
#include "undocommands.h"

namespace lpg::ui {

SetVariabilityCommand::SetVariabilityCommand(PlanDocument* document, json::Value variability,
                                             const QString& text, const QString& mergeKey,
                                             QUndoCommand* parent)
    : QUndoCommand(text, parent)
    , document_(document)
    , old_(document->plan().variability)
    , new_(std::move(variability))
    , mergeKey_(mergeKey) {
    setObsolete(old_ == new_);
}

void SetVariabilityCommand::undo() {
    document_->setVariability(old_);
}

void SetVariabilityCommand::redo() {
    document_->setVariability(new_);
}

int SetVariabilityCommand::id() const {
    return mergeKey_.isEmpty() ? undoId(UndoCommandId::NoMerge)
                               : undoId(UndoCommandId::ChangeVariability);
}

bool SetVariabilityCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetVariabilityCommand*>(other);
    if (o->document_ != document_ || o->mergeKey_ != mergeKey_)
        return false;
    new_ = o->new_;
    setObsolete(old_ == new_);
    return true;
}

} // namespace lpg::ui
