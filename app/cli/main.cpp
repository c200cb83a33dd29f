// lpg-cli — LPG's headless runner: plan in, CSV out.

#include "core/memory.h"
#include "core/messages.h"
#include "core/numberformat.h"
#include "io/csvwriter.h"
#include "io/files.h"
#include "io/library.h"
#include "io/summarywriter.h"
#include "machines/machinejson.h"
#include "plan/planjson.h"
#include "plan/planvalidator.h"
#include "powertrain/nrtc.h"
#include "profile/compute.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include "common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#ifndef LPG_VERSION
#define LPG_VERSION "0.0.0"
#endif

namespace lpg::cli {

// --help, in two parts around the id of the default example (io::defaultExampleId()).
const char* kUsageText = R"(Usage: lpg-cli COMMAND [ARGUMENTS] [OPTIONS]

LPG — Load Profile Generator for non-road mobile machinery (headless runner).

Commands:
  run PLAN [--csv FILE] [--summary FILE] [--dt S] [--repeat N] [--locale de]
          [--powertrain SUPPLY:DRIVE|FILE.json|none]... [--sankey FILE] [--nrtc FILE]
        Compute the plan; print the plan check and a summary; optionally write the
        time-series CSV (model.md §8 columns) and the summary (CSV, or JSON if FILE
        ends in .json). With a powertrain (the plan's "powertrain"/"compare", or
        --powertrain) also the fuel, battery or hydrogen per hour and per shift.
  check PLAN
        Print every adjustment, warning and error of the plan.
  import LISTING --machine PRESET -o PLAN
        Convert a paper listing (Python literal 'task_list = [ {...}, ... ]') to a plan file.
  scale PRESET --mass KG -o MACHINE
        Derive a machine from a preset for a new operating mass (model.md §5).
  format PLAN [-o OUT]
        Rewrite a plan in canonical form (to stdout without -o).
  presets
        List the machine presets.
  examples
        List the bundled example plans.
  ensemble PLAN --variants N [--seed S] [--operator novice|average|expert]
          [--shard K/M] [--table FILE.csv] [--summary FILE.json] [--ldc FILE.csv]
          [--bands FILE.csv] [--window S] [--threads T] [--powertrain ...]
        N operator variants of the plan (variability.md; variant 0 is the nominal
        plan): per-variant records, P5/P50/P95 statistics, the load-duration curve
        and time bands. --shard K/M computes the variants v with v mod M = K-1 and
        writes a partial summary for merge.
  ensemble PLAN --emit-variant V -o FILE.lpg.json [--seed S] [--operator X]
        Write variant V as an ordinary plan (cycles and copies expanded).
  merge PART.json... -o FILE.json [--table FILE.csv] [--ldc FILE.csv] [--bands FILE.csv]
        Combine the partial summaries of one sharded ensemble.
  compare PLAN LOG --map MAP.lpg-map.json [--align CHANNEL] [--max-lag S | --lag S]
          [--summary FILE.json] [--csv FILE.csv]
        Compare the plan with a measured log (measurements.md): the log mapped onto
        LPG's channels, resampled onto the plan's dt, aligned by the lag that maximises
        the correlation of the reference channel (or --lag), and per channel rmse, mae,
        bias, nrmse, r, r2, energies and peaks; --csv writes the aligned series.
  derive LOG --map MAP.lpg-map.json --machine PRESET|FILE [--relative] [--dt S]
          -o PLAN.lpg.json
        Turn a measured log into a plan: every moving stretch of each mapped joint
        becomes a trapezoid task fitted to the log (absolute starts, or with
        --relative "append"/"simultan" and wait tasks); prints the fit RMSE per joint.
  fleet SCENARIO [--summary FILE.json|FILE.csv] [--hourly FILE.csv]
          [--by class|category|carrier] [--threads T]
        A region's fleet (a *.lpg-fleet.json file or the id of a bundled scenario,
        e.g. example_region; fleet.md): every class's plans computed
        with its powertrains; print the annual table (fuel l and TWh, grid TWh, H2 t
        and TWh, CO2 t, operating hours, peak MW per carrier); write the summary and
        the hourly load curve of the year in local time (MW per carrier; --by adds
        one column per class or category and carrier).

