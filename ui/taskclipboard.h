#pragma once

// Tasks on the clipboard and in drag-and-drop: as TSV (to and from a spreadsheet: one row per
// task, header-less, the editable columns of the plan table; the format is
// model/plan/tasktsv.h) and as JSON (an array of task objects exactly as in a plan's
// task_list). Here: the Qt side — MIME types, QString, task names by their translated labels.

#include "machines/machine.h"
#include "plan/plan.h"

#include <QString>
#include <QStringList>

#include <vector>

class QMimeData;

namespace lpg::ui {

//! A machine's task kind dragged from the working-task selector (payload: the task name).
inline constexpr char kTaskKindMimeType[] = "application/x-lpg-task-kind";
//! Tasks as a JSON array of task objects.
inline constexpr char kTasksMimeType[] = "application/x-lpg-tasks+json";

//! The TSV columns, in order (the editable plan-table columns).
QStringList tsvColumnNames();

//! One line per task: task, start, duration, value_ini, value_fin, velocity_max, ramp %, load,
//! repeats. Unset values are empty fields.
QString tasksToTsv(const std::vector<Task>& tasks);
//! A JSON array of task objects (taskToJson), as in a plan file.
QString tasksToJsonText(const std::vector<Task>& tasks);
//! Clipboard data carrying both forms (text/plain = TSV, JSON under kTasksMimeType and
//! application/json).
QMimeData* tasksToMimeData(const std::vector<Task>& tasks);

struct ParsedTasks {
    std::vector<Task> tasks;
    QStringList errors; //!< one line each; nothing should be pasted when not empty
    bool ok() const { return errors.isEmpty() && !tasks.empty(); }
};

//! Reads TSV rows. A task may be given by its name, an alias or its label ("Boom lift") on
//! `machine`; numbers in the C locale (a decimal comma is accepted when there is no point).
ParsedTasks tasksFromTsv(const QString& text, const Machine* machine);
//! Reads a JSON array of task objects, one task object, or a whole plan (its task_list).
ParsedTasks tasksFromJsonText(const QString& text);
//! Prefers LPG's JSON, then JSON text, then TSV.
ParsedTasks tasksFromMimeData(const QMimeData* data, const Machine* machine);

} // namespace lpg::ui
