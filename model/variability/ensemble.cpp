#include "variability/ensemble.h"

#include "core/numberformat.h"
#include "core/parallel.h"
#include "core/text.h"
#include "plan/planjson.h"
#include "plan/planvalidator.h"
#include "profile/compute.h"
#include "profile/summaryfields.h"
#include "schedule/scheduler.h"
#include "json/jsonwriter.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <utility>

namespace lpg::var {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fnv1a(const std::string& text) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    static const char* hex = "0123456789abcdef";
    std::string out(16, '0');
    for (int i = 15; i >= 0; --i, h >>= 4)
        out[static_cast<std::size_t>(i)] = hex[h & 15];
    return out;
}

//! Means of the samples (t_k = k·dt) in the complete windows [j·w, (j+1)·w) of a run.
std::vector<double> windowMeans(const std::vector<double>& samples, double dt, double end_s,
                                double w) {
    std::vector<double> means;
    if (!(w > 0) || samples.empty())
        return means;
    const auto count = static_cast<std::size_t>(std::floor(end_s / w + 1e-9));
    means.reserve(count);
    auto firstSample = [&](double t) {
        return std::min(samples.size(),
                        static_cast<std::size_t>(std::max(0.0, std::ceil(t / dt - 1e-9))));
    };
    for (std::size_t j = 0; j < count; ++j) {
        const std::size_t a = firstSample(static_cast<double>(j) * w);
        const std::size_t b = firstSample(static_cast<double>(j + 1) * w);
        double sum = 0;
        for (std::size_t k = a; k < b; ++k)
            sum += samples[k];
        means.push_back(b > a ? sum / static_cast<double>(b - a) : kNaN);
    }
    return means;
}

//! The record keys of a plan: fixed ones, one per actuator, then the powertrain figures.
std::vector<std::string> recordKeys(const Machine& machine,
                                    const std::vector<pt::PowertrainConfig>& powertrains) {
    std::vector<std::string> keys = {"duration_s",
                                     "cycle_time_mean_s",
                                     "energy_demand_kWh",
                                     "energy_per_hour_kWh_h",
                                     "energy_recoverable_kWh",
                                     "peak_total_demand_kW",
                                     "mean_total_demand_kW"};
    for (const ActuatorPort& a : machine.actuators())
        keys.push_back(a.id + "_energy_demand_kWh");
    keys.push_back("adjustments");
    keys.push_back("warnings");
    for (const pt::PowertrainConfig& c : powertrains)
        for (const char* figure : {"fuel_l_h", "battery_terminal_kWh_h", "h2_kg_h"})
            keys.push_back("pt:" + c.id + ":" + figure);
    return keys;
}

double finiteOrNaN(double v) {
    return std::isfinite(v) ? v : kNaN;
}

json::Value number(double v) {
    return std::isfinite(v) ? json::Value(v) : json::Value();
}

json::Value numberArray(const std::vector<double>& v) {
    json::Array a;
    a.reserve(v.size());
    for (double x : v)
        a.push_back(number(x));
    return json::Value(std::move(a));
}

std::vector<double> readNumbers(const json::Value* v) {
    std::vector<double> out;
    if (!v || !v->isArray())
        return out;
    for (const json::Value& x : v->toArray())
        out.push_back(x.isNumber() ? x.toNumber() : kNaN);
    return out;
}

//! p5/p50/p95 across the records' vectors, point by point over the common length.
Curve acrossRecords(const Ensemble& e, std::vector<double> Record::*member) {
    Curve out;
    std::size_t len = SIZE_MAX;
    std::size_t ok = 0;
    for (const Record& r : e.records)
        if (r.error.empty()) {
            len = std::min(len, (r.*member).size());
            ++ok;
        }
    if (ok == 0)
        return out;
    std::vector<double> column;
    for (std::size_t j = 0; j < len; ++j) {
        column.clear();
        for (const Record& r : e.records)
            if (r.error.empty())
                column.push_back((r.*member)[j]);
        const Stats s = statistics(column);
        out.p5.push_back(s.p5);
        out.p50.push_back(s.p50);
        out.p95.push_back(s.p95);
    }
    return out;
}

void mergeError(Messages& m, const std::string& text, const char* code) {
    m.add({Severity::Error, text, -1, "", std::nullopt, code});
}

} // namespace

std::size_t Ensemble::failed() const {
    return static_cast<std::size_t>(std::count_if(
        records.begin(), records.end(), [](const Record& r) { return !r.error.empty(); }));
}

