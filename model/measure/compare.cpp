#include "measure/compare.h"

#include "core/numberformat.h"
#include "core/suggest.h"
#include "core/text.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

namespace lpg::meas {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

//! Block means of `D` samples (NaN if one of them is NaN).
std::vector<double> decimate(const std::vector<double>& x, std::size_t D) {
    std::vector<double> out(x.size() / D);
    for (std::size_t i = 0; i < out.size(); ++i) {
        double s = 0;
        for (std::size_t j = 0; j < D; ++j)
            s += x[i * D + j];
        out[i] = s / static_cast<double>(D);
    }
    return out;
}

} // namespace

std::vector<double> resample(const std::vector<double>& time, const std::vector<double>& values,
                             double dt, std::size_t samples, double maxGap,
                             std::vector<std::pair<double, double>>* gaps) {
    // The finite rows; without a gap (the usual case) the log's own arrays, not a copy.
    const std::size_t rows = std::min(time.size(), values.size());
    const bool complete =
        std::all_of(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rows),
                    [](double v) { return std::isfinite(v); });
    std::vector<double> tcopy, vcopy;
    if (!complete) {
        tcopy.reserve(rows);
        vcopy.reserve(rows);
        for (std::size_t i = 0; i < rows; ++i)
            if (std::isfinite(values[i])) {
                tcopy.push_back(time[i]);
                vcopy.push_back(values[i]);
            }
    }
    const std::span<const double> tv =
        complete ? std::span<const double>(time.data(), rows) : std::span<const double>(tcopy);
    const std::span<const double> vv =
        complete ? std::span<const double>(values.data(), rows) : std::span<const double>(vcopy);
    std::vector<double> out(samples, kNaN);
    if (tv.empty()) {
        if (gaps && !time.empty())
            gaps->emplace_back(time.front(), time.back());
        return out;
    }
    if (gaps) {
        if (tv.front() - time.front() > maxGap)
            gaps->emplace_back(time.front(), tv.front());
        for (std::size_t i = 1; i < tv.size(); ++i)
            if (tv[i] - tv[i - 1] > maxGap)
                gaps->emplace_back(tv[i - 1], tv[i]);
        if (time.back() - tv.back() > maxGap)
            gaps->emplace_back(tv.back(), time.back());
    }
    std::size_t i = 0;
    for (std::size_t j = 0; j < samples; ++j) {
        const double t = static_cast<double>(j) * dt;
        while (i + 1 < tv.size() && tv[i + 1] <= t)
            ++i;
        if (t < tv.front() || t > tv.back())
            continue;
        if (tv[i] == t) {
            out[j] = vv[i];
            continue;
        }
        if (i + 1 >= tv.size() || tv[i + 1] - tv[i] > maxGap)
            continue;
        const double w = (t - tv[i]) / (tv[i + 1] - tv[i]);
        out[j] = vv[i] + w * (vv[i + 1] - vv[i]);
    }
    return out;
}

double laggedCorrelation(const std::vector<double>& a, const std::vector<double>& b, long lag) {
    const long na = static_cast<long>(a.size()), nb = static_cast<long>(b.size());
    const long k0 = std::max(0L, -lag), k1 = std::min(na, nb - lag);
    double n = 0, sa = 0, sb = 0;
    for (long k = k0; k < k1; ++k) {
        const double x = a[static_cast<std::size_t>(k)], y = b[static_cast<std::size_t>(k + lag)];
        if (std::isfinite(x) && std::isfinite(y)) {
            n += 1;
            sa += x;
            sb += y;
        }
    }
    if (n < 3)
        return kNaN;
    const double ma = sa / n, mb = sb / n;
    double saa = 0, sbb = 0, sab = 0;
    for (long k = k0; k < k1; ++k) {
        const double x = a[static_cast<std::size_t>(k)], y = b[static_cast<std::size_t>(k + lag)];
        if (std::isfinite(x) && std::isfinite(y)) {
            saa += (x - ma) * (x - ma);
            sbb += (y - mb) * (y - mb);
            sab += (x - ma) * (y - mb);
        }
    }
    if (saa <= 0 || sbb <= 0)
        return kNaN;
    return sab / std::sqrt(saa * sbb);
}

