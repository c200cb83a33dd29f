// lpg-cli compare (measurements.md §2, §4): a computed plan beside a measured log.

#include "common.h"

#include "core/memory.h"
#include "core/numberformat.h"
#include "io/files.h"
#include "io/library.h"
#include "machines/machine.h"
#include "measure/compare.h"
#include "measure/derive.h"
#include "measure/logmap.h"
#include "measure/logreader.h"
#include "profile/compute.h"
#include "profile/profile.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace lpg::cli {

namespace {

//! Reads a mapping file; errors are printed. nullopt on failure, with `exit` kIoError for a file
//! that cannot be read and kPlanError for a bad mapping.
std::optional<meas::LogMap> loadMap(const std::string& path, int& exit) {
    std::string error;
    const auto text = io::readFile(path, error, 4u << 20);
    if (!text) {
        std::cerr << "error: " << error << "\n";
        exit = kIoError;
        return std::nullopt;
    }
    exit = kPlanError;
    const json::ParseResult r = json::parse(*text);
    if (!r) {
        std::cerr << "error: " << path << ": " << r.error->toString() << "\n";
        return std::nullopt;
    }
    Messages m;
    meas::LogMap map = meas::logMapFromJson(r.value, m);
    for (const Message& msg : m.items())
        std::cerr << "error: " << path << ": " << msg.text << "\n";
    if (m.hasErrors())
        return std::nullopt;
    exit = kOk;
    return map;
}

bool optionNumber(const Args& a, const char* name, double lo, double hi, std::optional<double>& out,
                  int& exit) {
    const std::string* v = option(a, name);
    if (!v)
        return true;
    double x = 0;
    if (!parseNumber(*v, x) || !std::isfinite(x) || x < lo || x > hi) {
        exit = usageError(std::string(name) + " needs a number of seconds in [" + formatNumber(lo) +
                          ", " + formatNumber(hi) + "], got '" + *v + "'");
        return false;
    }
    out = x;
    return true;
}

} // namespace

int cmdCompare(const Args& a) {
    if (a.positional.size() != 2)
        return usageError("compare needs a PLAN and a LOG");
    const std::string* mapPath = option(a, "--map");
    if (!mapPath)
        return usageError("compare needs --map FILE.lpg-map.json");
    meas::CompareOptions opt;
    int exit = kOk;
    std::optional<double> maxLag, lag;
    if (!optionNumber(a, "--max-lag", 0, 3600, maxLag, exit) ||
        !optionNumber(a, "--lag", -3600, 3600, lag, exit))
        return exit;
    if (maxLag && lag)
        return usageError("--max-lag and --lag exclude each other");
    if (maxLag)
        opt.max_lag_s = *maxLag;
    opt.lag_s = lag;
    if (const std::string* v = option(a, "--align"))
        opt.align = *v;
    if (!checkOutputs(a, {"--summary", "--csv"}))
        return kIoError;
    // The profile, the log's columns and their resampled copies are fresh heap: on huge pages
    // they cost a few faults instead of tens of thousands (before any thread starts).
    useHugePageHeap(std::size_t{512} << 20);
    std::optional<meas::LogMap> map = loadMap(*mapPath, exit);
    if (!map)
        return exit;
    Loaded l = loadPlan(a.positional[0]);
    if (l.exitCode != kOk)
        return l.exitCode;
    const Plan& plan = l.plan.plan;
    ComputeOptions copt;
    copt.keep_profile = true;
    const Computation c = compute(plan, copt);
    if (!c.ok()) {
        printMessages(c.messages, false);
        std::cerr << countsLine(c.messages) << "; no file was written\n";
        return kPlanError;
    }
    Messages m;
    meas::resolveUnits(
        *map,
        [&](const std::string& channel) -> std::optional<std::string> {
            const int i = c.profile.find(channel);
            if (i < 0)
                return std::nullopt;
            return c.profile.layout.specs[static_cast<std::size_t>(i)].unit;
        },
        m);
    // A unit that does not fit or an unknown channel key: the mapping file's error.
    if (m.hasErrors()) {
        for (const Message& msg : m.items())
            std::cerr << "error: " << *mapPath << ": " << msg.text << "\n";
        std::cerr << countsLine(m) << "; no file was written\n";
        return kPlanError;
    }
    {
        const meas::Log log = meas::readLog(a.positional[1], *map, m);
        if (!m.hasErrors()) {
            const meas::Comparison cmp = meas::compareLog(c.profile, log, *map, opt, m);
            if (!m.hasErrors()) {
                const std::string planName = a.positional[0];
                const std::string logName = a.positional[1];
                if (const std::string* path = option(a, "--summary"))
                    if (!writeText(*path,
                                   json::write(meas::comparisonJson(cmp, planName, logName)) +
                                       "\n"))
                        return kIoError;
                if (const std::string* path = option(a, "--csv"))
                    if (!writeText(*path, meas::comparisonCsv(cmp)))
                        return kIoError;
                if (!a.quiet) {
                    std::cout << "lag: " << formatRounded(cmp.lag_s, 6) << " s, window "
                              << formatRounded(cmp.t0, 6) << " … " << formatRounded(cmp.t1, 6)
                              << " s, " << cmp.gaps.size() << " gap(s)\n";
                    std::cout << std::left << std::setw(28) << "channel" << std::right
                              << std::setw(12) << "rmse" << std::setw(12) << "nrmse"
                              << std::setw(10) << "r" << std::setw(12) << "bias" << std::setw(14)
                              << "energy err"
                              << "\n";
                    for (const meas::ChannelMetrics& x : cmp.channels)
                        std::cout << std::left << std::setw(28) << x.channel << std::right
                                  << std::setw(12) << formatRounded(x.rmse, 4) << std::setw(12)
                                  << formatRounded(x.nrmse, 4) << std::setw(10)
                                  << formatRounded(x.r, 4) << std::setw(12)
                                  << formatRounded(x.bias, 4) << std::setw(14)
                                  << (x.energy_error
                                          ? formatRounded(*x.energy_error * 100, 4) + " %"
                                          : std::string("–"))
                                  << "\n";
                }
                return kOk;
            }
        }
    }
    printMessages(m, false);
    std::cerr << countsLine(m) << "; no file was written\n";
    const bool ioError = !m.items().empty() && m.items().front().code == "io.read";
    return ioError ? kIoError : kPlanError;
}

