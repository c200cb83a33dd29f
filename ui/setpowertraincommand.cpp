#include "setpowertraincommand.h"

#include "plandocument.h"
#include "undocommands.h"

namespace lpg::ui {

SetPowertrainCommand::SetPowertrainCommand(PlanDocument* document, json::Value powertrain,
                                           json::Value compare, const QString& text,
                                           const QString& mergeKey, QUndoCommand* parent)
    : QUndoCommand(text, parent)
    , document_(document)
    , oldPowertrain_(document->plan().powertrain)
    , oldCompare_(document->plan().compare)
    , newPowertrain_(std::move(powertrain))
    , newCompare_(std::move(compare))
    , mergeKey_(mergeKey) {
    setObsolete(oldPowertrain_ == newPowertrain_ && oldCompare_ == newCompare_);
}

void SetPowertrainCommand::undo() {
    document_->setPowertrain(oldPowertrain_, oldCompare_);
}

void SetPowertrainCommand::redo() {
    document_->setPowertrain(newPowertrain_, newCompare_);
}

int SetPowertrainCommand::id() const {
    return mergeKey_.isEmpty() ? undoId(UndoCommandId::NoMerge)
                               : undoId(UndoCommandId::ChangePowertrainParameter);
}

bool SetPowertrainCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetPowertrainCommand*>(other);
    if (o->document_ != document_ || o->mergeKey_ != mergeKey_)
        return false;
    newPowertrain_ = o->newPowertrain_;
    newCompare_ = o->newCompare_;
    // Back where it started: the merged command does nothing and leaves the stack.
    setObsolete(oldPowertrain_ == newPowertrain_ && oldCompare_ == newCompare_);
    return true;
}

} // namespace lpg::ui
