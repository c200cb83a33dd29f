#include "powertrain/components.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lpg::pt {

namespace {

//! y(x) linear between the points (xs ascending), constant outside.
template <std::size_t N>
double interpolate(const std::array<double, N>& xs, const std::array<double, N>& ys, double x) {
    if (!(x > xs[0]))
        return ys[0];
    for (std::size_t i = 1; i < N; ++i)
        if (x <= xs[i])
            return ys[i - 1] + (ys[i] - ys[i - 1]) * (x - xs[i - 1]) / (xs[i] - xs[i - 1]);
    return ys[N - 1];
}

} // namespace

double unitLoss(const HydraulicUnit& u, double p, double s, double x) {
    if (!(u.Q_r > 0 && u.p_r > 0))
        return 0;
    const double ph = p / u.p_r;
    return u.Q_r * u.p_r *
           (u.C_s * ph * ph + u.C_f * ph * s * (u.phi0 + (1 - u.phi0) * x) + u.C_v * s * s);
}

UnitPoint variablePump(const HydraulicUnit& u, double p, double Q, double s) {
    UnitPoint r;
    r.s = s;
    r.Q_geo = Q + leakage(u, p);
    r.x = s > 0 && u.Q_r > 0 ? r.Q_geo / (s * u.Q_r) : 0.0;
    r.over = r.x > 1 + 1e-12;
    r.P_loss = unitLoss(u, p, s, std::min(r.x, 1.0));
    r.P_shaft = p * Q + r.P_loss;
    return r;
}

UnitPoint fixedUnit(const HydraulicUnit& u, double p, double Q, bool pumping, double sMin) {
    UnitPoint r;
    r.x = 1;
    const double QL = leakage(u, p);
    r.Q_geo = pumping ? Q + QL : std::max(0.0, Q - QL);
    r.s = u.Q_r > 0 ? std::max(sMin, r.Q_geo / u.Q_r) : 0.0;
    r.over = r.s > 1 + 1e-12;
    r.P_loss = unitLoss(u, p, r.s, 1.0);
    r.P_shaft = (pumping ? p * Q : -p * Q) + r.P_loss;
    return r;
}

double pumpEfficiency(const HydraulicUnit& u, double x, double pHat) {
    const double p = pHat * u.p_r;
    const double Q = x * u.Q_r - leakage(u, p);
    const double loss = unitLoss(u, p, 1.0, x);
    return p * Q / (p * Q + loss);
}

double frictionPower(const EngineParams& e, double nHat) {
    return e.P_r_kW * 1e3 * (e.a0 + e.a1 * nHat);
}

double fuelPower(const EngineParams& e, double P_e, double nHat) {
    return std::max(0.0, frictionPower(e, nHat) + P_e / e.eta_i);
}

double engineSpeed(const EngineParams& e, double P_e) {
    if (e.speed == EngineSpeed::Constant)
        return e.n_work_rpm;
    const double nHi = 1.07 * e.n_r_rpm;
    const double load = std::clamp(P_e / (e.P_r_kW * 1e3), 0.0, 1.0);
    return nHi - (nHi - e.n_r_rpm) * load;
}

double maxTorque(const EngineParams& e, double n_rpm) {
    static constexpr std::array<double, 6> n{0.45, 0.55, 0.70, 0.85, 1.00, 1.07};
    static constexpr std::array<double, 6> t{0.75, 0.95, 1.20, 1.18, 1.00, 0.0};
    const double omega_r = e.n_r_rpm * std::numbers::pi / 30;
    const double T_r = e.P_r_kW * 1e3 / omega_r;
    const double nHat = n_rpm / e.n_r_rpm;
    if (nHat > 1.07)
        return 0;
    return T_r * interpolate(n, t, nHat);
}

std::array<std::array<double, 2>, 6> lugCurve(const EngineParams& e) {
    static constexpr std::array<double, 6> n{0.45, 0.55, 0.70, 0.85, 1.00, 1.07};
    std::array<std::array<double, 2>, 6> c{};
    for (std::size_t i = 0; i < n.size(); ++i)
        c[i] = {n[i] * e.n_r_rpm, maxTorque(e, n[i] * e.n_r_rpm)};
    return c;
}

FuelData fuelData(Fuel f) {
    switch (f) {
    case Fuel::Diesel:
        return {0.832, 43.0e6, 2.65, 0};
    case Fuel::GasOil:
        return {0.854, 42.6e6, 2.76, 0};
    case Fuel::Hvo:
        return {0.78, 44.0e6, 0, 2.43};
    case Fuel::H2:
        return {0, kH2LHV, 0, 0};
    }
    return {};
}

double eMachinePower(double P_m, double P_r, double P_nl, double minus) {
    const double eta = eMachineEfficiency(P_r > 0 ? P_m / P_r : 0.0, minus);
    return (P_m >= 0 ? P_m / eta : P_m * eta) + P_nl;
}

ChemistryData chemistryData(Chemistry c) {
    switch (c) {
    case Chemistry::Lfp:
        return {120, 200, 0.90, 0.03, 1.0, 2.0, 0.5, 0.92};
    case Chemistry::Nmc:
        return {140, 250, 0.85, 0.03, 1.5, 3.0, 0.7, 0.92};
    case Chemistry::LeadAcid:
        return {30, 80, 0.80, 0.05, 0.3, 1.0, 0.2, 0.80};
    }
    return {};
}

double fuelCellEfficiency(double load) {
    static constexpr std::array<double, 9> x{0, .04, .10, .15, .20, .40, .60, .80, 1.0};
    static constexpr std::array<double, 9> y{.10, .33, .492, .533, .559, .596, .591, .562, .508};
    return interpolate(x, y, load);
}

} // namespace lpg::pt