int cmdDerive(const Args& a) {
    if (a.positional.size() != 1)
        return usageError("derive needs exactly one LOG");
    const std::string* mapPath = option(a, "--map");
    const std::string* machineArg = option(a, "--machine");
    const std::string* out = option(a, "--output");
    if (!mapPath || !machineArg || !out)
        return usageError("derive needs --map FILE.lpg-map.json, --machine PRESET|FILE and "
                          "-o PLAN.lpg.json");
    meas::DeriveOptions opt;
    opt.relative = option(a, "--relative") != nullptr;
    if (const std::string* v = option(a, "--dt")) {
        if (!parseNumber(*v, opt.dt) || !(opt.dt >= 1e-4 && opt.dt <= 1))
            return usageError("--dt needs a number of seconds in [0.0001, 1], got '" + *v + "'");
    }
    if (!checkOutputs(a, {"--output"}))
        return kIoError;
    useHugePageHeap(std::size_t{512} << 20);
    int exit = kOk;
    std::optional<meas::LogMap> map = loadMap(*mapPath, exit);
    if (!map)
        return exit;
    Messages m;
    const PresetCatalog presets = io::loadPresets(m);
    MachineRef machine;
    std::error_code ec;
    if (std::filesystem::exists(*machineArg, ec)) {
        machine.machine = io::loadMachineFile(*machineArg, m);
    } else {
        json::Value ref{json::Object{}};
        ref.set("preset", *machineArg);
        machine = resolveMachine(ref, presets, m);
    }
    if (m.hasErrors() || !machine.machine) {
        printMessages(m, false);
        return kPlanError;
    }
    const ChannelLayout layout = channelLayout(*machine.machine);
    meas::resolveUnits(
        *map,
        [&](const std::string& channel) -> std::optional<std::string> {
            const int i = layout.find(channel);
            if (i < 0)
                return std::nullopt;
            return layout.specs[static_cast<std::size_t>(i)].unit;
        },
        m);
    if (!m.hasErrors()) {
        const meas::Log log = meas::readLog(a.positional[0], *map, m);
        if (!m.hasErrors()) {
            const meas::Derivation d = meas::derivePlan(log, *map, machine, opt, m);
            printMessages(m, a.quiet);
            if (m.hasErrors()) {
                std::cerr << countsLine(m) << "; no file was written\n";
                return kPlanError;
            }
            std::string error;
            if (!io::savePlanFile(*out, d.plan, error)) {
                std::cerr << "error: " << error << "\n";
                return kIoError;
            }
            if (!a.quiet) {
                std::cout << "derived " << d.plan.tasks.size() << " task(s) from " << log.rows()
                          << " rows\n";
                std::cout << std::left << std::setw(12) << "joint" << std::setw(26) << "channel"
                          << std::right << std::setw(9) << "motions" << std::setw(12) << "rmse"
                          << "\n";
                for (const meas::DerivedJoint& j : d.joints)
                    std::cout << std::left << std::setw(12) << j.dof << std::setw(26) << j.channel
                              << std::right << std::setw(9) << j.motions << std::setw(12)
                              << formatRounded(j.rmse, 4) << "\n";
            }
            return kOk;
        }
    }
    printMessages(m, false);
    std::cerr << countsLine(m) << "; no file was written\n";
    const bool ioError = !m.items().empty() && m.items().front().code == "io.read";
    return ioError ? kIoError : kPlanError;
}

} // namespace lpg::cli