Comparison compareLog(const Profile& profile, const Log& log, const LogMap& map,
                      const CompareOptions& options, Messages& messages) {
    Comparison c;
    c.dt = profile.dt;
    const double dt = profile.dt;
    if (log.rows() < 2 || map.channels.empty() || profile.size == 0 || !(dt > 0))
        return c;
    const std::size_t Ns = profile.size;
    // The log's samples on the plan's grid, but only as many as a lag in range can meet (the
    // plan's length plus the largest lag): a log far longer than the plan, or a time column in
    // ms mapped as s, must not allocate its whole span (nor overflow the cast).
    const double lagLimit =
        options.lag_s ? std::fabs(*options.lag_s) : std::max(0.0, options.max_lag_s);
    const double span = std::floor(log.time.back() / dt + 1e-9) + 1;
    const double reach = static_cast<double>(Ns) + std::ceil(lagLimit / dt) + 1;
    const std::size_t Nm = static_cast<std::size_t>(std::min(span, reach));
    // Resample every channel; the simulated series in display units.
    std::vector<std::vector<double>> meas(map.channels.size()), sim(map.channels.size());
    std::vector<std::pair<double, double>> logGaps;
    for (std::size_t i = 0; i < map.channels.size(); ++i) {
        meas[i] = resample(log.time, log.values[i], dt, Nm, options.max_gap_s, &logGaps);
        const int col = profile.find(map.channels[i].channel);
        if (col < 0) {
            messages.add(
                {Severity::Error,
                 substitute(translate("Measurements", "channels.%1: the plan has no such channel"),
                            {map.channels[i].channel}),
                 -1, "channels." + map.channels[i].channel, std::nullopt, "compare.channel"});
            return c;
        }
        const auto& column = profile.columns[static_cast<std::size_t>(col)];
        const double scale = profile.layout.specs[static_cast<std::size_t>(col)].scale;
        sim[i].reserve(Ns);
        for (std::size_t k = 0; k < Ns; ++k)
            sim[i].push_back(column[static_cast<Eigen::Index>(k)] * scale);
    }
    // The reference channel.
    std::size_t ref = 0;
    if (!options.align.empty()) {
        std::vector<std::string_view> names;
        for (const MappedChannel& m : map.channels)
            names.push_back(m.channel);
        const auto it = std::find(names.begin(), names.end(), options.align);
        if (it == names.end()) {
            messages.add(
                {Severity::Error,
                 substitute(translate("Measurements", "--align: %1 is not a mapped channel%2"),
                            {options.align, didYouMean(options.align, names)}),
                 -1, "align", std::nullopt, "compare.align"});
            return c;
        }
        ref = static_cast<std::size_t>(it - names.begin());
    }
    // The lag: coarse on block means, then every Δt around the coarse optimum.
    long L = 0;
    if (options.lag_s) {
        L = std::lround(*options.lag_s / dt);
    } else {
        const long Lmax = std::max(0L, std::lround(options.max_lag_s / dt));
        const std::size_t D = static_cast<std::size_t>(std::max(1L, Lmax / 50));
        long coarse = 0;
        double best = -2;
        if (D > 1) {
            const std::vector<double> sd = decimate(sim[ref], D), md = decimate(meas[ref], D);
            const long lim = Lmax / static_cast<long>(D);
            for (long l = -lim; l <= lim; ++l) {
                const double r = laggedCorrelation(sd, md, l);
                if (std::isfinite(r) && r > best + 1e-15) {
                    best = r;
                    coarse = l;
                }
            }
        }
        const long lo =
            D > 1 ? std::max(-Lmax, coarse * static_cast<long>(D) - static_cast<long>(D)) : -Lmax;
        const long hi =
            D > 1 ? std::min(Lmax, coarse * static_cast<long>(D) + static_cast<long>(D)) : Lmax;
        best = -2;
        bool found = false;
        for (long l = lo; l <= hi; ++l) {
            const double r = laggedCorrelation(sim[ref], meas[ref], l);
            if (std::isfinite(r) && (r > best + 1e-15 || (std::fabs(r - best) <= 1e-15 &&
                                                          std::labs(l) < std::labs(L)))) {
                best = r;
                L = l;
                found = true;
            }
        }
        if (!found) {
            messages.add({Severity::Error,
                          substitute(translate("Measurements",
                                               "%1: no lag in ±%2 s gives a correlation (the "
                                               "channel is constant or the log and the plan do "
                                               "not overlap)"),
                                     {map.channels[ref].channel, formatNumber(options.max_lag_s)}),
                          -1, "align", std::nullopt, "compare.align"});
            return c;
        }
    }
    c.lag_s = static_cast<double>(L) * dt;
    const long k0 = std::max(0L, -L);
    const long k1 = std::min(static_cast<long>(Ns), static_cast<long>(Nm) - L);
    if (k1 - k0 < 2) {
        messages.add({Severity::Error,
                      substitute(translate("Measurements",
                                           "the log and the plan do not overlap at a lag of %1 s"),
                                 {formatNumber(c.lag_s)}),
                      -1, "lag", std::nullopt, "compare.overlap"});
        return c;
    }
    c.first = static_cast<std::size_t>(k0);
    c.t0 = static_cast<double>(k0) * dt;
    c.t1 = static_cast<double>(k1 - 1) * dt;
    // Gaps in plan time, merged, inside the overlap.
    std::sort(logGaps.begin(), logGaps.end());
    for (auto [a, b] : logGaps) {
        a = std::max(a - c.lag_s, c.t0);
        b = std::min(b - c.lag_s, c.t1);
        if (b <= a)
            continue;
        if (!c.gaps.empty() && a <= c.gaps.back().second)
            c.gaps.back().second = std::max(c.gaps.back().second, b);
        else
            c.gaps.emplace_back(a, b);
    }
    // Metrics.
    for (std::size_t i = 0; i < map.channels.size(); ++i) {
        ChannelMetrics m;
        m.channel = map.channels[i].channel;
        m.column = map.channels[i].column;
        // The overlap's samples, in the resampled series' own memory: s[k − k0] = sim[k] and
        // y[k − k0] = meas[k + L] for k in [k0, k1).
        const auto window = [k0, k1](std::vector<double>& v, long start) {
            v.erase(v.begin(), v.begin() + start);
            v.resize(static_cast<std::size_t>(k1 - k0));
            return std::move(v);
        };
        std::vector<double> s = window(sim[i], k0);
        std::vector<double> y = window(meas[i], k0 + L);
        double n = 0, se = 0, sa = 0, sb = 0, maxE = 0, sy = 0, ymin = 0, ymax = 0;
        double pn = 0, ps = 0, py = 0; // laggedCorrelation(s, y, 0)'s first pass, inline
        for (std::size_t k = 0; k < s.size(); ++k) {
            if (!std::isfinite(y[k]))
                continue;
            if (std::isfinite(s[k])) {
                pn += 1;
                ps += s[k];
                py += y[k];
            }
            const double e = s[k] - y[k];
            if (n == 0)
                ymin = ymax = y[k];
            n += 1;
            se += e * e;
            sa += std::fabs(e);
            sb += e;
            maxE = std::max(maxE, std::fabs(e));
            sy += y[k];
            ymin = std::min(ymin, y[k]);
            ymax = std::max(ymax, y[k]);
            m.peak_sim = std::max(m.peak_sim, std::fabs(s[k]));
            m.peak_meas = std::max(m.peak_meas, std::fabs(y[k]));
        }
        m.n = static_cast<std::size_t>(n);
        if (n > 0) {
            m.rmse = std::sqrt(se / n);
            m.mae = sa / n;
            m.bias = sb / n;
            m.max_abs_error = maxE;
            m.nrmse = ymax > ymin ? m.rmse / (ymax - ymin) : kNaN;
            // Σ(y − ȳ)² and the Pearson r of laggedCorrelation(s, y, 0) in one pass (the same
            // operations in the same order: the same numbers).
            const double ym = sy / n;
            const double ms = pn > 0 ? ps / pn : 0, my = pn > 0 ? py / pn : 0;
            double syy = 0, rss = 0, ryy = 0, rsy = 0;
            for (std::size_t k = 0; k < s.size(); ++k) {
                const double yk = y[k], sk = s[k];
                if (!std::isfinite(yk))
                    continue;
                syy += (yk - ym) * (yk - ym);
                if (std::isfinite(sk)) {
                    rss += (sk - ms) * (sk - ms);
                    ryy += (yk - my) * (yk - my);
                    rsy += (sk - ms) * (yk - my);
                }
            }
            m.r2 = syy > 0 ? 1 - se / syy : kNaN;
            m.r = pn < 3 || rss <= 0 || ryy <= 0 ? kNaN : rsy / std::sqrt(rss * ryy);
        }
        const int col = profile.find(m.channel);
        if (profile.layout.specs[static_cast<std::size_t>(col)].unit == "kW") {
            double es = 0, em = 0;
            for (std::size_t k = 0; k + 1 < s.size(); ++k)
                if (std::isfinite(y[k]) && std::isfinite(y[k + 1])) {
                    es += 0.5 * (s[k] + s[k + 1]) * dt;
                    em += 0.5 * (y[k] + y[k + 1]) * dt;
                }
            m.energy_sim_kWh = es / 3600;
            m.energy_meas_kWh = em / 3600;
            if (em != 0)
                m.energy_error = (es - em) / em;
        }
        c.channels.push_back(std::move(m));
        c.simulated.push_back(std::move(s));
        c.measured.push_back(std::move(y));
    }
    return c;
}

