#include "machines/parts/taskparams.h"

#include "core/text.h"
#include "plan/plan.h"

#include <variant>

namespace lpg::parts {

TaskParamSpec numberParam(std::string_view key, std::string_view unit, double min, double max,
                          bool minOpen, std::string_view help) {
    return TaskParamSpec{key, TaskParamType::Number, unit, min, max, minOpen, {}, help};
}

TaskParamSpec textParam(std::string_view key, std::vector<std::string_view> choices,
                        std::string_view help) {
    return TaskParamSpec{key, TaskParamType::String, "", 0, 0, false, std::move(choices), help};
}

TaskParamSpec boolParam(std::string_view key, std::string_view help) {
    return TaskParamSpec{key, TaskParamType::Bool, "", 0, 0, false, {}, help};
}

TaskKind driveTask(int dof, std::vector<TaskParamSpec> params) {
    return {"drive", {},
            dof,     0,
            true,    std::move(params),
            "Drive", "Travel along x; value_ini/value_fin may be omitted (distance v·D·(1 − r))."};
}

TaskKind waitTask() {
    return {"wait", {}, -1, 0, false, {}, "Wait", "Hold every joint for the duration."};
}

std::optional<double> taskNumber(const Task& task, std::string_view key) {
    if (const TaskValue* v = task.findExtra(key); v && std::holds_alternative<double>(*v))
        return std::get<double>(*v);
    return std::nullopt;
}

std::optional<std::string> taskString(const Task& task, std::string_view key) {
    if (const TaskValue* v = task.findExtra(key); v && std::holds_alternative<std::string>(*v))
        return std::get<std::string>(*v);
    return std::nullopt;
}

std::optional<bool> taskBool(const Task& task, std::string_view key) {
    if (const TaskValue* v = task.findExtra(key); v && std::holds_alternative<bool>(*v))
        return std::get<bool>(*v);
    return std::nullopt;
}

void taskMessage(Messages& out, Severity s, const Task& t, int index, const std::string& field,
                 const std::string& text, const char* code) {
    out.add({s, taskLabel(index, t.name) + ": " + text, index, field, std::nullopt, code});
}

void machineError(const Machine& m, Messages& out, const std::string& key,
                  const std::string& text) {
    std::string field = "machine.";
    field.append(key);
    out.add(
        {Severity::Error,
         substitute(translate("Machine", "machine %1: %2"), {m.id.empty() ? m.name : m.id, text}),
         -1, field, std::nullopt, "machine.range"});
}

} // namespace lpg::parts
