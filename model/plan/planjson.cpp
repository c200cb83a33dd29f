#include "planjson.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/suggest.h"
#include "core/text.h"
#include "variability/variability.h"

#include <algorithm>
#include <cmath>

namespace lpg {

namespace {

constexpr std::string_view kTopKeys[] = {
    "format",       "version",       "name",       "machine",      "sample_interval_s",
    "default_ramp", "cycle_repeats", "dynamics",   "initial_pose", "task_list",
    "powertrain",   "compare",       "variability"};
constexpr std::string_view kTaskKeys[] = {"task", "task_repeats", "params"};

std::string taskPrefix(int index, const std::string& name) {
    return taskLabel(index, name.empty() ? std::string("?") : name) + ": ";
}

void planError(Messages& m, const std::string& field, const std::string& text, const char* code) {
    m.add({Severity::Error, text, -1, field, std::nullopt, code});
}

std::string gotText(const json::Value& v) {
    return json::describe(v);
}

} // namespace

const TaskValue* Task::findExtra(std::string_view key) const {
    for (const TaskParam& p : extra)
        if (p.key == key)
            return &p.value;
    return nullptr;
}

const PoseValue* Plan::findInitialPose(std::string_view dof) const {
    for (const PoseValue& p : initial_pose)
        if (p.dof == dof)
            return &p;
    return nullptr;
}

Task taskFromJson(const json::Value& value, int index, Messages& messages) {
    Task t;
    auto err = [&](const std::string& field, const std::string& text, const char* code) {
        messages.add(
            {Severity::Error, taskPrefix(index, t.name) + text, index, field, std::nullopt, code});
    };
    if (!value.isObject()) {
        err("",
            substitute(translate("Plan",
                                 "a task must be an object {\"task\": …, \"params\": {…}}, got %1"),
                       {json::typeName(value.type())}),
            "task.type");
        return t;
    }
    if (const json::Value* n = value.find("task"); n && n->isString())
        t.name = n->toString();
    else if (!n)
        err("task", translate("Plan", "\"task\" (the task name) is missing"), "task.missing");
    else
        err("task",
            substitute(translate("Plan", "\"task\" must be a string, got %1"), {gotText(*n)}),
            "task.type");

    bool paramsMisspelt = false; // an unknown key is a typo of "params": say so only once
    for (const auto& [k, v] : value.toObject()) {
        if (std::find(std::begin(kTaskKeys), std::end(kTaskKeys), k) == std::end(kTaskKeys)) {
            std::vector<std::string_view> cands(std::begin(kTaskKeys), std::end(kTaskKeys));
            cands.push_back("duration");
            paramsMisspelt = paramsMisspelt || closestMatch(k, cands) == "params";
            err(k,
                substitute(translate("Plan", "unknown key \"%1\"%2 (a task has \"task\", "
                                             "\"task_repeats\" and \"params\")"),
                           {k, didYouMean(k, cands)}),
                "task.unknown_key");
        }
    }
    if (const json::Value* r = value.find("task_repeats")) {
        if (!r->isNumber())
            err("task_repeats",
                substitute(translate("Plan", "\"task_repeats\" must be a whole number, got %1"),
                           {gotText(*r)}),
                "task.type");
        else if (r->toNumber() != std::floor(r->toNumber()) || r->toNumber() < 1 ||
                 r->toNumber() > 1e6)
            err("task_repeats",
                substitute(
                    translate("Plan",
                              "\"task_repeats\" must be a whole number in [1, 1000000], got %1"),
                    {gotText(*r)}),
                "task.range");
        else
            t.repeats = static_cast<int>(r->toNumber());
    }
    const json::Value* params = value.find("params");
    if (!params) {
        if (!paramsMisspelt)
            err("params", translate("Plan", "\"params\" is missing"), "task.missing");
        return t;
    }
    if (!params->isObject()) {
        err("params",
            substitute(translate("Plan", "\"params\" must be an object, got %1"),
                       {gotText(*params)}),
            "task.type");
        return t;
    }
    for (const auto& member : params->toObject()) {
        const std::string& k =
            member.first; // named, not a structured binding: lambdas below capture them
        const json::Value& v = member.second;
        auto number = [&](std::optional<double>& slot) {
            if (!v.isNumber())
                err(k,
                    substitute(translate("Plan", "\"%1\" must be a number, got %2"),
                               {k, gotText(v)}),
                    "task.type");
            else
                slot = v.toNumber();
        };
        if (k == "time_ini") {
            if (v.isNumber()) {
                t.start = StartMode::Absolute;
                t.time_ini_s = v.toNumber();
            } else if (const auto mode = v.isString() ? startModeOf(v.toString()) : std::nullopt) {
                t.start = *mode;
            } else {
                err(k,
                    substitute(translate("Plan",
                                         "\"time_ini\" must be a start time [s], \"append\" "
                                         "or \"simultan\", got %1"),
                               {gotText(v)}),
                    "task.type");
            }
        } else if (k == "duration") {
            number(t.duration_s);
        } else if (k == "value_ini") {
            number(t.value_ini);
        } else if (k == "value_fin") {
            number(t.value_fin);
        } else if (k == "velocity_max") {
            number(t.velocity_max);
        } else if (k == kRampKey) {
            number(t.ramp);
        } else if (k == "load") {
            number(t.load_kg);
        } else if (v.isNumber()) {
            t.extra.push_back({k, v.toNumber()});
        } else if (v.isString()) {
            t.extra.push_back({k, v.toString()});
        } else if (v.isBool()) {
            t.extra.push_back({k, v.toBool()});
        } else {
            err(k,
                substitute(
                    translate("Plan", "\"%1\" must be a number, a string or a boolean, got %2"),
                    {k, gotText(v)}),
                "task.type");
        }
    }
    return t;
}

Plan planFromJson(const json::Value& doc, const PresetCatalog& presets, Messages& messages) {
    Plan plan;
    if (!doc.isObject()) {
        planError(messages, "",
                  substitute(translate("Plan", "a plan must be a JSON object, got %1"),
                             {json::typeName(doc.type())}),
                  "plan.type");
        return plan;
    }
    const json::Value* format = doc.find("format");
    if (!format) {
        messages.add({Severity::Warning,
                      translate("Plan", "no \"format\" key: read as an lpg-plan, version 1"), -1,
                      "format", std::nullopt, "plan.format"});
    } else if (!format->isString() || format->toString() != kPlanFormat) {
        planError(messages, "format",
                  substitute(
                      translate("Plan", "not an LPG plan: \"format\" must be \"lpg-plan\", got %1"),
                      {gotText(*format)}),
                  "plan.format");
        return plan;
    }
    if (const json::Value* version = doc.find("version")) {
        if (!version->isNumber() || version->toNumber() != std::floor(version->toNumber())) {
            planError(messages, "version",
                      substitute(translate("Plan", "\"version\" must be a whole number, got %1"),
                                 {gotText(*version)}),
                      "plan.format");
        } else if (version->toNumber() > kPlanVersion) {
            planError(
                messages, "version",
                substitute(translate("Plan",
                                     "the plan was written by a newer LPG (format version %1); "
                                     "this LPG reads version %2"),
                           {gotText(*version), std::to_string(kPlanVersion)}),
                "plan.format");
            return plan;
        } else if (version->toNumber() < 1) {
            planError(
                messages, "version",
                substitute(translate("Plan", "\"version\" must be 1, got %1"), {gotText(*version)}),
                "plan.format");
        }
    }
    for (const auto& [k, v] : doc.toObject()) {
        if (std::find(std::begin(kTopKeys), std::end(kTopKeys), k) == std::end(kTopKeys))
            planError(messages, k,
                      substitute(translate("Plan", "unknown key \"%1\" in the plan%2"),
                                 {k, didYouMean(k, {std::begin(kTopKeys), std::end(kTopKeys)})}),
                      "plan.unknown_key");
    }
    auto number = [&](const char* key, auto& slot) {
        const json::Value* v = doc.find(key);
        if (!v)
            return;
        if (!v->isNumber())
            planError(messages, key,
                      substitute(translate("Plan", "\"%1\" must be a number, got %2"),
                                 {key, gotText(*v)}),
                      "plan.type");
        else
            slot = static_cast<std::remove_reference_t<decltype(slot)>>(v->toNumber());
    };
    if (const json::Value* n = doc.find("name")) {
        if (n->isString())
            plan.name = n->toString();
        else
            planError(
                messages, "name",
                substitute(translate("Plan", "\"name\" must be a string, got %1"), {gotText(*n)}),
                "plan.type");
    }
    number("sample_interval_s", plan.sample_interval_s);
    number("default_ramp", plan.default_ramp);
    if (const json::Value* c = doc.find("cycle_repeats")) {
        if (!c->isNumber() || c->toNumber() != std::floor(c->toNumber()) || c->toNumber() < 1 ||
            c->toNumber() > 1e6)
            planError(
                messages, "cycle_repeats",
                substitute(
                    translate("Plan",
                              "\"cycle_repeats\" must be a whole number in [1, 1000000], got %1"),
                    {gotText(*c)}),
                "plan.range");
        else
            plan.cycle_repeats = static_cast<int>(c->toNumber());
    }
    if (const json::Value* d = doc.find("dynamics")) {
        if (d->isString() && d->toString() == "quasi_static")
            plan.dynamics = Dynamics::QuasiStatic;
        else if (d->isString() && d->toString() == "rigid_body")
            plan.dynamics = Dynamics::RigidBody;
        else
            planError(
                messages, "dynamics",
                substitute(
                    translate("Plan",
                              "\"dynamics\" must be \"quasi_static\" or \"rigid_body\", got %1"),
                    {gotText(*d)}),
                "plan.type");
    }
    if (const json::Value* pose = doc.find("initial_pose")) {
        if (!pose->isObject()) {
            planError(messages, "initial_pose",
                      substitute(
                          translate("Plan",
                                    "\"initial_pose\" must be an object {\"boom\": 70, …}, got %1"),
                          {gotText(*pose)}),
                      "plan.type");
        } else {
            for (const auto& [k, v] : pose->toObject()) {
                if (!v.isNumber())
                    planError(messages, "initial_pose." + k,
                              substitute(
                                  translate("Plan", "initial_pose \"%1\" must be a number, got %2"),
                                  {k, gotText(v)}),
                              "plan.type");
                else
                    plan.initial_pose.push_back({k, v.toNumber()});
            }
        }
    }
    if (const json::Value* p = doc.find("powertrain")) {
        if (!p->isObject())
            planError(messages, "powertrain",
                      substitute(translate("Plan", "\"powertrain\" must be an object {\"supply\": "
                                                   "…, \"drive\": …}, got %1"),
                                 {gotText(*p)}),
                      "plan.type");
        else
            plan.powertrain = *p;
    }
    if (const json::Value* c = doc.find("compare")) {
        if (!c->isArray())
            planError(messages, "compare",
                      substitute(translate("Plan", "\"compare\" must be a list of variant "
                                                   "objects, got %1"),
                                 {gotText(*c)}),
                      "plan.type");
        else
            plan.compare = *c;
    }
    if (const json::Value* v = doc.find("variability")) {
        const std::size_t before = messages.count(Severity::Error);
        var::checkVariability(*v, messages);
        if (messages.count(Severity::Error) == before)
            plan.variability = *v;
    }
    if (const json::Value* m = doc.find("machine"))
        plan.machine = resolveMachine(*m, presets, messages);
    else
        planError(messages, "machine",
                  translate("Plan", "\"machine\" is missing: name a preset, e.g. \"machine\": "
                                    "{\"preset\": \"material_handler_35t\"}"),
                  "plan.missing");

    const json::Value* list = doc.find("task_list");
    if (!list) {
        // Not again when an unknown key already said "did you mean task_list".
        bool misspelt = false;
        for (const auto& member : doc.toObject())
            misspelt = misspelt || closestMatch(member.first, {std::begin(kTopKeys),
                                                               std::end(kTopKeys)}) == "task_list";
        if (!misspelt)
            planError(messages, "task_list", translate("Plan", "\"task_list\" is missing"),
                      "plan.missing");
        return plan;
    }
    if (!list->isArray()) {
        planError(messages, "task_list",
                  substitute(translate("Plan", "\"task_list\" must be a list of tasks, got %1"),
                             {gotText(*list)}),
                  "plan.type");
        return plan;
    }
    plan.tasks.reserve(list->toArray().size());
    int index = 0;
    for (const json::Value& tv : list->toArray())
        plan.tasks.push_back(taskFromJson(tv, index++, messages));
    return plan;
}

json::Value taskToJson(const Task& t) {
    json::Value o{json::Object{}};
    o.set("task", json::Value(t.name));
    if (t.repeats != 1)
        o.set("task_repeats", json::Value(static_cast<double>(t.repeats)));
    json::Value p{json::Object{}};
    if (t.start == StartMode::Absolute)
        p.set("time_ini", json::Value(t.time_ini_s));
    else
        p.set("time_ini", json::Value(std::string(startKeyword(t.start))));
    auto num = [&](std::string_view key, const std::optional<double>& v) {
        if (v)
            p.set(key, json::Value(*v));
    };
    num("duration", t.duration_s);
    num("value_ini", t.value_ini);
    num("value_fin", t.value_fin);
    num("velocity_max", t.velocity_max);
    num(kRampKey, t.ramp);
    num("load", t.load_kg);
    for (const TaskParam& e : t.extra)
        std::visit([&](const auto& v) { p.set(e.key, json::Value(v)); }, e.value);
    o.set("params", std::move(p));
    return o;
}

json::Value planToJson(const Plan& plan) {
    json::Value o{json::Object{}};
    o.set("format", json::Value(std::string(kPlanFormat)));
    o.set("version", json::Value(kPlanVersion));
    o.set("name", json::Value(plan.name));
    o.set("machine", machineRefToJson(plan.machine));
    o.set("sample_interval_s", json::Value(plan.sample_interval_s));
    o.set("default_ramp", json::Value(plan.default_ramp));
    o.set("cycle_repeats", json::Value(plan.cycle_repeats));
    if (plan.dynamics == Dynamics::RigidBody)
        o.set("dynamics", json::Value("rigid_body"));
    if (!plan.initial_pose.empty()) {
        json::Value pose{json::Object{}};
        for (const PoseValue& p : plan.initial_pose)
            pose.set(p.dof, json::Value(p.value));
        o.set("initial_pose", std::move(pose));
    }
    if (!plan.powertrain.isNull())
        o.set("powertrain", plan.powertrain);
    if (!plan.compare.isNull())
        o.set("compare", plan.compare);
    if (!plan.variability.isNull())
        o.set("variability", plan.variability);
    json::Array tasks;
    tasks.reserve(plan.tasks.size());
    for (const Task& t : plan.tasks)
        tasks.push_back(taskToJson(t));
    o.set("task_list", json::Value(std::move(tasks)));
    return o;
}

} // namespace lpg