PLAN is a *.lpg.json file or the id of a bundled example (e.g. )";
const char* kUsageTextAfterExample = R"().

Options:
  --csv FILE      write the time series to FILE (written atomically; never partial)
  --summary FILE  write the summary: per actuator, per task (energy ledger), per plan
  --mass KG       operating mass for scale
  --dt S          sample interval in seconds (1e-4 … 1), overrides the plan
  --repeat N      number of cycles, overrides the plan's cycle_repeats
  --locale de     CSV with ';' separator and decimal comma (German spreadsheets)
  --powertrain X  a powertrain variant instead of the plan's: SUPPLY:DRIVE (e.g.
                  load_sensing:diesel, electro_hydraulic:battery; repeatable, the first is
                  the reference), a variant file FILE.json, or none (actuator level only)
  --sankey FILE   write the energy flows of every variant (JSON, kWh per cycle)
  --nrtc FILE     write the NRTC-like normalised cycle of the first engine variant (CSV)
  -o, --output F  output file of import/format
  --machine ID    machine preset for import
  -q, --quiet     print errors only
  -h, --help      show this help
  --version       show the version

Exit status: 0 ok (warnings allowed), 1 the plan has errors (nothing written),
             2 bad command line, 3 a file could not be read or written.
)";

int usageError(const std::string& why) {
    std::cerr << "lpg-cli: " << why << "\n(try 'lpg-cli --help')\n";
    return kUsage;
}

std::optional<Args> parseArgs(int argc, char** argv, int& exitCode) {
    Args a;
    static const std::vector<std::string> withValue = {
        "--csv",      "--summary", "--dt",           "--repeat",     "--locale", "-o",
        "--output",   "--machine", "--mass",         "--powertrain", "--sankey", "--nrtc",
        "--variants", "--seed",    "--operator",     "--shard",      "--table",  "--ldc",
        "--bands",    "--window",  "--emit-variant", "--threads",    "--hourly", "--by",
        "--map",      "--align",   "--max-lag",      "--lag"};
    for (int i = 1; i < argc; ++i) {
        std::string s = argv[i];
        if (s == "-h" || s == "--help") {
            std::cout << kUsageText << io::defaultExampleId() << kUsageTextAfterExample;
            exitCode = kOk;
            return std::nullopt;
        }
        if (s == "--version") {
            std::cout << "lpg-cli " << LPG_VERSION << "\n";
            exitCode = kOk;
            return std::nullopt;
        }
        if (s == "--relative") { // derive: a flag without a value
            a.options[s] = "1";
            continue;
        }
        if (s == "-q" || s == "--quiet") {
            a.quiet = true;
            continue;
        }
        if (s.size() > 1 && s[0] == '-') {
            std::string value;
            const auto eq = s.find('=');
            if (eq != std::string::npos) {
                value = s.substr(eq + 1);
                s = s.substr(0, eq);
            }
            if (std::find(withValue.begin(), withValue.end(), s) == withValue.end()) {
                exitCode = usageError("unknown option '" + s + "'");
                return std::nullopt;
            }
            if (eq == std::string::npos) {
                if (i + 1 >= argc) {
                    exitCode = usageError("option '" + s + "' needs a value");
                    return std::nullopt;
                }
                value = argv[++i];
            }
            if (s == "-o")
                s = "--output";
            if (s == "--powertrain")
                a.powertrains.push_back(value);
            a.options[s] = value;
            continue;
        }
        if (a.command.empty())
            a.command = s;
        else
            a.positional.push_back(s);
    }
    if (a.command.empty()) {
        exitCode = usageError("no command given");
        return std::nullopt;
    }
    return a;
}

