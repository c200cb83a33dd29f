#pragma once

// Comparing a computed plan with a measured log (measurements.md §2): the log resampled onto
// the plan's Δt, the lag that maximises the correlation of a reference channel, and the metrics
// of every mapped channel over the aligned overlap. Qt-free.

#include "core/messages.h"
#include "measure/logmap.h"
#include "measure/logreader.h"
#include "profile/profile.h"
#include "json/jsonvalue.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace lpg::meas {

struct CompareOptions {
    std::string align;           //!< reference channel; empty = the mapping's first
    double max_lag_s = 5;        //!< search range ±max_lag_s [s]
    std::optional<double> lag_s; //!< a fixed lag instead of the search [s]
    double max_gap_s = 1;        //!< gaps up to this are interpolated [s]
};

struct ChannelMetrics {
    std::string channel, column;
    std::size_t n = 0;
    double rmse = 0, mae = 0, max_abs_error = 0, bias = 0, nrmse = 0, r = 0, r2 = 0;
    std::optional<double> energy_sim_kWh, energy_meas_kWh, energy_error; //!< power channels
    double peak_sim = 0, peak_meas = 0;
};

struct Comparison {
    double lag_s = 0;                            //!< τ: the plan's t meets the log's t + τ
    double t0 = 0, t1 = 0;                       //!< the overlap in plan time [s]
    std::vector<std::pair<double, double>> gaps; //!< longer gaps, in plan time [s]
    std::vector<ChannelMetrics> channels;        //!< the mapping's order
    double dt = 0.01;
    std::size_t first = 0;                      //!< plan sample of t0
    std::vector<std::vector<double>> simulated; //!< per channel, the overlap's samples
    std::vector<std::vector<double>> measured;  //!< aligned, NaN in gaps
};

//! The log resampled onto j·dt of its own time (linear; gaps up to `maxGap` interpolated, longer
//! ones NaN). `gaps` receives the longer gaps in log time.
std::vector<double> resample(const std::vector<double>& time, const std::vector<double>& values,
                             double dt, std::size_t samples, double maxGap,
                             std::vector<std::pair<double, double>>* gaps = nullptr);

//! The Pearson correlation of a[k] and b[k + lag] over their overlap (finite pairs only); NaN
//! with fewer than 3 pairs or a constant series.
double laggedCorrelation(const std::vector<double>& a, const std::vector<double>& b, long lag);

//! Compares `profile` with `log` (mapped by `map`); errors (an unknown reference channel, no
//! overlap) go to `messages`.
Comparison compareLog(const Profile& profile, const Log& log, const LogMap& map,
                      const CompareOptions& options, Messages& messages);

//! The summary JSON of §4 ("lpg-comparison").
json::Value comparisonJson(const Comparison& c, const std::string& plan, const std::string& log);
//! The aligned CSV of §4: time_s, then <channel>, <channel>_measured, <channel>_error.
std::string comparisonCsv(const Comparison& c);

} // namespace lpg::meas
