#pragma once

// The component models of the powertrain layer (powertrain.md §1.2, §2.1–§2.4): the pump and
// motor loss model, the Willans line of a combustion engine with its lug curve, the fuels, the
// e-machine and inverter efficiency, the battery chemistries, the fuel cell's system efficiency.
// Pure functions of their inputs, SI units.

#include "powertrain/powertrainconfig.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <span>

namespace lpg::pt {

// --- §1.2 pumps and motors ---------------------------------------------------------------------

//! A hydraulic unit: rated flow Q_r = D_max·ω_r [m³/s], rated pressure p_r [Pa], coefficients.
struct HydraulicUnit {
    double Q_r = 0; //!< [m³/s]
    double p_r = 0; //!< [Pa]
    double C_s = 0, C_f = 0, phi0 = 0, C_v = 0;
};

//! The operating point of a unit: geometric flow, speed and displacement fractions, loss.
struct UnitPoint {
    double Q_geo = 0;   //!< geometric flow [m³/s]
    double s = 0;       //!< speed fraction n/n_r [-]
    double x = 0;       //!< displacement fraction [-]
    double P_loss = 0;  //!< [W]
    double P_shaft = 0; //!< shaft power, + into the unit [W]
    bool over = false;  //!< x or s above 1: the flow demand exceeds the unit
};

//! P_loss = Q_r·p_r·[C_s·p̂² + C_f·p̂·ŝ·(φ0 + (1 − φ0)·x) + C_v·ŝ²] (McCandlish–Dorey form).
double unitLoss(const HydraulicUnit& u, double p, double s, double x);
//! Leakage Q_L = C_s·Q_r·p̂ [m³/s].
inline double leakage(const HydraulicUnit& u, double p) {
    return u.p_r > 0 ? u.C_s * u.Q_r * p / u.p_r : 0.0;
}
//! A variable-displacement pump at the speed fraction s delivering Q at p:
//! Q_geo = Q + Q_L, x = Q_geo/(s·Q_r), P_shaft = p·Q + P_loss.
UnitPoint variablePump(const HydraulicUnit& u, double p, double Q, double s);
//! A fixed-displacement unit at variable speed (x = 1, ŝ = Q_geo/Q_r; a pump with a floor
//! speed fraction `sMin`): as a pump (P_h ≥ 0) Q_geo = Q + Q_L, P_shaft = p·Q + P_loss; as a
//! motor Q_geo = Q − Q_L, P_shaft = −p·Q + P_loss.
UnitPoint fixedUnit(const HydraulicUnit& u, double p, double Q, bool pumping, double sMin = 0);
//! Total efficiency p·Q/P_shaft of a variable pump at (x, p̂) and full speed (for checks).
double pumpEfficiency(const HydraulicUnit& u, double x, double pHat);

// --- §2.1 combustion engine ------------------------------------------------------------------

//! Fuel power P_f = max(0, P_0(n̂) + P_e/η_i), P_0 = P_r·(a0 + a1·n̂) [W]; n̂ = n/n_r.
double fuelPower(const EngineParams& e, double P_e, double nHat);
//! Friction power P_0(n̂) [W].
double frictionPower(const EngineParams& e, double nHat);
//! Engine speed [rpm] at shaft power P_e [W]: n_work (constant) or the droop line
//! n = n_hi − (n_hi − n_r)·P_e/P_r, n_hi = 1.07·n_r.
double engineSpeed(const EngineParams& e, double P_e);
//! The generic lug curve: T_max/T_r at n̂ = 0.45 … 1.07 (T_r = P_r/ω_r), linear between.
double maxTorque(const EngineParams& e, double n_rpm);
//! The lug curve's points (speed [rpm], torque [N m]) for the NRTC header.
std::array<std::array<double, 2>, 6> lugCurve(const EngineParams& e);

struct FuelData {
    double rho_kg_l = 0;          //!< density [kg/l] (0 for H₂)
    double LHV_J_kg = 0;          //!< lower heating value [J/kg]
    double co2_fossil_kg_l = 0;   //!< tailpipe fossil CO₂ [kg/l]
    double co2_biogenic_kg_l = 0; //!< biogenic CO₂ [kg/l]
};
FuelData fuelData(Fuel f);

// --- §2.2 e-machine and inverter -------------------------------------------------------------

namespace detail {

//! FASTSim's "large" motor curve raised to a 0.95 peak: η at |P_m|/P_r (linear between).
inline constexpr std::array<double, 11> kEmLoad{0,   .02, .04, .06, .08, .10,
                                                .20, .40, .60, .80, 1.0};
inline constexpr std::array<double, 11> kEmEta{.84, .86, .88, .90, .91, .92,
                                               .94, .95, .95, .94, .93};
//! The curve as a sum of hinges, η(x) = η_0 + s_0·x + Σ_i (s_i − s_(i−1))·max(0, x − x_i)
//! (s_i the slope after point i): no search and no table lookup, so the per-sample loops that
//! call it vectorize.
inline constexpr std::array<double, 10> kEmSlope = [] {
    std::array<double, 10> s{};
    for (std::size_t i = 0; i < s.size(); ++i)
        s[i] = (kEmEta[i + 1] - kEmEta[i]) / (kEmLoad[i + 1] - kEmLoad[i]);
    return s;
}();
//! The hinges whose slope change is not exactly zero (a zero one adds exactly 0: skipped).
inline constexpr std::size_t kEmHinges = [] {
    std::size_t n = 0;
    for (std::size_t i = 1; i < kEmSlope.size(); ++i)
        n += kEmSlope[i] - kEmSlope[i - 1] != 0 ? 1 : 0;
    return n;
}();
inline constexpr std::array<double, kEmHinges> kEmHingeStep = [] {
    std::array<double, kEmHinges> d{};
    std::size_t n = 0;
    for (std::size_t i = 1; i < kEmSlope.size(); ++i)
        if (kEmSlope[i] - kEmSlope[i - 1] != 0)
            d[n++] = kEmSlope[i] - kEmSlope[i - 1];
    return d;
}();
inline constexpr std::array<double, kEmHinges> kEmHingeAt = [] {
    std::array<double, kEmHinges> d{};
    std::size_t n = 0;
    for (std::size_t i = 1; i < kEmSlope.size(); ++i)
        if (kEmSlope[i] - kEmSlope[i - 1] != 0)
            d[n++] = kEmLoad[i];
    return d;
}();

} // namespace detail

//! η(|P_m|/P_r), linear in FASTSim's "large" motor curve raised to a 0.95 peak (− `minus`);
//! constant beyond full load.
inline double eMachineEfficiency(double load, double minus = 0) {
    using namespace detail;
    const double a = std::fabs(load);
    const double x = a > 0 ? (a < 1 ? a : 1.0) : 0.0;
    double eta = kEmEta[0] + kEmSlope[0] * x;
    for (std::size_t j = 0; j < kEmHinges; ++j)
        eta += kEmHingeStep[j] * std::max(0.0, x - kEmHingeAt[j]);
    return eta - minus;
}

//! Electric power of a machine with mechanical power P_m (+ motoring) [W]: P_m/η + P_nl
//! motoring, P_m·η + P_nl generating.
double eMachinePower(double P_m, double P_r, double P_nl, double minus = 0);

// --- §2.3 battery ------------------------------------------------------------------------------

struct ChemistryData {
    double Wh_kg = 0, Wh_l = 0, DoD = 0, r_1C = 0;
    double c_cont = 0, c_peak = 0, c_charge = 0; //!< discharge continuous/peak, charge [1/h]
    double eta_recharge = 0;                     //!< charger to cells [-]
};
ChemistryData chemistryData(Chemistry c);

// --- §2.4 fuel cell ----------------------------------------------------------------------------

//! Net system efficiency η_FC(P/P_FC,r) (ANL 50 kW data, ADVISOR), linear between the points.
double fuelCellEfficiency(double load);

constexpr double kH2LHV = 120e6;    //!< [J/kg]
constexpr double kSoHEoL = 0.8;     //!< state of health at the end of life [-]
constexpr double kEtaGrid = 0.97;   //!< cable-fed supply [-]
constexpr double kEtaFcMean = 0.55; //!< η̄_FC of the SoC-corrected hydrogen [-]

} // namespace lpg::pt
