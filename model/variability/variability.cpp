#include "variability/variability.h"

#include "core/numberformat.h"
#include "core/suggest.h"
#include "core/text.h"
#include "machines/machine.h"
#include "schedule/scheduler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace lpg::var {

namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;

constexpr std::array<std::string_view, 3> kPresetNames = {"novice", "average", "expert"};

Settings presetValues(std::string_view name) {
    Settings s;
    s.op = std::string(name);
    if (name == "novice") {
        s.speed_median = 0.75, s.speed_sigma = 0.15, s.pause_mean_s = 1.0, s.payload_cv = 0.15;
        s.position_sigma_deg = 2.0, s.position_sigma_m = 0.05;
    } else if (name == "expert") {
        s.speed_median = 1.00, s.speed_sigma = 0.05, s.pause_mean_s = 0.2, s.payload_cv = 0.05;
        s.position_sigma_deg = 0.5, s.position_sigma_m = 0.01;
    } // average: the defaults of Settings
    return s;
}

std::string gotText(const json::Value& v) {
    return json::describe(v);
}

void error(Messages& m, const std::string& field, const std::string& text, const char* code) {
    m.add({Severity::Error, text, -1, field, std::nullopt, code});
}

//! One numeric member: where it lives, its range and which Settings member it sets.
struct NumberKey {
    std::string_view group; //!< "" = top level, else the object ("speed")
    std::string_view key;   //!< "median"
    double lo, hi;
    bool loOpen;
    double Settings::*member;
};

constexpr NumberKey kNumbers[] = {
    {"speed", "median", 0, 3, true, &Settings::speed_median},
    {"speed", "sigma", 0, 1, false, &Settings::speed_sigma},
    {"", "operator_sigma", 0, 1, false, &Settings::operator_sigma},
    {"pause", "mean_s", 0, 60, false, &Settings::pause_mean_s},
    {"payload", "cv", 0, 1, false, &Settings::payload_cv},
    {"position", "sigma_deg", 0, 10, false, &Settings::position_sigma_deg},
    {"position", "sigma_m", 0, 1, false, &Settings::position_sigma_m},
};

constexpr std::string_view kGroups[] = {"speed", "pause", "payload", "position"};

std::string fieldName(std::string_view group, std::string_view key) {
    std::string f = "variability.";
    if (!group.empty())
        f += std::string(group) + ".";
    return f + std::string(key);
}

//! Checks one number and, if `out` is given and the value is valid, stores it.
void readNumber(const NumberKey& k, const json::Value& v, Messages& m, Settings* out) {
    const std::string field = fieldName(k.group, k.key);
    if (!v.isNumber()) {
        error(m, field,
              substitute(translate("Variability", "%1 must be a number, got %2"),
                         {field, gotText(v)}),
              "variability.type");
        return;
    }
    const double x = v.toNumber();
    const bool ok = std::isfinite(x) && (k.loOpen ? x > k.lo : x >= k.lo) && x <= k.hi;
    if (!ok) {
        error(m, field,
              substitute(translate("Variability", "%1 must be in %2%3, %4], got %5"),
                         {field, k.loOpen ? "(" : "[", formatNumber(k.lo), formatNumber(k.hi),
                          formatNumber(x)}),
              "variability.range");
        return;
    }
    if (out)
        out->*(k.member) = x;
}