void printMessages(const Messages& m, bool quiet) {
    for (const Message& msg : m.items()) {
        if (quiet && msg.severity != Severity::Error)
            continue;
        std::ostream& os = msg.severity == Severity::Error ? std::cerr : std::cout;
        os << severityName(msg.severity) << ": " << msg.text << "\n";
    }
}

std::string countsLine(const Messages& m) {
    return std::to_string(m.count(Severity::Adjustment)) + " adjustment(s), " +
           std::to_string(m.count(Severity::Warning)) + " warning(s), " +
           std::to_string(m.count(Severity::Error)) + " error(s)";
}

//! Resolves PLAN: an existing file, or the id of a bundled example.
std::string resolvePlanPath(const std::string& arg) {
    std::error_code ec;
    if (std::filesystem::exists(arg, ec))
        return arg;
    const std::string example = io::examplePlanPath(arg);
    return example.empty() ? arg : example;
}

//! The messages of a plan that failed to load, plus the plan check's findings on the parts that
//! did load, so that one run reports every problem. Findings about a task or plan field that
//! already has a load error are left out (they would only repeat it, e.g. as "is missing").
Messages withPlanCheck(const io::LoadedPlan& loaded) {
    Messages all = loaded.messages;
    if (!loaded.plan.machine.machine)
        return all;
    std::set<int> badTasks;
    std::set<std::string> badFields;
    for (const Message& m : loaded.messages.items()) {
        if (m.severity != Severity::Error)
            continue;
        if (m.code == "io.read" || m.code == "io.syntax" || m.code == "listing.syntax" ||
            m.code == "listing.shape" || m.code == "plan.format")
            return all; // nothing (trustworthy) was read
        if (m.task >= 0)
            badTasks.insert(m.task);
        else
            badFields.insert(m.field);
    }
    const Messages check = validatePlan(loaded.plan);
    for (const Message& m : check.items()) {
        if (m.task >= 0 ? badTasks.count(m.task) > 0 : badFields.count(m.field) > 0)
            continue;
        all.add(m);
    }
    return all;
}

//! Loads presets and the plan; prints errors. exitCode != 0 on failure.
Loaded loadPlan(const std::string& arg) {
    Loaded l;
    Messages presetMessages;
    l.presets = io::loadPresets(presetMessages);
    if (presetMessages.hasErrors()) {
        printMessages(presetMessages, false);
        l.exitCode = kIoError;
        return l;
    }
    const std::string path = resolvePlanPath(arg);
    l.plan = io::loadPlanFile(path, l.presets);
    if (!l.plan.ok()) {
        printMessages(withPlanCheck(l.plan), false);
        const bool io =
            !l.plan.messages.items().empty() && l.plan.messages.items().front().code == "io.read";
        l.exitCode = io ? kIoError : kPlanError;
    }
    return l;
}

bool parseNumber(const std::string& s, double& out) {
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end && *end == '\0' && !s.empty();
}

void printScheduleSummary(const Plan& plan, const Computation& c) {
    const Schedule& s = c.schedule;
    std::cout << "plan: " << plan.name << "\n";
    std::cout << "machine: " << plan.machine.machine->id << " ("
              << plan.machine.machine->type().name << ")\n";
    std::cout << "cycle time: " << formatRounded(s.cycle_time_s, 6) << " s, " << s.cycles
              << " cycle(s), "
              << "end " << formatRounded(s.end_time_s, 6) << " s, " << s.samples << " samples at "
              << formatNumber(s.dt) << " s\n";
    std::cout << "tasks (cycle 1):\n";
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
        const Task& t = plan.tasks[i];
        const ScheduledTask& st = s.tasks[i];
        std::cout << "  " << (i + 1) << " " << t.name << ": " << formatRounded(st.first_start_s)
                  << " s → " << formatRounded(st.last_end_s) << " s (duration "
                  << formatRounded(st.duration_s) << " s";
        if (st.dof >= 0 && st.motion.profile.velocity > 0)
            std::cout << ", v " << formatRounded(st.motion.profile.velocity) << ", ramp "
                      << formatRounded(st.motion.profile.rampFraction(), 4);
        if (t.repeats > 1)
            std::cout << ", ×" << t.repeats;
        std::cout << ")\n";
    }
}

