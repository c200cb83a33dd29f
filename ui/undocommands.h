#pragma once

// The one list of merge ids of LPG's undo commands (Tiled's undocommands.h). Commands with the
// same id() may merge (QUndoCommand::mergeWith); each command decides which of its kind it
// absorbs (the same task field, the same machine parameter …).

namespace lpg::ui {

enum class UndoCommandId : int {
    NoMerge = -1,
    ChangeTaskField = 1,       //!< SetTaskCommand: the same field of the same task
    ChangeMachineParameter,    //!< SetMachineCommand: the same parameter (or box cell)
    ChangePowertrainParameter, //!< SetPowertrainCommand: the same parameter of the same variant
    ChangeVariability,         //!< SetVariabilityCommand: the same ensemble setting
};

inline constexpr int undoId(UndoCommandId id) {
    return static_cast<int>(id);
}

} // namespace lpg::ui