//! Walks a "variability" object; with `out`, applies every valid value to it.
void walk(const json::Value& value, Messages& m, Settings* out) {
    if (!value.isObject()) {
        error(
            m, "variability",
            substitute(translate("Variability", "\"variability\" must be an object {\"operator\": "
                                                "\"average\", …}, got %1"),
                       {gotText(value)}),
            "variability.type");
        return;
    }
    std::vector<std::string_view> topKeys = {"operator", "seed", "variants", "operator_sigma"};
    topKeys.insert(topKeys.end(), std::begin(kGroups), std::end(kGroups));
    for (const auto& [key, v] : value.toObject()) {
        if (key == "operator") {
            if (!v.isString() || !preset(v.toString()))
                error(
                    m, "variability.operator",
                    substitute(translate("Variability", "variability.operator must be \"novice\", "
                                                        "\"average\" or \"expert\", got %1"),
                               {gotText(v)}),
                    "variability.operator");
            continue;
        }
        if (key == "seed") {
            const bool ok = v.isNumber() && v.toNumber() >= 0 && v.toNumber() <= kMaxSeed &&
                            v.toNumber() == std::floor(v.toNumber());
            if (!ok)
                error(m, "variability.seed",
                      substitute(translate("Variability",
                                           "variability.seed must be a whole number in [0, "
                                           "2^53], got %1"),
                                 {gotText(v)}),
                      "variability.range");
            else if (out)
                out->seed = static_cast<std::uint64_t>(v.toNumber());
            continue;
        }
        if (key == "variants") {
            const bool ok = v.isNumber() && v.toNumber() >= 1 && v.toNumber() <= kMaxPlanVariants &&
                            v.toNumber() == std::floor(v.toNumber());
            if (!ok)
                error(m, "variability.variants",
                      substitute(translate("Variability",
                                           "variability.variants must be a whole number in [1, "
                                           "%1], got %2"),
                                 {formatNumber(kMaxPlanVariants), gotText(v)}),
                      "variability.range");
            else if (out)
                out->variants = static_cast<std::uint64_t>(v.toNumber());
            continue;
        }
        if (key == "operator_sigma") {
            readNumber(kNumbers[2], v, m, out);
            continue;
        }
        const bool isGroup =
            std::find(std::begin(kGroups), std::end(kGroups), key) != std::end(kGroups);
        if (!isGroup) {
            error(m, "variability." + key,
                  substitute(translate("Variability", "unknown key %1%2"),
                             {"variability." + key, didYouMean(key, topKeys)}),
                  "variability.unknown");
            continue;
        }
        if (!v.isObject()) {
            error(m, "variability." + key,
                  substitute(translate("Variability", "variability.%1 must be an object, got %2"),
                             {key, gotText(v)}),
                  "variability.type");
            continue;
        }
        std::vector<std::string_view> members;
        for (const NumberKey& k : kNumbers)
            if (k.group == key)
                members.push_back(k.key);
        for (const auto& [member, mv] : v.toObject()) {
            const NumberKey* found = nullptr;
            for (const NumberKey& k : kNumbers)
                if (k.group == key && k.key == member)
                    found = &k;
            if (!found) {
                error(m, fieldName(key, member),
                      substitute(translate("Variability", "unknown key %1%2"),
                                 {fieldName(key, member), didYouMean(member, members)}),
                      "variability.unknown");
                continue;
            }
            readNumber(*found, mv, m, out);
        }
    }
}

} // namespace

std::span<const std::string_view> presetNames() {
    return kPresetNames;
}

std::optional<Settings> preset(std::string_view name) {
    if (std::find(kPresetNames.begin(), kPresetNames.end(), name) == kPresetNames.end())
        return std::nullopt;
    return presetValues(name);
}

void checkVariability(const json::Value& value, Messages& messages) {
    walk(value, messages, nullptr);
}

Settings resolve(const json::Value* planValue, const Overrides& overrides, Messages& messages) {
    std::string name = "average";
    if (planValue && planValue->isObject())
        if (const json::Value* op = planValue->find("operator"); op && op->isString())
            name = op->toString();
    if (overrides.op)
        name = *overrides.op;
    std::optional<Settings> s = preset(name);
    if (!s) {
        error(messages, "variability.operator",
              substitute(translate("Variability", "unknown operator preset \"%1\"; available: "
                                                  "novice, average, expert"),
                         {name}),
              "variability.operator");
        return presetValues("average");
    }
    if (planValue) {
        walk(*planValue, messages, &*s);
        s->op = name; // "operator" itself is not a value walk() sets
    }
    if (overrides.seed)
        s->seed = *overrides.seed;
    if (overrides.variants)
        s->variants = *overrides.variants;
    return *s;
}