//! The powertrain variants of a run: --powertrain replaces the plan's "powertrain"/"compare".
//! Errors go to `msgs`.
std::vector<pt::PowertrainConfig> runVariants(const Args& a, const Plan& plan, Messages& msgs) {
    const pt::PowertrainDefaults defaults = io::loadPowertrainDefaults(msgs);
    const std::string type(plan.machine.machine->type().id);
    std::vector<pt::PowertrainConfig> variants;
    if (!a.powertrains.empty()) {
        for (const std::string& w : a.powertrains) {
            if (w == "none") {
                if (a.powertrains.size() > 1)
                    msgs.add({Severity::Error,
                              "--powertrain none cannot be combined with other variants", -1,
                              "powertrain", std::nullopt, "powertrain.combination"});
                return {};
            }
            pt::PowertrainConfig c;
            if (w.size() > 5 && w.compare(w.size() - 5, 5, ".json") == 0) {
                std::string error;
                const auto text = io::readFile(w, error);
                if (!text) {
                    msgs.add({Severity::Error, error, -1, "powertrain", std::nullopt, "io.read"});
                    continue;
                }
                const json::ParseResult r = json::parse(*text);
                if (!r) {
                    msgs.add({Severity::Error, w + ": " + r.error->toString(), -1, "powertrain",
                              std::nullopt, "io.syntax"});
                    continue;
                }
                std::vector<pt::PowertrainConfig> v =
                    pt::planVariants(&r.value, nullptr, type, defaults, msgs);
                if (v.empty())
                    continue;
                c = v.front();
                if (!r.value.find("id"))
                    c.id = std::filesystem::path(w).stem().string();
            } else if (!pt::variantFromWords(w, type, defaults, c, msgs)) {
                continue;
            }
            for (const pt::PowertrainConfig& other : variants)
                if (other.id == c.id)
                    msgs.add({Severity::Error,
                              "--powertrain: the variant id \"" + c.id + "\" is used twice", -1,
                              "powertrain", std::nullopt, "powertrain.duplicate"});
            variants.push_back(c);
        }
    } else if (!plan.powertrain.isNull() || !plan.compare.isNull()) {
        variants =
            pt::planVariants(plan.powertrain.isNull() ? nullptr : &plan.powertrain,
                             plan.compare.isNull() ? nullptr : &plan.compare, type, defaults, msgs);
    }
    const std::vector<ActuatorPort> ports = plan.machine.machine->actuators();
    for (const pt::PowertrainConfig& c : variants)
        pt::checkPowertrain(c, ports, msgs, c.id);
    return variants;
}

//! Writes `text` to `path` atomically; prints the error and returns false on failure.
bool writeText(const std::string& path, const std::string& text) {
    std::string error;
    if (!io::writeFileAtomically(path, text, error)) {
        std::cerr << "error: " << error << "\n";
        return false;
    }
    return true;
}

