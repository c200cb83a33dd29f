#include "io/fleetio.h"

#include "core/parallel.h"
#include "core/text.h"
#include "io/files.h"
#include "io/library.h"
#include "machines/machine.h"
#include "powertrain/powertrain.h"
#include "powertrain/powertrainjson.h"
#include "profile/compute.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <QByteArray>
#include <QDateTime>
#include <QTimeZone>

#include <filesystem>
#include <map>

namespace lpg::io {

fleet::Scenario loadScenarioFile(const std::string& path, Messages& messages) {
    std::string error;
    const auto text = readFile(path, error, 16u << 20);
    if (!text) {
        messages.add({Severity::Error, error, -1, "", std::nullopt, "io.read"});
        return {};
    }
    const json::ParseResult r = json::parse(*text);
    if (!r) {
        messages.add({Severity::Error, path + ": " + r.error->toString(), -1, "", std::nullopt,
                      "io.syntax"});
        return {};
    }
    Messages m;
    fleet::Scenario s = fleet::scenarioFromJson(r.value, m);
    for (Message msg : m.items()) {
        msg.text = path + ": " + msg.text;
        messages.add(std::move(msg));
    }
    return s;
}

fleet::Calendar scenarioCalendar(const fleet::Scenario& s, Messages& messages) {
    const QTimeZone tz(QByteArray::fromStdString(s.timezone));
    if (!tz.isValid()) {
        messages.add({Severity::Error,
                      substitute(translate("Fleet", "timezone: \"%1\" is not a known time zone "
                                                    "(an IANA id such as \"Europe/Berlin\" or "
                                                    "\"UTC\"; Debian's tzdata package provides "
                                                    "them)"),
                                 {s.timezone}),
                      -1, "timezone", std::nullopt, "fleet.timezone"});
        return {};
    }
    return fleet::makeCalendar(s.year, s.timezone, [&tz](std::int64_t utc) {
        return tz.offsetFromUtc(QDateTime::fromSecsSinceEpoch(utc, QTimeZone::utc()));
    });
}

namespace {

//! Where a class's plan entry is: a bundled example id, else a path relative to the scenario.
std::string resolvePlan(const std::string& plan, const std::string& baseDir) {
    namespace fs = std::filesystem;
    const bool looksLikePath = plan.find('/') != std::string::npos ||
                               (plan.size() > 5 && plan.compare(plan.size() - 5, 5, ".json") == 0);
    if (!looksLikePath) {
        const std::string example = examplePlanPath(plan);
        if (!example.empty())
            return example;
    }
    fs::path p(plan);
    if (p.is_relative() && !baseDir.empty())
        p = fs::path(baseDir) / p;
    return p.string();
}

void addPrefixed(Messages& into, const Messages& from, const std::string& prefix,
                 const std::string& field, bool errorsOnly) {
    for (Message m : from.items()) {
        if (errorsOnly && m.severity != Severity::Error)
            continue;
        m.text = prefix + ": " + m.text;
        m.field = m.field.empty() ? field : field + "." + m.field;
        m.task = -1;
        into.add(std::move(m));
    }
}

//! One plan with a class's powertrains.
struct Job {
    Plan plan;
    std::vector<pt::PowertrainConfig> variants;
    std::string prefix, field; //!< of the first (class, plan) that uses it
    Computation result;
};

} // namespace

std::vector<fleet::ClassInput> evaluateScenario(const fleet::Scenario& s,
                                                const std::string& baseDir, Messages& messages,
                                                unsigned threads, const FleetProgress& progress,
                                                const std::atomic<bool>* cancel) {
    Messages libraryMessages;
    const PresetCatalog presets = loadPresets(libraryMessages);
    const pt::PowertrainDefaults defaults = loadPowertrainDefaults(libraryMessages);
    if (libraryMessages.hasErrors()) {
        messages.append(libraryMessages);
        return {};
    }
    std::vector<Job> jobs;
    std::map<std::string, std::size_t> jobOfKey;
    // [class][plan] → job
    std::vector<std::vector<std::size_t>> jobOf(s.classes.size());
    bool failed = false;
    for (std::size_t ci = 0; ci < s.classes.size(); ++ci) {
        const fleet::FleetClass& c = s.classes[ci];
        for (std::size_t pi = 0; pi < c.plans.size(); ++pi) {
            const std::string field = c.id + ".plans[" + std::to_string(pi + 1) + "]";
            const std::string prefix =
                fleet::classLabel(c.id) + ", " +
                substitute(translate("Fleet", "plan \"%1\""), {c.plans[pi].plan});
            const std::string path = resolvePlan(c.plans[pi].plan, baseDir);
            std::error_code ec;
            if (!std::filesystem::exists(path, ec)) {
                messages.add(
                    {Severity::Error,
                     prefix + ": " +
                         substitute(translate("Fleet", "neither a bundled example (lpg-cli "
                                                       "examples lists them) nor a file (%1)"),
                                    {path}),
                     -1, field + ".plan", std::nullopt, "io.read"});
                failed = true;
                jobOf[ci].push_back(0);
                continue;
            }
            LoadedPlan loaded =
                loadPlanFile(path, presets, c.machine.isNull() ? nullptr : &c.machine);
            if (!loaded.ok() || !loaded.plan.machine.machine) {
                addPrefixed(messages, loaded.messages, prefix, field, true);
                failed = true;
                jobOf[ci].push_back(0);
                continue;
            }
            const std::string type(loaded.plan.machine.machine->type().id);
            const std::vector<ActuatorPort> ports = loaded.plan.machine.machine->actuators();
            std::vector<pt::PowertrainConfig> variants;
            std::string key = planText(loaded.plan);
            for (std::size_t j = 0; j < c.powertrains.size(); ++j) {
                const std::string ptKey = "powertrains[" + std::to_string(j + 1) + "]";
                Messages pm;
                std::vector<pt::PowertrainConfig> v =
                    pt::planVariants(&c.powertrains[j].powertrain, nullptr, type, defaults, pm);
                if (!v.empty()) {
                    v.front().id = ptKey;
                    pt::checkPowertrain(v.front(), ports, pm, ptKey);
                }
                const std::string ptPrefix = fleet::classLabel(c.id) + ", " + ptKey;
                addPrefixed(messages, pm, ptPrefix, c.id + "." + ptKey, true);
                if (pm.hasErrors() || v.empty()) {
                    failed = true;
                    continue;
                }
                if (c.powertrains[j].charging && v.front().drive != pt::Drive::Battery) {
                    messages.add({Severity::Error,
                                  ptPrefix + ", charging: " +
                                      translate("Fleet", "a charging window is only for battery "
                                                         "variants (drive \"battery\")"),
                                  -1, c.id + "." + ptKey + ".charging", std::nullopt,
                                  "fleet.charging"});
                    failed = true;
                }
                key += '\n';
                key += json::writeCompact(c.powertrains[j].powertrain);
                variants.push_back(std::move(v.front()));
            }
            auto [it, fresh] = jobOfKey.emplace(key, jobs.size());
            if (fresh)
                jobs.push_back({std::move(loaded.plan), std::move(variants), prefix, field, {}});
            jobOf[ci].push_back(it->second);
        }
    }
    if (failed)
        return {};
    std::atomic<std::size_t> done{0};
    ThreadPool pool(workerCount(jobs.size(), threads));
    pool.run(jobs.size(), [&](std::size_t i) {
        if (cancel && cancel->load())
            return;
        ComputeOptions opt;
        opt.keep_profile = false;
        opt.threads = 1;
        opt.powertrains = jobs[i].variants;
        jobs[i].result = compute(jobs[i].plan, opt);
        const std::size_t d = ++done;
        if (progress)
            progress(d, jobs.size());
    });
    if (cancel && cancel->load()) {
        messages.add({Severity::Error, translate("Fleet", "the computation was cancelled"), -1, "",
                      std::nullopt, "fleet.cancelled"});
        return {};
    }
    for (const Job& j : jobs) {
        addPrefixed(messages, j.result.messages, j.prefix, j.field, true);
        if (!j.result.ok() || j.result.powertrain.size() != j.variants.size())
            failed = true;
    }
    if (failed)
        return {};
    std::vector<fleet::ClassInput> inputs(s.classes.size());
    for (std::size_t ci = 0; ci < s.classes.size(); ++ci) {
        fleet::ClassInput& in = inputs[ci];
        for (std::size_t pi = 0; pi < jobOf[ci].size(); ++pi) {
            const Job& j = jobs[jobOf[ci][pi]];
            std::vector<fleet::Use> uses;
            for (const pt::VariantResult& r : j.result.powertrain)
                uses.push_back(fleet::useOf(r));
            in.use.push_back(std::move(uses));
            if (pi == 0)
                for (const pt::PowertrainConfig& v : j.variants)
                    in.battery.push_back(v.drive == pt::Drive::Battery);
        }
    }
    return inputs;
}

FleetRun runFleetFile(const std::string& path, unsigned threads, const FleetProgress& progress,
                      const std::atomic<bool>* cancel) {
    FleetRun run;
    run.scenario = loadScenarioFile(path, run.messages);
    if (run.messages.hasErrors())
        return run;
    Messages calendarMessages;
    run.calendar = scenarioCalendar(run.scenario, calendarMessages);
    for (Message m : calendarMessages.items()) {
        m.text = path + ": " + m.text;
        run.messages.add(std::move(m));
    }
    if (run.messages.hasErrors())
        return run;
    const std::string baseDir = std::filesystem::path(path).parent_path().string();
    run.inputs = evaluateScenario(run.scenario, baseDir, run.messages, threads, progress, cancel);
    if (run.messages.hasErrors())
        return run;
    run.result = fleet::computeFleet(run.scenario, run.inputs, run.calendar, run.messages);
    return run;
}

bool saveScenarioFile(const std::string& path, const fleet::Scenario& s, std::string& error) {
    return writeFileAtomically(path, json::write(fleet::scenarioToJson(s)) + "\n", error);
}

} // namespace lpg::io