namespace {

json::Value numberOrNull(double v) {
    return std::isfinite(v) ? json::Value(v) : json::Value();
}
json::Value optionalNumber(const std::optional<double>& v) {
    return v ? numberOrNull(*v) : json::Value();
}

//! The metric keys of §4 in their order, each read from its member.
struct MetricKey {
    const char* key;
    double ChannelMetrics::*value;
    std::optional<double> ChannelMetrics::*optional;
};
constexpr MetricKey kMetricKeys[] = {
    {"rmse", &ChannelMetrics::rmse, nullptr},
    {"mae", &ChannelMetrics::mae, nullptr},
    {"max_abs_error", &ChannelMetrics::max_abs_error, nullptr},
    {"bias", &ChannelMetrics::bias, nullptr},
    {"nrmse", &ChannelMetrics::nrmse, nullptr},
    {"r", &ChannelMetrics::r, nullptr},
    {"r2", &ChannelMetrics::r2, nullptr},
    {"energy_sim_kWh", nullptr, &ChannelMetrics::energy_sim_kWh},
    {"energy_meas_kWh", nullptr, &ChannelMetrics::energy_meas_kWh},
    {"energy_error", nullptr, &ChannelMetrics::energy_error},
    {"peak_sim", &ChannelMetrics::peak_sim, nullptr},
    {"peak_meas", &ChannelMetrics::peak_meas, nullptr},
};

} // namespace

