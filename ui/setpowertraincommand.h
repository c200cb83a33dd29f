#pragma once

#include "json/jsonvalue.h"

#include <QString>
#include <QUndoCommand>

namespace lpg::ui {

class PlanDocument;

//! Replaces the plan's "powertrain" and "compare" objects together (powertrain.md §6.1): adding
//! or removing the powertrain, a parameter edit, adding, duplicating, renaming or removing a
//! variant. The document recomputes on every redo and undo.
class SetPowertrainCommand : public QUndoCommand {
public:
    //! Edits with the same non-empty `mergeKey` (the variant and the parameter) merge.
    SetPowertrainCommand(PlanDocument* document, json::Value powertrain, json::Value compare,
                         const QString& text, const QString& mergeKey = {},
                         QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    PlanDocument* document_;
    json::Value oldPowertrain_, oldCompare_;
    json::Value newPowertrain_, newCompare_;
    QString mergeKey_;
};

} // namespace lpg::ui