int cmdRun(const Args& a, bool checkOnly) {
    if (a.positional.size() != 1)
        return usageError(std::string(checkOnly ? "check" : "run") + " needs exactly one PLAN");
    // The schedule and the summary of a long plan are megabytes of fresh heap: on huge pages
    // they cost a few faults instead of thousands (before the computation's threads start).
    useHugePageHeap();
    ComputeOptions opt;
    if (auto it = a.options.find("--dt"); it != a.options.end()) {
        double dt = 0;
        if (!parseNumber(it->second, dt))
            return usageError("--dt needs a number of seconds, got '" + it->second + "'");
        opt.schedule.sample_interval_s = dt;
    }
    if (auto it = a.options.find("--repeat"); it != a.options.end()) {
        double n = 0;
        // Range-check before the cast: converting an out-of-range double to int is undefined.
        if (!parseNumber(it->second, n) || n != std::floor(n) || std::fabs(n) > 1e9)
            return usageError("--repeat needs a whole number, got '" + it->second + "'");
        opt.schedule.cycle_repeats = static_cast<int>(n);
    }
    io::CsvFormat format;
    if (auto it = a.options.find("--locale"); it != a.options.end()) {
        if (it->second == "de")
            format = io::CsvFormat::german();
        else if (it->second != "en" && it->second != "C")
            return usageError("--locale must be 'de' or 'en', got '" + it->second + "'");
    }
    std::string csvPath;
    if (auto it = a.options.find("--csv"); it != a.options.end()) {
        if (checkOnly)
            return usageError("check does not write files; use run --csv");
        csvPath = it->second;
        std::string error;
        if (!io::checkWritable(csvPath, error)) {
            std::cerr << "error: " << error << "\n";
            return kIoError;
        }
    }
    std::string summaryPath, sankeyPath, nrtcPath;
    for (auto [option, path] :
         {std::pair{"--summary", &summaryPath}, std::pair{"--sankey", &sankeyPath},
          std::pair{"--nrtc", &nrtcPath}}) {
        auto it = a.options.find(option);
        if (it == a.options.end())
            continue;
        if (checkOnly)
            return usageError(std::string("check does not write files; use run ") + option);
        *path = it->second;
        std::string error;
        if (!io::checkWritable(*path, error)) {
            std::cerr << "error: " << error << "\n";
            return kIoError;
        }
    }
    Loaded l = loadPlan(a.positional[0]);
    if (l.exitCode != kOk)
        return l.exitCode;
    const Plan& plan = l.plan.plan;
    printMessages(l.plan.messages, a.quiet);
    {
        Messages ptMessages;
        opt.powertrains = runVariants(a, plan, ptMessages);
        printMessages(ptMessages, a.quiet);
        if (ptMessages.hasErrors()) {
            std::cerr << countsLine(ptMessages) << "; no file was written\n";
            return kPlanError;
        }
        if (opt.powertrains.empty() && (!sankeyPath.empty() || !nrtcPath.empty()))
            return usageError("--sankey and --nrtc need a powertrain (the plan's \"powertrain\" "
                              "or --powertrain)");
        // Before anything is written: --nrtc exports the first engine variant.
        if (!nrtcPath.empty() && std::none_of(opt.powertrains.begin(), opt.powertrains.end(),
                                              [](const pt::PowertrainConfig& v) {
                                                  return pt::isEngineDrive(v.drive) ||
                                                         v.drive == pt::Drive::DieselElectric;
                                              })) {
            std::cerr << "error: --nrtc needs a variant with a combustion engine\n";
            return kPlanError;
        }
    }

    Computation c;
    if (!csvPath.empty()) {
        opt.keep_profile = false;
        std::string error;
        bool computed = false;
        const bool written = io::writeFileAtomically(
            csvPath,
            [&](const io::ChunkWriter& w) {
                io::CsvWriter csv(w, format);
                c = compute(plan, opt, &csv);
                computed = true;
                if (!c.ok())
                    return false;
                if (!csv.finish()) {
                    error = csv.error();
                    return false;
                }
                return true;
            },
            error);
        printMessages(c.messages, a.quiet);
        if (computed && !c.ok()) {
            std::cerr << countsLine(c.messages) << "; no file was written\n";
            return kPlanError;
        }
        if (!written) {
            std::cerr << "error: " << error << "\n";
            return kIoError;
        }
    } else {
        opt.keep_profile = false;
        c = compute(plan, opt);
        printMessages(c.messages, a.quiet);
        if (!c.ok()) {
            std::cerr << countsLine(c.messages) << "\n";
            return kPlanError;
        }
    }
    if (!summaryPath.empty()) {
        std::string error;
        Messages all = l.plan.messages;
        all.append(c.messages);
        if (!io::writeSummary(summaryPath, plan, c.summary, all, format, error, c.powertrain)) {
            std::cerr << "error: " << error << "\n";
            return kIoError;
        }
    }
    if (!sankeyPath.empty() && !writeText(sankeyPath, json::write(io::sankeyJson(c.powertrain))))
        return kIoError;
    if (!nrtcPath.empty()) {
        const pt::VariantResult* engine = nullptr;
        for (const pt::VariantResult& r : c.powertrain)
            if (!engine && !r.engine.P_e.empty())
                engine = &r;
        if (!engine) {
            std::cerr << "error: --nrtc needs a variant with a combustion engine\n";
            return kPlanError;
        }
        if (!writeText(nrtcPath,
                       pt::nrtcCsv(pt::nrtcExport(engine->config.engine, engine->engine))))
            return kIoError;
    }
    if (!a.quiet) {
        if (!checkOnly) {
            printScheduleSummary(plan, c);
            std::cout << io::summaryText(plan, c.summary);
            if (!c.powertrain.empty())
                std::cout << io::powertrainText(c.powertrain);
        }
        std::cout << countsLine(c.messages) << "\n";
        if (!csvPath.empty())
            std::cout << "wrote " << csvPath << " (" << c.schedule.samples << " rows)\n";
        for (const std::string* p : {&summaryPath, &sankeyPath, &nrtcPath})
            if (!p->empty())
                std::cout << "wrote " << *p << "\n";
    }
    return kOk;
}

