#pragma once

// Tasks as TSV, the spreadsheet form of the clipboard: one row per task, header-less, the
// editable columns of the plan table (task, time_ini, duration, value_ini, value_fin,
// velocity_max, ramp %, load, task_repeats), unset values as empty fields.

#include "plan/plan.h"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace lpg {

//! The TSV columns, in order (the keys of the plan file).
inline constexpr std::string_view kTsvColumns[] = {"task",      "time_ini",  "duration",
                                                   "value_ini", "value_fin", "velocity_max",
                                                   "ramp %",    "load",      "task_repeats"};

//! One line per task, each ending in '\n'. Numbers in their shortest round-trip form with the
//! message decimal mark (formatNumber), the start as "append", "simultan" or a number.
std::string formatTasksTsv(const std::vector<Task>& tasks);

struct TsvTasks {
    std::vector<Task> tasks;
    std::vector<std::string> errors; //!< one line each; nothing should be pasted when not empty
    bool ok() const { return errors.empty() && !tasks.empty(); }
};

//! Canonical task name for a row's first field (a name, alias or label, trimmed); empty when
//! the machine has no such task.
using TaskNameResolver = std::function<std::string(const std::string& field)>;

//! Reads TSV rows (lines end in "\n" or "\r\n"; empty lines and a header row copied along from a
//! spreadsheet are skipped). Numbers in the C locale; a decimal comma is accepted when a number
//! has no point. Without a resolver the task name is taken as written.
TsvTasks parseTasksTsv(std::string_view text, const TaskNameResolver& resolve = {});

} // namespace lpg
