#include "planvalidator.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/suggest.h"
#include "core/text.h"

#include <algorithm>
#include <cmath>

namespace lpg {

namespace {

struct TaskChecker {
    Messages& out;
    const Task& task;
    int index;
    //! Keys that an unknown parameter of this task is a likely typo of ("duraton" → "duration").
    //! A missing required key listed here is not reported again: the unknown-parameter message
    //! already says what to fix.
    std::vector<std::string> misspelt = {};

    bool isMisspelt(std::string_view key) const {
        return std::find(misspelt.begin(), misspelt.end(), key) != misspelt.end();
    }

    void error(const std::string& field, const std::string& text, const char* code) {
        out.add({Severity::Error, taskLabel(index, task.name) + ": " + text, index, field,
                 std::nullopt, code});
    }
    void warning(const std::string& field, const std::string& text, const char* code) {
        out.add({Severity::Warning, taskLabel(index, task.name) + ": " + text, index, field,
                 std::nullopt, code});
    }

    //! A required or optional number with a range. `positive`: > 0, else ≥ 0 when `nonNegative`.
    void positive(std::string_view key, const std::optional<double>& v, bool required,
                  std::string_view unit) {
        if (!v) {
            if (required && !isMisspelt(key))
                error(std::string(key), substitute(translate("Plan", "\"%1\" is missing"), {key}),
                      "task.missing");
            return;
        }
        if (!std::isfinite(*v) || *v <= 0)
            error(std::string(key),
                  substitute(translate("Plan", "\"%1\" must be > 0 %2, got %3"),
                             {key, unit, formatNumber(*v)}),
                  "task.range");
        else if (*v > 1e7)
            error(std::string(key),
                  substitute(translate("Plan", "\"%1\" must be at most 1e7 %2, got %3"),
                             {key, unit, formatNumber(*v)}),
                  "task.range");
    }

    void finite(std::string_view key, const std::optional<double>& v, bool required) {
        if (!v) {
            if (required && !isMisspelt(key))
                error(std::string(key), substitute(translate("Plan", "\"%1\" is missing"), {key}),
                      "task.missing");
            return;
        }
        if (!std::isfinite(*v) || std::fabs(*v) > 1e7)
            error(std::string(key),
                  substitute(
                      translate("Plan",
                                "\"%1\" must be a finite number of at most 1e7 in size, got %2"),
                      {key, formatNumber(*v)}),
                  "task.range");
    }

