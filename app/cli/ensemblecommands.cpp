// lpg-cli ensemble and merge (variability.md §4).

#include "common.h"

#include "core/numberformat.h"
#include "io/ensemblewriter.h"
#include "io/files.h"
#include "variability/ensemble.h"
#include "variability/variability.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <thread>

namespace lpg::cli {

const std::string* option(const Args& a, const char* name) {
    auto it = a.options.find(name);
    return it == a.options.end() ? nullptr : &it->second;
}

//! The output files of the command that are given: checked before anything is computed.
bool checkOutputs(const Args& a, std::initializer_list<const char*> names) {
    for (const char* n : names)
        if (const std::string* path = option(a, n)) {
            std::string error;
            if (!io::checkWritable(*path, error)) {
                std::cerr << "error: " << error << "\n";
                return false;
            }
        }
    return true;
}

namespace {

//! A whole number in [lo, hi] (an option's value), else nullopt.
std::optional<double> wholeNumber(const std::string& s, double lo, double hi) {
    double v = 0;
    if (!parseNumber(s, v) || v != std::floor(v) || v < lo || v > hi)
        return std::nullopt;
    return v;
}

//! Writes the summary, table, LDC and band files that are asked for.
int writeOutputs(const Args& a, const var::Ensemble& e, const char* summaryOption) {
    const std::pair<const char*, std::string (*)(const var::Ensemble&)> csvs[] = {
        {"--table", &io::ensembleTableCsv},
        {"--ldc", &io::ensembleLdcCsv},
        {"--bands", &io::ensembleBandsCsv}};
    std::vector<std::string> written;
    if (const std::string* path = option(a, summaryOption)) {
        if (!writeText(*path, json::write(var::ensembleJson(e))))
            return kIoError;
        written.push_back(*path);
    }
    for (const auto& [name, fn] : csvs)
        if (const std::string* path = option(a, name)) {
            if (!writeText(*path, fn(e)))
                return kIoError;
            written.push_back(*path);
        }
    if (!a.quiet)
        for (const std::string& w : written)
            std::cout << "wrote " << w << "\n";
    return kOk;
}

//! The statistics of the main keys as a table on stdout.
void printStats(const var::Ensemble& e) {
    const std::size_t ok = e.records.size() - e.failed();
    std::cout << "variants: " << e.records.size() << " of " << e.variants_total;
    if (e.shard)
        std::cout << " (shard " << e.shard->first << "/" << e.shard->second << ")";
    std::cout << ", failed " << e.failed() << ", seed " << e.settings.seed << ", operator "
              << e.settings.op << "\n";
    if (ok == 0)
        return;
    std::size_t width = 3;
    for (const std::string& k : e.keys)
        width = std::max(width, k.size());
    std::cout << std::left << std::setw(static_cast<int>(width)) << "key" << std::right;
    for (const char* h : {"mean", "p5", "p50", "p95"})
        std::cout << std::setw(14) << h;
    std::cout << "\n";
    for (std::size_t k = 0; k < e.keys.size(); ++k) {
        std::vector<double> column;
        for (const var::Record& r : e.records)
            if (r.error.empty())
                column.push_back(r.values[k]);
        const var::Stats s = var::statistics(column);
        if (s.n == 0)
            continue;
        std::cout << std::left << std::setw(static_cast<int>(width)) << e.keys[k] << std::right;
        for (double v : {s.mean, s.p5, s.p50, s.p95})
            std::cout << std::setw(14) << formatRoundedPoint(v, 6);
        std::cout << "\n";
    }
}

} // namespace

int cmdEnsemble(const Args& a) {
    if (a.positional.size() != 1)
        return usageError("ensemble needs exactly one PLAN");
    var::Overrides overrides;
    if (const std::string* s = option(a, "--seed")) {
        const auto v = wholeNumber(*s, 0, var::kMaxSeed);
        if (!v)
            return usageError("--seed needs a whole number in [0, 2^53], got '" + *s + "'");
        overrides.seed = static_cast<std::uint64_t>(*v);
    }
    if (const std::string* s = option(a, "--operator")) {
        if (!var::preset(*s))
            return usageError("--operator must be novice, average or expert, got '" + *s + "'");
        overrides.op = *s;
    }
    const std::string* emit = option(a, "--emit-variant");
    var::EnsembleOptions opt;
    if (emit) {
        if (!option(a, "--output"))
            return usageError("--emit-variant needs -o FILE.lpg.json");
        for (const char* n : {"--variants", "--shard", "--table", "--summary", "--ldc", "--bands"})
            if (option(a, n))
                return usageError(std::string("--emit-variant writes one plan; ") + n +
                                  " does not apply");
    } else {
        if (const std::string* n = option(a, "--variants")) {
            const auto v = wholeNumber(*n, 1, 1e9);
            if (!v)
                return usageError("--variants needs a whole number in [1, 1e9], got '" + *n + "'");
            overrides.variants = static_cast<std::uint64_t>(*v);
        }
        if (const std::string* s = option(a, "--shard")) {
            const auto slash = s->find('/');
            std::optional<double> k, m;
            if (slash != std::string::npos) {
                k = wholeNumber(s->substr(0, slash), 1, 1e9);
                m = wholeNumber(s->substr(slash + 1), 1, 1e9);
            }
            if (!k || !m)
                return usageError("--shard needs K/M with whole numbers, e.g. 3/10, got '" + *s +
                                  "'");
            if (*k > *m)
                return usageError("--shard K/M needs 1 ≤ K ≤ M, got '" + *s + "'");
            opt.shard_k = static_cast<int>(*k);
            opt.shard_m = static_cast<int>(*m);
        }
        if (const std::string* s = option(a, "--window")) {
            double w = 0;
            if (!parseNumber(*s, w) || !std::isfinite(w) || w <= 0 || w > 86400)
                return usageError("--window needs seconds in (0, 86400], got '" + *s + "'");
            opt.window_s = w;
        }
        if (option(a, "--output"))
            return usageError("ensemble writes --summary FILE.json and --table FILE.csv; -o is "
                              "for --emit-variant");
    }
    if (const std::string* s = option(a, "--threads")) {
        const auto t = wholeNumber(*s, 0, 1024);
        if (!t)
            return usageError("--threads needs a whole number in [0, 1024], got '" + *s + "'");
        opt.threads = static_cast<unsigned>(*t);
    }
    if (!checkOutputs(a, {"--output", "--summary", "--table", "--ldc", "--bands"}))
        return kIoError;

    Loaded l = loadPlan(a.positional[0]);
    if (l.exitCode != kOk)
        return l.exitCode;
    const Plan& plan = l.plan.plan;
    printMessages(l.plan.messages, true);
    Messages msgs;
    const var::Settings settings =
        var::resolve(plan.variability.isNull() ? nullptr : &plan.variability, overrides, msgs);
    if (!emit) {
        opt.powertrains = runVariants(a, plan, msgs);
        if (!overrides.variants &&
            !(plan.variability.isObject() && plan.variability.find("variants")))
            return usageError("ensemble needs --variants N (N ≥ 1, variant 0 is the nominal "
                              "plan), or \"variants\" in the plan's \"variability\"");
        opt.variants = settings.variants;
    }
    if (msgs.hasErrors()) {
        printMessages(msgs, a.quiet);
        std::cerr << countsLine(msgs) << "; no file was written\n";
        return kPlanError;
    }

    if (emit) {
        const auto v = wholeNumber(*emit, 0, 1e18);
        if (!v)
            return usageError("--emit-variant needs a variant number ≥ 0, got '" + *emit + "'");
        const std::optional<Plan> variant =
            var::emitVariant(plan, settings, static_cast<std::uint64_t>(*v), msgs);
        printMessages(msgs, a.quiet);
        if (!variant) {
            std::cerr << countsLine(msgs) << "; no file was written\n";
            return kPlanError;
        }
        std::string error;
        if (!io::savePlanFile(*option(a, "--output"), *variant, error)) {
            std::cerr << "error: " << error << "\n";
            return kIoError;
        }
        if (!a.quiet)
            std::cout << "wrote " << *option(a, "--output") << " (variant " << *emit << ", "
                      << variant->tasks.size() << " tasks)\n";
        return kOk;
    }

    const auto t0 = std::chrono::steady_clock::now();
    const var::Ensemble e = var::runEnsemble(plan, settings, opt, msgs);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (msgs.hasErrors()) {
        printMessages(msgs, a.quiet);
        std::cerr << countsLine(msgs) << "; no file was written\n";
        return kPlanError;
    }
    if (!e.records.empty() && e.failed() == e.records.size()) {
        std::cerr << "error: every variant failed; the first: variant " << e.records[0].variant
                  << ": " << e.records[0].error << "\nno file was written\n";
        return kPlanError;
    }
    if (!a.quiet) {
        printStats(e);
        std::cout << "computed " << e.records.size() << " variant(s) in "
                  << formatRoundedPoint(seconds, 3) << " s\n";
    }
    return writeOutputs(a, e, "--summary");
}

int cmdMerge(const Args& a) {
    if (a.positional.empty())
        return usageError("merge needs the partial summaries PART.json ... of one ensemble");
    if (!option(a, "--output"))
        return usageError("merge needs -o FILE.json");
    for (const char* n : {"--variants", "--shard", "--seed", "--operator", "--summary"})
        if (option(a, n))
            return usageError(std::string("merge takes the settings from its parts; ") + n +
                              " does not apply");
    if (!checkOutputs(a, {"--output", "--table", "--ldc", "--bands"}))
        return kIoError;
    std::vector<var::Ensemble> parts;
    Messages msgs;
    for (const std::string& path : a.positional) {
        std::string error;
        const auto text = io::readFile(path, error);
        if (!text) {
            std::cerr << "error: " << error << "\n";
            return kIoError;
        }
        const json::ParseResult r = json::parse(*text);
        if (!r) {
            std::cerr << "error: " << path << ": " << r.error->toString() << "\n";
            return kPlanError;
        }
        if (std::optional<var::Ensemble> e = var::ensembleFromJson(r.value, path, msgs))
            parts.push_back(std::move(*e));
    }
    std::optional<var::Ensemble> merged;
    if (!msgs.hasErrors())
        merged = var::mergeEnsembles(parts, a.positional, msgs);
    if (!merged) {
        printMessages(msgs, false);
        std::cerr << "no file was written\n";
        return kPlanError;
    }
    if (!a.quiet)
        printStats(*merged);
    return writeOutputs(a, *merged, "--output");
}

} // namespace lpg::cli
