#include "setsettingscommand.h"

#include <QCoreApplication>

namespace lpg::ui {

SetSettingsCommand::SetSettingsCommand(PlanDocument* document, PlanSettings settings,
                                       QUndoCommand* parent)
    : QUndoCommand(QCoreApplication::translate("SetSettingsCommand", "Change the plan settings"),
                   parent)
    , document_(document)
    , old_(document->plan().settings())
    , new_(std::move(settings)) {
    setObsolete(old_ == new_);
}

void SetSettingsCommand::undo() {
    document_->setSettings(old_);
}

void SetSettingsCommand::redo() {
    document_->setSettings(new_);
}

} // namespace lpg::ui
