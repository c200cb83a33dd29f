#pragma once

#include "json/jsonvalue.h"

#include <QString>
#include <QUndoCommand>

namespace lpg::ui {

class PlanDocument;

//! Replaces the plan's "variability" object (variability.md §1): an ensemble setting of the
//! ensemble panel. Consecutive edits of the same setting (`mergeKey`) merge into one command.
class SetVariabilityCommand : public QUndoCommand {
public:
    SetVariabilityCommand(PlanDocument* document, json::Value variability, const QString& text,
                          const QString& mergeKey = {}, QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    PlanDocument* document_;
    json::Value old_, new_;
    QString mergeKey_;
};

} // namespace lpg::ui
