#include "powertrain/nrtc.h"

#include "powertrain/components.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace lpg::pt {

double maximumTestSpeed(const EngineParams& e) {
    double best = -1, mts = e.n_r_rpm;
    const double omegaR = e.n_r_rpm * std::numbers::pi / 30;
    const double P_r = maxTorque(e, e.n_r_rpm) * omegaR;
    for (double n = 0.45 * e.n_r_rpm; n <= 1.07 * e.n_r_rpm; n += 0.1) {
        const double P = maxTorque(e, n) * n * std::numbers::pi / 30;
        const double nh = n / e.n_r_rpm, ph = P / P_r;
        const double v = nh * nh + ph * ph;
        if (v > best) {
            best = v;
            mts = n;
        }
    }
    return mts;
}

NrtcExport nrtcExport(const EngineParams& e, const EngineSeconds& s) {
    NrtcExport x;
    x.engine = e;
    x.mts_rpm = maximumTestSpeed(e);
    const double span = x.mts_rpm - e.n_idle_rpm;
    for (std::size_t k = 0; k < s.P_e.size(); ++k) {
        NrtcRow r;
        r.time_s = static_cast<double>(k);
        const double n = s.n[k];
        r.speed_pct = span > 0 ? 100 * (n - e.n_idle_rpm) / span : 0.0;
        const double omega = n * std::numbers::pi / 30;
        r.motoring = !(s.P_e[k] > 0);
        const double Tmax = maxTorque(e, n);
        r.torque_pct = !r.motoring && Tmax > 0 && omega > 0 ? 100 * s.P_e[k] / omega / Tmax : 0.0;
        x.rows.push_back(r);
    }
    // ISO 8178-4 C1: rated speed at 100/75/50/10 %, intermediate speed (the lug curve's torque
    // peak, 0.70·n_r) at 100/75/50 %, idle.
    const double rated = span > 0 ? 100 * (e.n_r_rpm - e.n_idle_rpm) / span : 100.0;
    const double inter = span > 0 ? 100 * (0.70 * e.n_r_rpm - e.n_idle_rpm) / span : 50.0;
    x.modes = {{{rated, 100, 0.15},
                {rated, 75, 0.15},
                {rated, 50, 0.15},
                {rated, 10, 0.10},
                {inter, 100, 0.10},
                {inter, 75, 0.10},
                {inter, 50, 0.10},
                {0, 0, 0.15}}};
    for (const NrtcRow& r : x.rows) {
        std::size_t best = 7; // motoring seconds count as idle
        if (!r.motoring) {
            double d = std::numeric_limits<double>::infinity();
            for (std::size_t m = 0; m < x.modes.size(); ++m) {
                const double dn = r.speed_pct - x.modes[m].speed_pct;
                const double dT = r.torque_pct - x.modes[m].torque_pct;
                if (dn * dn + dT * dT < d) {
                    d = dn * dn + dT * dT;
                    best = m;
                }
            }
        }
        x.modes[best].share += 1;
    }
    if (!x.rows.empty())
        for (C1Mode& m : x.modes)
            m.share /= static_cast<double>(x.rows.size());
    return x;
}

std::string nrtcCsv(const NrtcExport& x) {
    std::string s;
    char buf[160];
    auto line = [&](const char* fmt, auto... args) {
        std::snprintf(buf, sizeof buf, fmt, args...);
        s += buf;
    };
    line("# n_idle_rpm: %.10g\n", x.engine.n_idle_rpm);
    line("# mts_rpm: %.10g\n", x.mts_rpm);
    line("# n_r_rpm: %.10g\n", x.engine.n_r_rpm);
    line("# P_r_kW: %.10g\n", x.engine.P_r_kW);
    const auto lug = lugCurve(x.engine);
    s += "# lug_curve_n_rpm: ";
    for (std::size_t i = 0; i < lug.size(); ++i)
        line(i ? ", %.10g" : "%.10g", lug[i][0]);
    s += "\n# lug_curve_T_Nm: ";
    for (std::size_t i = 0; i < lug.size(); ++i)
        line(i ? ", %.10g" : "%.10g", lug[i][1]);
    s += "\n# c1_modes (speed_pct, torque_pct, weight, time_share): ";
    for (std::size_t i = 0; i < x.modes.size(); ++i)
        line(i ? "; %.6g %.6g %.2f %.6g" : "%.6g %.6g %.2f %.6g", x.modes[i].speed_pct,
             x.modes[i].torque_pct, x.modes[i].weight, x.modes[i].share);
    s += "\ntime_s,speed_pct,torque_pct\n";
    for (const NrtcRow& r : x.rows) {
        if (r.motoring)
            line("%.10g,%.8g,M\n", r.time_s, r.speed_pct);
        else
            line("%.10g,%.8g,%.8g\n", r.time_s, r.speed_pct, r.torque_pct);
    }
    return s;
}

} // namespace lpg::pt
