// Fuzz target: the measured-log reader (measurements.md §1) on arbitrary bytes, with a fixed
// mapping (time "t" in s, ms and ISO 8601; channels "A" → a_deg and "B" → b_kW), then the
// compare (§2) of what it read against a small synthetic profile, previewLog() and
// parseIso8601(). The input is written to a temporary file once per run (the reader streams
// from files). Invariants: every message has a text; a log read without errors has ≥ 2 rows, t =
// 0 at the first, strictly increasing times (t − t0 may overflow to ∞ for absurd
// inputs such as ±1e308 s) and one finite-or-NaN value per channel and
// row; a log with errors is empty and its message names the file; a comparison without errors
// has its window inside the plan, its gaps inside the window and n within the window, and its
// JSON and CSV can be written.

#include "measure/compare.h"
#include "measure/logmap.h"
#include "measure/logreader.h"

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

void checkMessages(const lpg::Messages& m) {
    for (const lpg::Message& msg : m.items())
        if (msg.text.empty())
            std::abort();
}

const std::string& tempPath() {
    static const std::string p = "/tmp/lpg_fuzz_logreader_" + std::to_string(::getpid()) + ".csv";
    return p;
}

lpg::meas::LogMap mapping(lpg::meas::TimeUnit unit) {
    lpg::meas::LogMap m;
    m.time_column = "t";
    m.time_unit = unit;
    m.channels.push_back({"a_deg", "A", "", 1, 0});
    m.channels.push_back({"b_kW", "B", "", 0.001, 1});
    return m;
}

//! 3 s at 100 Hz: a_deg a sine [deg], b_kW a ramp [kW].
const lpg::Profile& profile() {
    static const lpg::Profile p = [] {
        lpg::Profile q;
        q.dt = 0.01;
        q.size = 300;
        for (const char* name : {"time_s", "a_deg", "b_kW"}) {
            lpg::ChannelSpec s;
            s.name = name;
            s.unit = name[0] == 'a' ? "deg" : name[0] == 'b' ? "kW" : "s";
            q.layout.specs.push_back(s);
        }
        q.columns.resize(3);
        for (auto& c : q.columns)
            c.resize(300);
        for (int k = 0; k < 300; ++k) {
            q.columns[0][k] = k * 0.01;
            q.columns[1][k] = 10 * std::sin(k * 0.05);
            q.columns[2][k] = 0.1 * k - 5;
        }
        return q;
    }();
    return p;
}

void checkComparison(const lpg::meas::Comparison& c, const lpg::meas::LogMap& map) {
    const double end = (profile().size - 1) * profile().dt;
    if (c.channels.size() != map.channels.size() || !(c.t0 >= 0) || !(c.t1 <= end + 1e-9) ||
        !(c.t0 <= c.t1))
        __builtin_trap();
    const std::size_t window = static_cast<std::size_t>(std::lround((c.t1 - c.t0) / c.dt)) + 1;
    for (const auto& [a, b] : c.gaps)
        if (!(a >= c.t0 - 1e-9) || !(b <= c.t1 + 1e-9) || !(a < b))
            __builtin_trap();
    for (std::size_t i = 0; i < c.channels.size(); ++i) {
        const lpg::meas::ChannelMetrics& m = c.channels[i];
        if (m.n > window || c.simulated[i].size() != window || c.measured[i].size() != window)
            __builtin_trap();
        // Values near 1e308 may overflow the sums to ∞ (written as null), never to NaN.
        if (m.n > 0 && (!(m.rmse >= 0) || !(m.mae >= 0) ||
                        (std::isfinite(m.mae) && m.max_abs_error < m.mae * 0.999)))
            __builtin_trap();
    }
    const lpg::json::Value j = lpg::meas::comparisonJson(c, "plan", "log");
    const std::string csv = lpg::meas::comparisonCsv(c);
    if (!j.isObject() || csv.empty())
        __builtin_trap();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace lpg;
    const std::string& path = tempPath();
    {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        if (!f)
            std::abort();
        if (size > 0 && std::fwrite(data, 1, size, f) != size)
            std::abort();
        std::fclose(f);
    }
    for (meas::TimeUnit unit :
         {meas::TimeUnit::Seconds, meas::TimeUnit::Milliseconds, meas::TimeUnit::Iso8601}) {
        const meas::LogMap map = mapping(unit);
        Messages m;
        const meas::Log log = meas::readLog(path, map, m);
        checkMessages(m);
        if (m.hasErrors()) {
            if (!log.time.empty() || !log.values.empty())
                __builtin_trap();
            for (const Message& msg : m.items())
                if (msg.text.rfind(path, 0) != 0)
                    __builtin_trap();
            continue;
        }
        if (log.rows() < 2 || log.time[0] != 0 || log.values.size() != map.channels.size())
            __builtin_trap();
        for (std::size_t k = 1; k < log.rows(); ++k)
            if (!(log.time[k] > log.time[k - 1]))
                __builtin_trap();
        for (const auto& v : log.values) {
            if (v.size() != log.rows())
                __builtin_trap();
            for (double x : v)
                if (std::isinf(x))
                    __builtin_trap();
        }
        for (int variant = 0; variant < 2; ++variant) {
            meas::CompareOptions opt;
            opt.max_lag_s = 0.5;
            if (variant == 1)
                opt.lag_s = 0.25;
            Messages cm;
            const meas::Comparison c = meas::compareLog(profile(), log, map, opt, cm);
            checkMessages(cm);
            if (!cm.hasErrors())
                checkComparison(c, map);
        }
    }
    Messages pm;
    const meas::LogPreview p = meas::previewLog(path, 20, pm);
    checkMessages(pm);
    if (!pm.hasErrors() && p.rows.size() > 20)
        __builtin_trap();
    // parseIso8601 on the first line (and on the whole input, bounded).
    const std::string text(reinterpret_cast<const char*>(data), std::min<std::size_t>(size, 256));
    for (const std::string& s : {text.substr(0, text.find('\n')), text}) {
        double seconds = 0;
        if (meas::parseIso8601(s, seconds) && !std::isfinite(seconds))
            __builtin_trap();
    }
    return 0;
}
