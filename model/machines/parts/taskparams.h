#pragma once

// The machine-specific keys of a task ("params" beyond the generic ones): how they are declared
// (TaskParamSpec) and read, and the plan-check messages that name a task and one of its keys.

#include "core/messages.h"
#include "machines/machine.h"
#include "plan/plan.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lpg::parts {

//! A number key of a task with its unit and range.
TaskParamSpec numberParam(std::string_view key, std::string_view unit, double min, double max,
                          bool minOpen, std::string_view help);
//! A string key of a task with its allowed values.
TaskParamSpec textParam(std::string_view key, std::vector<std::string_view> choices,
                        std::string_view help);
//! A bool key of a task.
TaskParamSpec boolParam(std::string_view key, std::string_view help);

//! One setting per task of the plan: `resolve(task, kind, setting)` fills it for the tasks whose
//! kind the plan's machine knows (the others keep a default Setting).
template <class Setting, class Resolve>
std::vector<Setting> resolveTasks(const Plan& plan, Resolve resolve) {
    std::vector<Setting> settings(plan.tasks.size());
    for (std::size_t i = 0; i < plan.tasks.size(); ++i)
        if (const TaskKind* kind = plan.machine.machine->findTaskKind(plan.tasks[i].name))
            resolve(plan.tasks[i], *kind, settings[i]);
    return settings;
}

//! The task "drive" moving DOF `dof` (travel) with the given keys.
TaskKind driveTask(int dof, std::vector<TaskParamSpec> params);
//! The task "wait": every DOF holds.
TaskKind waitTask();

//! A number / string / bool of a task's extra params, if present with that type.
std::optional<double> taskNumber(const Task& task, std::string_view key);
std::optional<std::string> taskString(const Task& task, std::string_view key);
std::optional<bool> taskBool(const Task& task, std::string_view key);

//! Adds a message "task N (name): TEXT" about `field`.
void taskMessage(Messages& out, Severity s, const Task& t, int index, const std::string& field,
                 const std::string& text, const char* code);

//! Adds the error "machine ID: TEXT" for parameter `key` (code "machine.range"); like the range
//! checks of Machine::validate it names the machine by its preset id, else its name.
void machineError(const Machine& m, Messages& out, const std::string& key, const std::string& text);

} // namespace lpg::parts