json::Value toPlanJson(const Settings& s) {
    const Settings base = presetValues(s.op);
    json::Value o{json::Object{}};
    o.set("operator", s.op);
    o.set("seed", static_cast<double>(s.seed));
    o.set("variants", static_cast<double>(s.variants));
    for (const NumberKey& k : kNumbers) {
        const double v = s.*(k.member);
        if (v == base.*(k.member))
            continue;
        if (k.group.empty()) {
            o.set(k.key, v);
            continue;
        }
        json::Value* group = o.find(k.group);
        if (!group) {
            o.set(k.group, json::Value{json::Object{}});
            group = o.find(k.group);
        }
        group->set(k.key, v);
    }
    return o;
}

json::Value toJson(const Settings& s) {
    json::Value o{json::Object{}};
    o.set("operator", s.op);
    o.set("seed", static_cast<double>(s.seed));
    o.set("variants", static_cast<double>(s.variants));
    o.set("speed", json::Value{json::Object{{"median", s.speed_median}, {"sigma", s.speed_sigma}}});
    o.set("operator_sigma", s.operator_sigma);
    o.set("pause", json::Value{json::Object{{"mean_s", s.pause_mean_s}}});
    o.set("payload", json::Value{json::Object{{"cv", s.payload_cv}}});
    o.set("position", json::Value{json::Object{{"sigma_deg", s.position_sigma_deg},
                                               {"sigma_m", s.position_sigma_m}}});
    return o;
}

// --- generator ------------------------------------------------------------------------------

std::uint64_t Generator::mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

Generator::Generator(std::uint64_t seed, std::uint64_t variant)
    : state_(mix(seed + (variant + 1) * kGolden)) {}

double Generator::uniform() {
    state_ += kGolden;
    return static_cast<double>(mix(state_) >> 11) * 0x1.0p-53;
}