double percentile(const std::vector<double>& sorted, double p) {
    if (sorted.empty())
        return kNaN;
    const double h = (static_cast<double>(sorted.size()) - 1) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    if (lo + 1 >= sorted.size())
        return sorted.back();
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

Stats statistics(std::vector<double> values) {
    values.erase(
        std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
        values.end());
    Stats s;
    s.n = values.size();
    if (values.empty()) {
        s.mean = s.std = s.min = s.p5 = s.p50 = s.p95 = s.max = kNaN;
        return s;
    }
    std::sort(values.begin(), values.end());
    double sum = 0;
    for (double v : values)
        sum += v;
    s.mean = sum / static_cast<double>(values.size());
    if (values.size() > 1) {
        double sq = 0;
        for (double v : values)
            sq += (v - s.mean) * (v - s.mean);
        s.std = std::sqrt(sq / static_cast<double>(values.size() - 1));
    } else {
        s.std = kNaN;
    }
    s.min = values.front();
    s.max = values.back();
    s.p5 = percentile(values, 0.05);
    s.p50 = percentile(values, 0.50);
    s.p95 = percentile(values, 0.95);
    return s;
}

namespace {

//! Sorts finite doubles ascending: an LSD radix sort on their bits (sign-flipped so that the
//! unsigned order is the numeric order), 8 bits per pass, passes whose digit every key shares
//! skipped. A few times faster than std::sort for the thousands of samples of a cycle.
void radixSort(std::vector<double>& v) {
    const std::size_t n = v.size();
    if (n < 64) {
        std::sort(v.begin(), v.end());
        return;
    }
    std::vector<std::uint64_t> a(n), b(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto bits = std::bit_cast<std::uint64_t>(v[i]);
        a[i] = (bits >> 63) ? ~bits : bits | (std::uint64_t{1} << 63);
    }
    std::array<std::array<std::size_t, 256>, 8> count{};
    for (std::uint64_t k : a)
        for (int d = 0; d < 8; ++d)
            ++count[static_cast<std::size_t>(d)][(k >> (8 * d)) & 255];
    for (int d = 0; d < 8; ++d) {
        auto& c = count[static_cast<std::size_t>(d)];
        if (std::find(c.begin(), c.end(), n) != c.end())
            continue; // every key has the same digit here
        std::size_t sum = 0;
        for (std::size_t& x : c)
            sum += std::exchange(x, sum);
        for (std::uint64_t k : a)
            b[c[(k >> (8 * d)) & 255]++] = k;
        a.swap(b);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t k = a[i];
        v[i] = std::bit_cast<double>((k >> 63) ? k & ~(std::uint64_t{1} << 63) : ~k);
    }
}

} // namespace

std::vector<double> loadDurationCurve(std::vector<double> samples) {
    std::vector<double> out(kLdcPoints, kNaN);
    if (samples.empty())
        return out;
    radixSort(samples);
    for (int i = 0; i < kLdcPoints; ++i)
        out[static_cast<std::size_t>(i)] = percentile(samples, 1.0 - i / 100.0);
    return out;
}

double bandWindow(double nominalDuration_s, std::optional<double> requested) {
    if (requested)
        return *requested;
    return nominalDuration_s < 600 ? 1.0 : 60.0;
}

namespace {

//! Validates and schedules the nominal plan; false (errors in `messages`) if it cannot run.
bool nominalSchedule(const Plan& plan, Schedule& schedule, Messages& messages) {
    Messages check = validatePlan(plan);
    if (check.hasErrors()) {
        messages.append(check);
        return false;
    }
    schedule = schedulePlan(plan);
    if (!schedule.ok()) {
        messages.append(schedule.messages);
        return false;
    }
    return true;
}

} // namespace

Ensemble runEnsemble(const Plan& plan, const Settings& settings, const EnsembleOptions& options,
                     Messages& messages) {
    Ensemble e;
    e.plan = plan.name;
    Plan canonical = plan;
    canonical.variability = json::Value();
    e.plan_hash = fnv1a(json::writeCompact(planToJson(canonical)));
    e.settings = settings;
    e.variants_total = options.variants;
    if (options.shard_m > 0)
        e.shard = std::pair{options.shard_k, options.shard_m};
    Schedule nominal;
    if (!plan.machine.machine || !nominalSchedule(plan, nominal, messages))
        return e;
    e.window_s = bandWindow(nominal.end_time_s, options.window_s);
    e.keys = recordKeys(*plan.machine.machine, options.powertrains);
    const std::size_t actuators = plan.machine.machine->actuators().size();

    std::vector<std::uint64_t> mine;
    for (std::uint64_t v = 0; v < options.variants; ++v)
        if (options.shard_m <= 0 || v % static_cast<std::uint64_t>(options.shard_m) ==
                                        static_cast<std::uint64_t>(options.shard_k - 1))
            mine.push_back(v);
    e.records.resize(mine.size());

    std::mutex progressMutex;
    std::size_t done = 0;
    std::atomic<bool> cancel{false};
    ThreadPool pool(workerCount(mine.size(), options.threads));
    pool.run(mine.size(), [&](std::size_t i) {
        Record& r = e.records[i];
        r.variant = mine[i];
        if (cancel.load(std::memory_order_relaxed))
            return;
        thread_local std::vector<double> samples;
        const DerivedVariant dv = deriveVariant(plan, nominal, settings, r.variant);
        ComputeOptions o;
        o.keep_profile = false;
        o.threads = 1;
        o.powertrains = options.powertrains;
        o.total_demand = &samples;
        const Computation c = compute(dv.plan, o);
        for (double& x : samples)
            x = kUnitKilowatt.fromSI(x);
        r.values.assign(e.keys.size(), kNaN);
        if (!c.ok()) {
            for (const Message& m : c.messages.items())
                if (m.severity == Severity::Error && r.error.empty())
                    r.error = m.text;
        } else {
            const Summary& s = c.summary;
            std::size_t k = 0;
            // The summary files' own conversions, so that a record equals `lpg-cli run`'s.
            r.values[k++] = s.duration_s;
            r.values[k++] = s.duration_s / plan.cycle_repeats;
            r.values[k++] = kUnitKilowattHour.fromSI(s.energy_demand_J);
            r.values[k++] = kUnitKilowattHourPerHour.fromSI(s.energy_per_hour_J);
            r.values[k++] = kUnitKilowattHour.fromSI(s.energy_recoverable_J);
            r.values[k++] = kUnitKilowatt.fromSI(s.peak_total_demand.value);
            r.values[k++] = kUnitKilowatt.fromSI(s.mean_power_W);
            for (std::size_t a = 0; a < actuators; ++a)
                r.values[k++] = a < s.actuators.size()
                                    ? kUnitKilowattHour.fromSI(s.actuators[a].energy_demand_J)
                                    : kNaN;
            r.values[k++] = static_cast<double>(c.messages.count(Severity::Adjustment));
            r.values[k++] = static_cast<double>(c.messages.count(Severity::Warning));
            for (const pt::VariantResult& p : c.powertrain) {
                r.values[k++] = finiteOrNaN(p.figures.fuel_l);
                r.values[k++] = finiteOrNaN(p.figures.battery_terminal_kWh);
                r.values[k++] = finiteOrNaN(p.figures.h2_kg);
            }
            r.ldc = loadDurationCurve(samples);
            r.bands = windowMeans(samples, c.schedule.dt, c.schedule.end_time_s, e.window_s);
        }
        if (options.progress) {
            std::lock_guard lock(progressMutex);
            if (!options.progress(++done, mine.size()))
                cancel = true;
        }
    });
    e.cancelled = cancel.load();
    return e;
}

std::optional<Plan> emitVariant(const Plan& plan, const Settings& settings, std::uint64_t v,
                                Messages& messages) {
    Schedule nominal;
    if (!plan.machine.machine || !nominalSchedule(plan, nominal, messages))
        return std::nullopt;
    DerivedVariant dv = deriveVariant(plan, nominal, settings, v);
    dv.plan.name = plan.name + " (variant " + std::to_string(v) + ")";
    return std::move(dv.plan);
}

Curve ensembleLdc(const Ensemble& e) {
    Curve c = acrossRecords(e, &Record::ldc);
    for (int i = 0; i < kLdcPoints; ++i)
        c.x.push_back(i / 100.0);
    return c;
}

Curve ensembleBands(const Ensemble& e) {
    Curve c = acrossRecords(e, &Record::bands);
    for (std::size_t j = 0; j < c.p50.size(); ++j)
        c.x.push_back(static_cast<double>(j) * e.window_s);
    return c;
}

// --- JSON -----------------------------------------------------------------------------------

json::Value ensembleJson(const Ensemble& e) {
    const bool partial = e.shard.has_value();
    json::Value o{json::Object{}};
    o.set("format", std::string(kEnsembleFormat));
    o.set("version", kEnsembleVersion);
    o.set("plan", e.plan);
    o.set("plan_hash", e.plan_hash);
    o.set("seed", static_cast<double>(e.settings.seed));
    o.set("variants_total", static_cast<double>(e.variants_total));
    o.set("shard",
          partial ? json::Value(json::Array{e.shard->first, e.shard->second}) : json::Value());
    o.set("variability", toJson(e.settings));
    o.set("failed", static_cast<double>(e.failed()));
    json::Array keys;
    for (const std::string& k : e.keys)
        keys.push_back(k);
    o.set("record_keys", json::Value(std::move(keys)));

    json::Array records;
    for (const Record& r : e.records) {
        json::Value rec{json::Object{}};
        rec.set("variant", static_cast<double>(r.variant));
        for (std::size_t k = 0; k < e.keys.size(); ++k)
            rec.set(e.keys[k], k < r.values.size() ? number(r.values[k]) : json::Value());
        rec.set("error", r.error.empty() ? json::Value() : json::Value(r.error));
        if (partial) {
            rec.set("ldc_points", numberArray(r.ldc));
            rec.set("band_means", numberArray(r.bands));
        }
        records.push_back(std::move(rec));
    }
    o.set("variants", json::Value(std::move(records)));

    json::Value stats{json::Object{}};
    for (std::size_t k = 0; k < e.keys.size(); ++k) {
        std::vector<double> column;
        for (const Record& r : e.records)
            if (r.error.empty() && k < r.values.size())
                column.push_back(r.values[k]);
        const Stats s = statistics(std::move(column));
        stats.set(e.keys[k], json::Value{json::Object{{"mean", number(s.mean)},
                                                      {"std", number(s.std)},
                                                      {"min", number(s.min)},
                                                      {"p5", number(s.p5)},
                                                      {"p50", number(s.p50)},
                                                      {"p95", number(s.p95)},
                                                      {"max", number(s.max)}}});
    }
    o.set("stats", std::move(stats));

    const Curve ldc = ensembleLdc(e);
    o.set("ldc", json::Value{json::Object{{"fraction", numberArray(ldc.x)},
                                          {"p5", numberArray(ldc.p5)},
                                          {"p50", numberArray(ldc.p50)},
                                          {"p95", numberArray(ldc.p95)}}});
    const Curve bands = ensembleBands(e);
    o.set("bands", json::Value{json::Object{{"window_s", e.window_s},
                                            {"t_start_s", numberArray(bands.x)},
                                            {"p5", numberArray(bands.p5)},
                                            {"p50", numberArray(bands.p50)},
                                            {"p95", numberArray(bands.p95)}}});
    return o;
}

std::optional<Ensemble> ensembleFromJson(const json::Value& doc, const std::string& source,
                                         Messages& messages) {
    auto bad = [&](const std::string& why) {
        mergeError(messages,
                   substitute(translate("Ensemble", "%1: not a partial ensemble summary (%2)"),
                              {source, why}),
                   "ensemble.format");
        return std::nullopt;
    };
    const json::Value* format = doc.find("format");
    if (!doc.isObject() || !format || !format->isString() || format->toString() != kEnsembleFormat)
        return bad("\"format\" is not \"lpg-ensemble\"");
    const json::Value* version = doc.find("version");
    if (!version || !version->isNumber() || version->toNumber() != kEnsembleVersion)
        return bad("\"version\" is not 1");
    Ensemble e;
    const json::Value* shard = doc.find("shard");
    if (!shard || !shard->isArray() || shard->toArray().size() != 2)
        return bad(translate("Ensemble", "it has no \"shard\": merge the parts written with "
                                         "--shard K/M"));
    e.shard = std::pair{static_cast<int>(shard->toArray()[0].toNumber()),
                        static_cast<int>(shard->toArray()[1].toNumber())};
    auto str = [&](const char* key) {
        const json::Value* v = doc.find(key);
        return v && v->isString() ? v->toString() : std::string();
    };
    auto num = [&](const json::Value& o, const char* key) {
        const json::Value* v = o.find(key);
        return v && v->isNumber() ? v->toNumber() : kNaN;
    };
    e.plan = str("plan");
    e.plan_hash = str("plan_hash");
    const double total = num(doc, "variants_total");
    if (!(total >= 1))
        return bad("\"variants_total\"");
    e.variants_total = static_cast<std::uint64_t>(total);
    const json::Value* variability = doc.find("variability");
    if (!variability)
        return bad("\"variability\"");
    Messages ignored;
    e.settings = resolve(variability, {}, ignored);
    if (ignored.hasErrors())
        return bad("\"variability\": " + ignored.items().front().text);
    const json::Value* bands = doc.find("bands");
    e.window_s = bands ? num(*bands, "window_s") : kNaN;
    const json::Value* keys = doc.find("record_keys");
    if (!keys || !keys->isArray())
        return bad("\"record_keys\"");
    for (const json::Value& k : keys->toArray())
        e.keys.push_back(k.isString() ? k.toString() : std::string());
    const json::Value* variants = doc.find("variants");
    if (!variants || !variants->isArray())
        return bad("\"variants\"");
    for (const json::Value& rec : variants->toArray()) {
        if (!rec.isObject())
            return bad("a variant record is not an object");
        Record r;
        const double v = num(rec, "variant");
        if (!(v >= 0))
            return bad("a record without \"variant\"");
        r.variant = static_cast<std::uint64_t>(v);
        for (const std::string& k : e.keys)
            r.values.push_back(num(rec, k.c_str()));
        if (const json::Value* err = rec.find("error"); err && err->isString())
            r.error = err->toString();
        if (!rec.find("ldc_points"))
            return bad("a record without \"ldc_points\"");
        r.ldc = readNumbers(rec.find("ldc_points"));
        r.bands = readNumbers(rec.find("band_means"));
        e.records.push_back(std::move(r));
    }
    return e;
}

std::optional<Ensemble> mergeEnsembles(const std::vector<Ensemble>& parts,
                                       const std::vector<std::string>& sources,
                                       Messages& messages) {
    if (parts.empty()) {
        mergeError(messages, translate("Ensemble", "merge needs at least one partial summary"),
                   "ensemble.merge");
        return std::nullopt;
    }
    const Ensemble& first = parts.front();
    bool ok = true;
    for (std::size_t i = 1; i < parts.size(); ++i) {
        const Ensemble& p = parts[i];
        std::vector<std::string> differs;
        if (p.plan != first.plan || p.plan_hash != first.plan_hash)
            differs.push_back(translate("Ensemble", "plan"));
        if (p.settings.seed != first.settings.seed)
            differs.push_back(translate("Ensemble", "seed"));
        if (!(p.settings == first.settings) && p.settings.seed == first.settings.seed)
            differs.push_back(translate("Ensemble", "variability settings"));
        if (p.variants_total != first.variants_total)
            differs.push_back("N");
        if (p.window_s != first.window_s)
            differs.push_back(translate("Ensemble", "band window"));
        if (p.keys != first.keys)
            differs.push_back(translate("Ensemble", "record keys (powertrain variants)"));
        if (!differs.empty()) {
            std::string list;
            for (const std::string& d : differs)
                list += (list.empty() ? "" : ", ") + d;
            mergeError(
                messages,
                substitute(translate("Ensemble", "%1 and %2 are parts of different ensembles (%3 "
                                                 "differ)"),
                           {sources[0], sources[i], list}),
                "ensemble.mismatch");
            ok = false;
        }
    }
    if (!ok)
        return std::nullopt;
    std::map<std::uint64_t, std::size_t> seen; // variant → part
    std::vector<std::string> doubled;
    Ensemble merged = first;
    merged.shard.reset();
    merged.records.clear();
    for (std::size_t i = 0; i < parts.size(); ++i)
        for (const Record& r : parts[i].records) {
            if (r.variant >= first.variants_total) {
                mergeError(messages,
                           substitute(translate("Ensemble", "%1: variant %2 is beyond N = %3"),
                                      {sources[i], std::to_string(r.variant),
                                       std::to_string(first.variants_total)}),
                           "ensemble.range");
                ok = false;
                continue;
            }
            auto [it, inserted] = seen.emplace(r.variant, i);
            if (!inserted) {
                if (doubled.size() < 10)
                    doubled.push_back(
                        substitute(translate("Ensemble", "%1 (in %2 and %3)"),
                                   {std::to_string(r.variant), sources[it->second], sources[i]}));
                ok = false;
                continue;
            }
            merged.records.push_back(r);
        }
    if (!doubled.empty()) {
        std::string list;
        for (const std::string& d : doubled)
            list += (list.empty() ? "" : ", ") + d;
        mergeError(messages, substitute(translate("Ensemble", "doubled variants: %1"), {list}),
                   "ensemble.doubled");
    }
    if (seen.size() < first.variants_total) {
        std::string list;
        std::size_t missing = 0;
        for (std::uint64_t v = 0; v < first.variants_total; ++v)
            if (!seen.count(v) && ++missing <= 10)
                list += (list.empty() ? "" : ", ") + std::to_string(v);
        if (missing > 10)
            list += ", …";
        mergeError(
            messages,
            substitute(translate("Ensemble", "%1 of %2 variants are missing: %3"),
                       {std::to_string(missing), std::to_string(first.variants_total), list}),
            "ensemble.missing");
        ok = false;
    }
    if (!ok)
        return std::nullopt;
    std::sort(merged.records.begin(), merged.records.end(),
              [](const Record& a, const Record& b) { return a.variant < b.variant; });
    return merged;
}

} // namespace lpg::var
