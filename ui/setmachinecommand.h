#pragma once

#include "machines/machinejson.h"

#include <QString>
#include <QUndoCommand>

namespace lpg::ui {

class PlanDocument;

//! Replaces the plan's machine (a parameter edit, a new machine type, scaling, reset). The
//! machine is immutable and shared, so old and new are just two pointers (copy-on-write).
class SetMachineCommand : public QUndoCommand {
public:
    //! Edits with the same non-empty `mergeKey` (e.g. the parameter key) merge.
    SetMachineCommand(PlanDocument* document, MachineRef newRef, const QString& text,
                      const QString& mergeKey = {}, QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    PlanDocument* document_;
    MachineRef old_;
    MachineRef new_;
    QString mergeKey_;
};

//! A copy of `ref` whose machine is `machine` (preset, scale and base unchanged).
MachineRef withMachine(const MachineRef& ref, std::shared_ptr<const Machine> machine);

} // namespace lpg::ui