int cmdImport(const Args& a) {
    if (a.positional.size() != 1)
        return usageError("import needs exactly one LISTING file");
    auto machine = a.options.find("--machine");
    auto output = a.options.find("--output");
    if (machine == a.options.end())
        return usageError("import needs --machine PRESET (see 'lpg-cli presets')");
    if (output == a.options.end())
        return usageError("import needs -o PLAN.lpg.json");
    std::string error;
    if (!io::checkWritable(output->second, error)) {
        std::cerr << "error: " << error << "\n";
        return kIoError;
    }
    Messages presetMessages;
    PresetCatalog presets = io::loadPresets(presetMessages);
    if (presetMessages.hasErrors()) {
        printMessages(presetMessages, false);
        return kIoError;
    }
    io::LoadedPlan l = io::importListingFile(a.positional[0], machine->second, presets);
    if (!l.ok()) {
        printMessages(withPlanCheck(l), false);
        const bool io = !l.messages.items().empty() && l.messages.items().front().code == "io.read";
        return io ? kIoError : kPlanError;
    }
    Messages check = validatePlan(l.plan);
    printMessages(l.messages, a.quiet);
    printMessages(check, a.quiet);
    if (check.hasErrors()) {
        std::cerr << countsLine(check) << "; no file was written\n";
        return kPlanError;
    }
    if (!io::savePlanFile(output->second, l.plan, error)) {
        std::cerr << "error: " << error << "\n";
        return kIoError;
    }
    if (!a.quiet)
        std::cout << "wrote " << output->second << " (" << l.plan.tasks.size() << " tasks)\n";
    return kOk;
}

int cmdFormat(const Args& a) {
    if (a.positional.size() != 1)
        return usageError("format needs exactly one PLAN");
    Loaded l = loadPlan(a.positional[0]);
    if (l.exitCode != kOk)
        return l.exitCode;
    const std::string text = io::planText(l.plan.plan);
    auto output = a.options.find("--output");
    if (output == a.options.end()) {
        std::cout << text;
        return kOk;
    }
    std::string error;
    if (!io::savePlanFile(output->second, l.plan.plan, error)) {
        std::cerr << "error: " << error << "\n";
        return kIoError;
    }
    return kOk;
}