    void notAllowed(std::string_view key, bool present) {
        if (present)
            error(
                std::string(key),
                substitute(translate("Plan", "\"%1\" is not a parameter of %2"), {key, task.name}),
                "task.unknown_key");
    }
};

} // namespace

Messages validatePlan(const Plan& plan) {
    Messages out;
    auto planError = [&](const std::string& field, const std::string& text, const char* code) {
        out.add({Severity::Error, text, -1, field, std::nullopt, code});
    };
    if (!std::isfinite(plan.sample_interval_s) || plan.sample_interval_s < 1e-4 ||
        plan.sample_interval_s > 1)
        planError(
            "sample_interval_s",
            substitute(translate("Plan", "\"sample_interval_s\" must be in [0.0001, 1] s, got %1"),
                       {formatNumber(plan.sample_interval_s)}),
            "plan.range");
    if (!std::isfinite(plan.default_ramp) || plan.default_ramp <= 0 || plan.default_ramp > 0.5)
        planError("default_ramp",
                  substitute(translate("Plan", "\"default_ramp\" must be in (0, 0.5], got %1"),
                             {formatNumber(plan.default_ramp)}),
                  "plan.range");
    if (plan.cycle_repeats < 1 || plan.cycle_repeats > 1'000'000)
        planError("cycle_repeats",
                  substitute(
                      translate("Plan",
                                "\"cycle_repeats\" must be a whole number in [1, 1000000], got %1"),
                      {std::to_string(plan.cycle_repeats)}),
                  "plan.range");
    if (plan.tasks.empty())
        planError("task_list", translate("Plan", "\"task_list\" is empty: add at least one task"),
                  "plan.empty");
    if (plan.tasks.size() > kMaxTasks)
        planError("task_list",
                  substitute(translate("Plan", "the plan has %1 tasks; at most %2 are supported"),
                             {std::to_string(plan.tasks.size()), std::to_string(kMaxTasks)}),
                  "plan.too_many");

    const Machine* machine = plan.machine.machine.get();
    if (!machine) {
        planError("machine", translate("Plan", "the plan has no valid machine"), "plan.machine");
        return out;
    }
    for (const PoseValue& p : plan.initial_pose) {
        const int dof = machine->findDof(p.dof);
        if (dof < 0) {
            std::vector<std::string_view> ids;
            std::string list;
            for (const DofInfo& d : machine->dofs()) {
                ids.push_back(d.id);
                list += (list.empty() ? "" : ", ") + std::string(d.id);
            }
            planError("initial_pose." + p.dof,
                      substitute(
                          translate("Plan",
                                    "initial_pose: \"%1\" is not a joint of the %2%3 (joints: %4)"),
                          {p.dof, machine->type().name, didYouMean(p.dof, ids), list}),
                      "plan.unknown_key");
        } else if (!std::isfinite(p.value) || std::fabs(p.value) > 1e7) {
            planError("initial_pose." + p.dof,
                      substitute(translate("Plan", "initial_pose \"%1\" must be finite, got %2"),
                                 {p.dof, formatNumber(p.value)}),
                      "plan.range");
        }
    }
    if (plan.tasks.size() > kMaxTasks)
        return out;

    std::vector<std::string_view> taskNames;
    for (const TaskKind& k : machine->taskKinds()) {
        taskNames.push_back(k.name);
        for (const auto& a : k.aliases)
            taskNames.push_back(a);
    }
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
        const Task& t = plan.tasks[i];
        TaskChecker c{out, t, static_cast<int>(i)};
        const TaskKind* kind = machine->findTaskKind(t.name);
        if (!kind) {
            if (!t.name.empty())
                c.error("task",
                        substitute(translate("Plan", "unknown task \"%1\" for the %2%3"),
                                   {t.name, machine->type().name, didYouMean(t.name, taskNames)}),
                        "task.unknown");
            continue;
        }
        std::vector<std::string_view> paramKeys(std::begin(kCommonParamKeys),
                                                std::end(kCommonParamKeys));
        for (const TaskParamSpec& s : kind->params)
            paramKeys.push_back(s.key);
        for (const ContextKey& ck : machine->contextKeys())
            paramKeys.push_back(ck.key);
        auto isKnownExtra = [&](const std::string& key) {
            return std::any_of(kind->params.begin(), kind->params.end(),
                               [&](const TaskParamSpec& s) { return s.key == key; }) ||
                   std::any_of(machine->contextKeys().begin(), machine->contextKeys().end(),
                               [&](const ContextKey& ck) { return ck.key == key; });
        };
        for (const TaskParam& e : t.extra)
            if (!isKnownExtra(e.key))
                if (std::string m = closestMatch(e.key, paramKeys); !m.empty())
                    c.misspelt.push_back(std::move(m));
        if (t.repeats < 1)
            c.error("task_repeats",
                    substitute(translate("Plan", "\"task_repeats\" must be ≥ 1, got %1"),
                               {std::to_string(t.repeats)}),
                    "task.range");
        if (t.start == StartMode::Absolute &&
            (!std::isfinite(t.time_ini_s) || t.time_ini_s < 0 || t.time_ini_s > 1e7))
            c.error("time_ini",
                    substitute(translate("Plan", "\"time_ini\" must be a start time ≥ 0 s, got %1"),
                               {formatNumber(t.time_ini_s)}),
                    "task.range");
        c.positive("duration", t.duration_s, true, "s");
        if (t.load_kg && (!std::isfinite(*t.load_kg) || *t.load_kg < 0 || *t.load_kg > 1e7))
            c.error("load",
                    substitute(translate("Plan", "\"load\" must be a mass in [0, 1e7] kg, got %1"),
                               {formatNumber(*t.load_kg)}),
                    "task.range");
        if (kind->dof < 0) {
            c.notAllowed("value_ini", t.value_ini.has_value());
            c.notAllowed("value_fin", t.value_fin.has_value());
            c.notAllowed("velocity_max", t.velocity_max.has_value());
            c.notAllowed(kRampKey, t.ramp.has_value());
        } else {
            const DofInfo& dof = machine->dofs()[static_cast<std::size_t>(kind->dof)];
            const std::string rateUnit(dofUnit(dof.kind, 1));
            c.positive("velocity_max", t.velocity_max, true, rateUnit);
            const bool valuesRequired = !kind->values_optional;
            if (kind->values_optional && (t.value_ini.has_value() != t.value_fin.has_value()))
                c.error(t.value_ini ? "value_fin" : "value_ini",
                        translate("Plan",
                                  "give both \"value_ini\" and \"value_fin\", or neither "
                                  "(then the distance is velocity_max·duration·(1 − ramp))"),
                        "task.missing");
            c.finite("value_ini", t.value_ini, valuesRequired);
            c.finite("value_fin", t.value_fin, valuesRequired);
            if (t.ramp && (!std::isfinite(*t.ramp) || *t.ramp <= 0 || *t.ramp > 0.5))
                c.error(std::string(kRampKey),
                        substitute(translate("Plan", "\"ramp %\" must be in (0, 0.5], got %1"),
                                   {formatNumber(*t.ramp)}),
                        "task.range");
            if (t.value_ini && t.value_fin && std::isfinite(*t.value_ini) &&
                std::isfinite(*t.value_fin) && kind->direction != 0) {
                const double s = *t.value_fin - *t.value_ini;
                if (s * kind->direction < 0)
                    c.warning(
                        "value_fin",
                        substitute(translate("Plan", "%1 from %2 %3 to %4 %3 moves the other way; "
                                                     "the values decide the direction"),
                                   {t.name, formatNumber(*t.value_ini), dofUnit(dof.kind),
                                    formatNumber(*t.value_fin)}),
                        "task.direction");
            }
        }
        for (const TaskParam& e : t.extra) {
            const TaskParamSpec* spec = nullptr;
            for (const TaskParamSpec& s : kind->params)
                if (s.key == e.key)
                    spec = &s;
            bool isContext = false;
            for (const ContextKey& ck : machine->contextKeys())
                isContext = isContext || ck.key == e.key;
            if (isContext) {
                if (!std::holds_alternative<double>(e.value))
                    c.error(e.key,
                            substitute(translate("Plan", "\"%1\" must be a number [deg]"), {e.key}),
                            "task.type");
                continue;
            }
            if (!spec) {
                c.error(e.key,
                        substitute(translate("Plan", "unknown parameter \"%1\"%2"),
                                   {e.key, didYouMean(e.key, paramKeys)}),
                        "task.unknown_key");
                continue;
            }
            switch (spec->type) {
            case TaskParamType::Number: {
                const double* v = std::get_if<double>(&e.value);
                if (!v) {
                    c.error(e.key,
                            substitute(translate("Plan", "\"%1\" must be a number"), {e.key}),
                            "task.type");
                } else if (!std::isfinite(*v) ||
                           (spec->min_open ? *v <= spec->min : *v < spec->min) || *v > spec->max) {
                    ParamSpec range;
                    range.min = spec->min;
                    range.max = spec->max;
                    range.min_open = spec->min_open;
                    c.error(e.key,
                            substitute(translate("Plan", "\"%1\" must be in %2 %3, got %4"),
                                       {e.key, range.rangeText(), spec->unit, formatNumber(*v)}),
                            "task.range");
                }
                break;
            }
            case TaskParamType::String: {
                const std::string* v = std::get_if<std::string>(&e.value);
                if (!v) {
                    c.error(e.key,
                            substitute(translate("Plan", "\"%1\" must be a string"), {e.key}),
                            "task.type");
                } else if (!spec->choices.empty() &&
                           std::find(spec->choices.begin(), spec->choices.end(), *v) ==
                               spec->choices.end()) {
                    std::string list;
                    for (const auto& ch : spec->choices)
                        list += (list.empty() ? "" : ", ") + std::string(ch);
                    c.error(e.key,
                            substitute(translate("Plan", "\"%1\" must be one of %2, got \"%3\"%4"),
                                       {e.key, list, *v, didYouMean(*v, spec->choices)}),
                            "task.range");
                }
                break;
            }
            case TaskParamType::Bool:
                if (!std::holds_alternative<bool>(e.value))
                    c.error(e.key,
                            substitute(translate("Plan", "\"%1\" must be true or false"), {e.key}),
                            "task.type");
                break;
            }
        }
    }
    // Machine-specific checks of each task (known task kinds only).
    for (std::size_t i = 0; i < plan.tasks.size(); ++i)
        if (machine->findTaskKind(plan.tasks[i].name))
            machine->validateTask(plan.tasks[i], static_cast<int>(i), out);
    return out;
}

} // namespace lpg
