#include "setmachinecommand.h"

#include "plandocument.h"
#include "undocommands.h"

namespace lpg::ui {

namespace {
bool sameRef(const MachineRef& a, const MachineRef& b) {
    return a.preset == b.preset && a.scale_to_mass == b.scale_to_mass && a.base == b.base &&
           a.machine == b.machine;
}
} // namespace

MachineRef withMachine(const MachineRef& ref, std::shared_ptr<const Machine> machine) {
    MachineRef out = ref;
    out.machine = std::move(machine);
    return out;
}

SetMachineCommand::SetMachineCommand(PlanDocument* document, MachineRef newRef, const QString& text,
                                     const QString& mergeKey, QUndoCommand* parent)
    : QUndoCommand(text, parent)
    , document_(document)
    , old_(document->machineRef())
    , new_(std::move(newRef))
    , mergeKey_(mergeKey) {
    setObsolete(sameRef(old_, new_));
}

void SetMachineCommand::undo() {
    document_->setMachineRef(old_);
}

void SetMachineCommand::redo() {
    document_->setMachineRef(new_);
}

int SetMachineCommand::id() const {
    return mergeKey_.isEmpty() ? undoId(UndoCommandId::NoMerge)
                               : undoId(UndoCommandId::ChangeMachineParameter);
}

bool SetMachineCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetMachineCommand*>(other);
    if (o->document_ != document_ || o->mergeKey_ != mergeKey_)
        return false;
    new_ = o->new_;
    return true;
}

} // namespace lpg::ui
