#include "settaskcommand.h"

#include "plandocument.h"
#include "undocommands.h"

#include <QCoreApplication>

namespace lpg::ui {

namespace {
bool sameTask(const Task& a, const Task& b) {
    auto sameExtra = [](const std::vector<TaskParam>& x, const std::vector<TaskParam>& y) {
        if (x.size() != y.size())
            return false;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (x[i].key != y[i].key || x[i].value != y[i].value)
                return false;
        return true;
    };
    return a.name == b.name && a.repeats == b.repeats && a.start == b.start &&
           a.time_ini_s == b.time_ini_s && a.duration_s == b.duration_s &&
           a.value_ini == b.value_ini && a.value_fin == b.value_fin &&
           a.velocity_max == b.velocity_max && a.ramp == b.ramp && a.load_kg == b.load_kg &&
           sameExtra(a.extra, b.extra);
}
} // namespace

QString taskFieldCommandText(TaskField field, int index) {
    const char* pattern = nullptr;
    switch (field) {
    case TaskField::Name:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change the kind of task %1");
        break;
    case TaskField::Start:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change the start of task %1");
        break;
    case TaskField::Duration:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change the duration of task %1");
        break;
    case TaskField::ValueIni:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change the start value of task %1");
        break;
    case TaskField::ValueFin:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change the end value of task %1");
        break;
    case TaskField::VelocityMax:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change the velocity of task %1");
        break;
    case TaskField::Ramp:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change the ramp of task %1");
        break;
    case TaskField::Load:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change the load of task %1");
        break;
    case TaskField::Repeats:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change the repeats of task %1");
        break;
    case TaskField::Whole:
        pattern = QT_TRANSLATE_NOOP("SetTaskCommand", "Change task %1");
        break;
    }
    return QCoreApplication::translate("SetTaskCommand", pattern).arg(index + 1);
}

SetTaskCommand::SetTaskCommand(PlanDocument* document, int index, Task newTask, TaskField field,
                               QUndoCommand* parent)
    : QUndoCommand(taskFieldCommandText(field, index), parent)
    , document_(document)
    , index_(index)
    , old_(document->task(index))
    , new_(std::move(newTask))
    , field_(field) {
    setObsolete(sameTask(old_, new_));
}

void SetTaskCommand::undo() {
    document_->setTask(index_, old_);
}

void SetTaskCommand::redo() {
    document_->setTask(index_, new_);
}

int SetTaskCommand::id() const {
    return field_ == TaskField::Whole ? undoId(UndoCommandId::NoMerge)
                                      : undoId(UndoCommandId::ChangeTaskField);
}

bool SetTaskCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const SetTaskCommand*>(other);
    if (o->document_ != document_ || o->index_ != index_ || o->field_ != field_)
        return false;
    new_ = o->new_;
    setObsolete(sameTask(old_, new_)); // edited back to where it started
    return true;
}

} // namespace lpg::ui