json::Value comparisonJson(const Comparison& c, const std::string& plan, const std::string& log) {
    json::Value o{json::Object{}};
    o.set("format", "lpg-comparison");
    o.set("version", 1);
    o.set("plan", plan);
    o.set("log", log);
    o.set("lag_s", c.lag_s);
    o.set("window_s", json::Value(json::Array{json::Value(c.t0), json::Value(c.t1)}));
    json::Array gaps;
    for (const auto& [a, b] : c.gaps)
        gaps.push_back(json::Value(json::Array{json::Value(a), json::Value(b)}));
    o.set("gaps", json::Value(std::move(gaps)));
    json::Array channels;
    for (const ChannelMetrics& m : c.channels) {
        json::Value v{json::Object{}};
        v.set("channel", m.channel);
        v.set("column", m.column);
        v.set("n", static_cast<double>(m.n));
        for (const MetricKey& k : kMetricKeys)
            v.set(k.key, k.value ? numberOrNull(m.*k.value) : optionalNumber(m.*k.optional));
        channels.push_back(std::move(v));
    }
    o.set("channels", json::Value(std::move(channels)));
    return o;
}

std::string comparisonCsv(const Comparison& c) {
    std::string out = "time_s";
    for (const ChannelMetrics& m : c.channels) {
        for (const char* suffix : {"", "_measured", "_error"}) {
            out += ',';
            out += m.channel;
            out += suffix;
        }
    }
    out += '\n';
    const std::size_t n = c.simulated.empty() ? 0 : c.simulated.front().size();
    for (std::size_t k = 0; k < n; ++k) {
        out += formatRoundedPoint(static_cast<double>(c.first + k) * c.dt, 12);
        for (std::size_t i = 0; i < c.channels.size(); ++i) {
            const double s = c.simulated[i][k], y = c.measured[i][k];
            out += ',';
            appendShortest(out, s);
            out += ',';
            if (std::isfinite(y))
                appendShortest(out, y);
            out += ',';
            if (std::isfinite(y))
                appendShortest(out, s - y);
        }
        out += '\n';
    }
    return out;
}

} // namespace lpg::meas
