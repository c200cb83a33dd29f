#pragma once

#include "plandocument.h"

#include <QUndoCommand>

namespace lpg::ui {

//! Replaces the plan's settings (Edit → Plan Settings…): name, Δt, default ramp, cycle
//! repeats, dynamics, initial pose.
class SetSettingsCommand : public QUndoCommand {
public:
    SetSettingsCommand(PlanDocument* document, PlanSettings settings,
                       QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;

private:
    PlanDocument* document_;
    PlanSettings old_;
    PlanSettings new_;
};

} // namespace lpg::ui