double Generator::normal() {
    const double u1 = uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// --- derivation -----------------------------------------------------------------------------

namespace {

//! One task instance of the expansion with its draws applied.
struct Instance {
    Task task;            //!< varied copy (repeats 1)
    StartMode mode;       //!< the plan task's start mode (copy 1) or "follows" (copy ≥ 2)
    bool follows = false; //!< copy k ≥ 2: starts where copy k − 1 ends
    int planTask = 0;     //!< index into the plan's tasks
    int cycle = 0;
    double pause_s = 0; //!< wait before the instance (append copy 1 only)
    double offset = 0;  //!< position offset d of this instance's value_fin [plan unit]
};

} // namespace

DerivedVariant deriveVariant(const Plan& nominal, const Schedule& nominalSchedule,
                             const Settings& settings, std::uint64_t v) {
    DerivedVariant out;
    const Machine& machine = *nominal.machine.machine;
    const auto dofs = machine.dofs();
    Generator g(settings.seed, v);
    const bool varied = v > 0;
    if (varied)
        out.operator_factor = std::exp(settings.operator_sigma * g.normal());

    // 1. Draw for every instance, in the scheduler's order (cycle, task, copy).
    std::vector<Instance> inst;
    std::size_t perCycle = 0;
    for (const Task& t : nominal.tasks)
        perCycle += static_cast<std::size_t>(t.repeats);
    inst.reserve(perCycle * static_cast<std::size_t>(nominal.cycle_repeats));
    std::vector<int> taskDof(nominal.tasks.size(), -1);
    for (std::size_t i = 0; i < nominal.tasks.size(); ++i)
        if (const TaskKind* kind = machine.findTaskKind(nominal.tasks[i].name))
            taskDof[i] = kind->dof;
    for (int c = 0; c < nominal.cycle_repeats; ++c) {
        for (std::size_t i = 0; i < nominal.tasks.size(); ++i) {
            const Task& t = nominal.tasks[i];
            const int dof = taskDof[i];
            for (int k = 0; k < t.repeats; ++k) {
                Instance in;
                in.task = t;
                in.task.repeats = 1;
                in.mode = t.start;
                in.follows = k > 0;
                in.planTask = static_cast<int>(i);
                in.cycle = c;
                if (varied) {
                    const double ns = g.normal();
                    const double up = g.uniform();
                    const double nl = g.normal();
                    const double nx = g.normal();
                    const double f = settings.speed_median * out.operator_factor *
                                     std::exp(settings.speed_sigma * ns);
                    if (in.task.duration_s)
                        *in.task.duration_s /= f;
                    if (in.task.velocity_max)
                        *in.task.velocity_max *= f;
                    if (k == 0 && t.start == StartMode::Append)
                        in.pause_s = -settings.pause_mean_s * std::log(1.0 - up);
                    if (in.task.load_kg && *in.task.load_kg > 0)
                        *in.task.load_kg *= std::clamp(1.0 + settings.payload_cv * nl, 0.5, 1.5);
                    if (dof >= 0) {
                        const DofKind kind = dofs[static_cast<std::size_t>(dof)].kind;
                        if (kind == DofKind::Angle)
                            in.offset = settings.position_sigma_deg * nx;
                        else if (kind == DofKind::Length)
                            in.offset = settings.position_sigma_m * nx;
                    }
                }
                inst.push_back(std::move(in));
            }
        }
    }

    // 2. Position offsets along each joint in the nominal schedule's time order: an instance's
    //    d moves its value_fin and the value_ini of the next instance with values on that joint.
    if (varied) {
        std::vector<std::vector<std::size_t>> byDof(dofs.size());
        for (std::size_t n = 0; n < inst.size(); ++n)
            if (const int d = taskDof[static_cast<std::size_t>(inst[n].planTask)]; d >= 0)
                byDof[static_cast<std::size_t>(d)].push_back(n);
        for (auto& list : byDof) {
            std::stable_sort(list.begin(), list.end(), [&](std::size_t a, std::size_t b) {
                return nominalSchedule.instances[a].start_s < nominalSchedule.instances[b].start_s;
            });
            double pending = 0;
            for (std::size_t n : list) {
                Task& t = inst[n].task;
                if (!t.value_ini && !t.value_fin)
                    continue; // a drive by distance: no offset, the pending d passes on
                if (t.value_ini)
                    *t.value_ini += pending;
                if (t.value_fin)
                    *t.value_fin += inst[n].offset;
                pending = inst[n].offset;
            }
        }
    }

    // 3. Effective durations of the varied instances (the scheduler's own step 1).
    Plan& p = out.plan;
    p.settings() = nominal.settings();
    p.cycle_repeats = 1;
    p.machine = nominal.machine;
    p.powertrain = nominal.powertrain;
    p.compare = nominal.compare;
    p.tasks.reserve(inst.size());
    for (const Instance& in : inst)
        p.tasks.push_back(in.task);
    const std::vector<ScheduledTask> motions = scheduleTaskMotions(p);

    // 4. Starts: cycle c + 1 begins at the latest end of cycle c; the pauses become waits.
    std::vector<Task> tasks;
    tasks.reserve(inst.size() + (varied ? inst.size() : 0));
    double latestEnd = 0, cycleStart = 0, prevFirstStart = 0, prevCopyEnd = 0;
    int cycle = -1;
    for (std::size_t n = 0; n < inst.size(); ++n) {
        Instance& in = inst[n];
        if (in.cycle != cycle) {
            cycle = in.cycle;
            cycleStart = latestEnd;
            prevFirstStart = cycleStart;
        }
        double start = 0;
        if (in.follows) {
            start = prevCopyEnd;
        } else {
            switch (in.mode) {
            case StartMode::Append:
                if (in.pause_s > 0) {
                    Task wait;
                    wait.name = "wait";
                    wait.duration_s = in.pause_s;
                    tasks.push_back(std::move(wait));
                    latestEnd += in.pause_s;
                    ++out.pauses;
                }
                start = latestEnd;
                break;
            case StartMode::Simultaneous:
                start = prevFirstStart;
                break;
            case StartMode::Absolute:
                start = cycleStart + in.task.time_ini_s;
                break;
            }
            prevFirstStart = start;
        }
        const double end = start + motions[n].duration_s;
        prevCopyEnd = end;
        latestEnd = std::max(latestEnd, end);
        Task t = std::move(in.task);
        if (in.follows || in.mode != StartMode::Append) {
            t.start = StartMode::Absolute;
            t.time_ini_s = start;
        }
        tasks.push_back(std::move(t));
    }
    p.tasks = std::move(tasks);
    return out;
}

} // namespace lpg::var