int cmdScale(const Args& a) {
    if (a.positional.size() != 1)
        return usageError("scale needs exactly one PRESET (see 'lpg-cli presets')");
    auto mass = a.options.find("--mass");
    auto output = a.options.find("--output");
    if (mass == a.options.end())
        return usageError("scale needs --mass KG");
    if (output == a.options.end())
        return usageError("scale needs -o MACHINE.json");
    double m = 0;
    if (!parseNumber(mass->second, m))
        return usageError("--mass needs a number of kilograms, got '" + mass->second + "'");
    if (!std::isfinite(m) || m <= 0 || m > 1e7) {
        std::cerr << "error: the operating mass must be in (0, 1e7] kg, got " << mass->second
                  << "\n";
        return kPlanError;
    }
    std::string error;
    if (!io::checkWritable(output->second, error)) {
        std::cerr << "error: " << error << "\n";
        return kIoError;
    }
    Messages msgs;
    PresetCatalog presets = io::loadPresets(msgs);
    if (msgs.hasErrors()) {
        printMessages(msgs, false);
        return kIoError;
    }
    auto ref = presets.find(a.positional[0]);
    if (!ref) {
        std::string known;
        for (const auto& id : presets.ids())
            known += (known.empty() ? "" : ", ") + id;
        std::cerr << "error: unknown machine preset \"" << a.positional[0]
                  << "\"; available: " << known << "\n";
        return kPlanError;
    }
    auto scaled = scaleMachine(*ref, m);
    Messages check;
    scaled->validate(check);
    printMessages(check, a.quiet);
    if (check.hasErrors())
        return kPlanError;
    if (!io::writeFileAtomically(output->second, json::write(machineToJson(*scaled)), error)) {
        std::cerr << "error: " << error << "\n";
        return kIoError;
    }
    if (!a.quiet)
        std::cout << "wrote " << output->second << " (" << scaled->name
                  << ", k = " << formatRounded(m / ref->operatingMass(), 6) << ")\n";
    return kOk;
}

int cmdPresets() {
    Messages m;
    PresetCatalog presets = io::loadPresets(m);
    printMessages(m, false);
    if (m.hasErrors())
        return kIoError;
    for (const std::string& id : presets.ids()) {
        auto machine = presets.find(id);
        std::cout << id << "\t" << machine->type().id << "\t" << machine->name << "\n";
    }
    return kOk;
}

int cmdExamples() {
    for (const std::string& p : io::examplePlanPaths())
        std::cout << std::filesystem::path(p).filename().string().substr(
                         0, std::filesystem::path(p).filename().string().size() - 9)
                  << "\t" << p << "\n";
    return kOk;
}

} // namespace lpg::cli

int main(int argc, char** argv) {
    using namespace lpg::cli;
    int exitCode = kOk;
    auto args = parseArgs(argc, argv, exitCode);
    if (!args)
        return exitCode;
    const std::string& cmd = args->command;
    if (cmd == "run")
        return cmdRun(*args, false);
    if (cmd == "check")
        return cmdRun(*args, true);
    if (cmd == "import")
        return cmdImport(*args);
    if (cmd == "format")
        return cmdFormat(*args);
    if (cmd == "scale")
        return cmdScale(*args);
    if (cmd == "presets")
        return cmdPresets();
    if (cmd == "examples")
        return cmdExamples();
    if (cmd == "ensemble")
        return cmdEnsemble(*args);
    if (cmd == "merge")
        return cmdMerge(*args);
    if (cmd == "fleet")
        return cmdFleet(*args);
    if (cmd == "compare")
        return cmdCompare(*args);
    if (cmd == "derive")
        return cmdDerive(*args);
    return usageError("unknown command '" + cmd + "'");
}
