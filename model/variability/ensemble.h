#pragma once

// Ensembles (variability.md §3–§4): N variants of a plan computed on every core, summary only,
// their records, statistics, load-duration curve and time bands; partial summaries of shards
// and their merge. The merged shards equal the unsharded run value for value: both go through
// finishing code that only sees the records (sorted by variant).

#include "core/messages.h"
#include "plan/plan.h"
#include "powertrain/powertrainconfig.h"
#include "variability/variability.h"
#include "json/jsonvalue.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace lpg::var {

//! Points of a load-duration curve: q = 0, 0.01, …, 1.
inline constexpr int kLdcPoints = 101;

inline constexpr std::string_view kEnsembleFormat = "lpg-ensemble";
inline constexpr int kEnsembleVersion = 1;

struct EnsembleOptions {
    std::uint64_t variants = 1;     //!< N, variant 0 included
    int shard_k = 0, shard_m = 0;   //!< --shard K/M (1 ≤ K ≤ M); 0/0 = all variants
    std::optional<double> window_s; //!< band window; default 60 s (1 s for plans under 10 min)
    unsigned threads = 0;           //!< worker threads, 0 = all cores
    std::vector<pt::PowertrainConfig> powertrains; //!< variants whose figures every record has
    //! Called after each variant with the number done so far (from any worker, one at a time);
    //! returning false cancels the remaining variants.
    std::function<bool(std::size_t done, std::size_t total)> progress;
};

//! One variant's record (§3): the values of Ensemble::keys (NaN = null), its load-duration
//! curve and window means (kept for the statistics and for partial summaries).
struct Record {
    std::uint64_t variant = 0;
    std::string error;          //!< empty: computed; else the first error of its plan
    std::vector<double> values; //!< per Ensemble::keys [key's unit]; NaN where null
    std::vector<double> ldc;    //!< kLdcPoints values of total demand [kW]
    std::vector<double> bands;  //!< mean total demand per complete window [kW]
};

//! Statistics of one key over the variants without error (NaN where undefined).
struct Stats {
    double mean = 0, std = 0, min = 0, p5 = 0, p50 = 0, p95 = 0, max = 0;
    std::size_t n = 0;
};

struct Ensemble {
    std::string plan;      //!< the plan's name
    std::string plan_hash; //!< FNV-1a of the canonical plan text (16 hex digits)
    Settings settings;
    std::uint64_t variants_total = 0;
    std::optional<std::pair<int, int>> shard; //!< K, M of a partial summary
    double window_s = 60;                     //!< band window [s]
    std::vector<std::string> keys;            //!< record keys after "variant", before "error"
    std::vector<Record> records;              //!< sorted by variant
    bool cancelled = false;                   //!< progress() returned false

    std::size_t failed() const;
};

//! Type-7 percentile (NumPy's default) of sorted values, p in [0, 1].
double percentile(const std::vector<double>& sorted, double p);
//! mean, std (n − 1), min, p5, p50, p95, max of the finite values.
Stats statistics(std::vector<double> values);

//! The band window of a plan: `requested`, else 60 s, or 1 s for a plan shorter than 10 min.
double bandWindow(double nominalDuration_s, std::optional<double> requested);

//! Runs the ensemble. Errors of the nominal plan (validation, schedule) go to `messages` and
//! give an empty ensemble; a variant's own errors go into its record.
Ensemble runEnsemble(const Plan& plan, const Settings& settings, const EnsembleOptions& options,
                     Messages& messages);

//! Variant `v` of the plan as an ordinary plan (§4 --emit-variant). Errors of the nominal plan
//! go to `messages`.
std::optional<Plan> emitVariant(const Plan& plan, const Settings& settings, std::uint64_t v,
                                Messages& messages);

//! The summary JSON of §4. A partial summary (a shard) also carries every record's
//! "ldc_points" and "band_means"; a complete one leaves them out.
json::Value ensembleJson(const Ensemble& e);

//! Reads a partial summary written by ensembleJson(); `source` names it in messages.
std::optional<Ensemble> ensembleFromJson(const json::Value& doc, const std::string& source,
                                         Messages& messages);

//! Merges partial summaries of one ensemble: refuses parts of different plans, seeds,
//! settings, N or windows, and missing or doubled variants (errors name them).
std::optional<Ensemble> mergeEnsembles(const std::vector<Ensemble>& parts,
                                       const std::vector<std::string>& sources, Messages& messages);

//! p5/p50/p95 across the variants without error at each point of a curve.
struct Curve {
    std::vector<double> x;            //!< fraction of time (LDC) or window start [s] (bands)
    std::vector<double> p5, p50, p95; //!< [kW]
};
//! The ensemble load-duration curve: x = 0, 0.01, …, 1.
Curve ensembleLdc(const Ensemble& e);
//! The time bands: x = window starts, up to the end of the shortest variant.
Curve ensembleBands(const Ensemble& e);

//! The load-duration curve of one run's total-demand samples [same unit as the samples].
std::vector<double> loadDurationCurve(std::vector<double> samples);

} // namespace lpg::var
