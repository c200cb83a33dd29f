#include "powertrain/powertrainconfig.h"

#include "machines/machinebase.h"

#include <array>

namespace lpg::pt {

namespace {

constexpr std::array kSupplies = {Supply::OpenCentre, Supply::LoadSensing,
                                  Supply::ElectroHydraulic};
constexpr std::array kDrives = {Drive::Diesel,  Drive::Hvo,  Drive::H2Engine, Drive::DieselElectric,
                                Drive::Battery, Drive::Grid, Drive::FuelCell};

template <class E, std::size_t N>
bool parseName(std::string_view s, E& out, const std::array<E, N>& all,
               std::string_view (*name)(E)) {
    for (E e : all)
        if (name(e) == s) {
            out = e;
            return true;
        }
    return false;
}

// Choice bindings: the keyword lists and the member they set.
template <class E, std::size_t N>
struct Keywords {
    std::array<E, N> values;
    std::array<std::string_view, N> names;
    std::string_view name(E e) const {
        for (std::size_t i = 0; i < N; ++i)
            if (values[i] == e)
                return names[i];
        return names[0];
    }
    bool parse(std::string_view s, E& out) const {
        for (std::size_t i = 0; i < N; ++i)
            if (names[i] == s) {
                out = values[i];
                return true;
            }
        return false;
    }
    std::vector<std::string_view> list() const { return {names.begin(), names.end()}; }
};

constexpr Keywords<Fuel, 4> kFuels{{Fuel::Diesel, Fuel::GasOil, Fuel::Hvo, Fuel::H2},
                                   {"diesel", "gas_oil", "hvo", "h2"}};
constexpr Keywords<EngineSpeed, 2> kSpeeds{{EngineSpeed::Constant, EngineSpeed::Droop},
                                           {"constant", "droop"}};
constexpr Keywords<PumpDrive, 2> kPumpDrives{{PumpDrive::ConstantSpeed, PumpDrive::VariableSpeed},
                                             {"constant_speed", "variable_speed"}};
constexpr Keywords<Chemistry, 3> kChemistries{{Chemistry::Lfp, Chemistry::Nmc, Chemistry::LeadAcid},
                                              {"lfp", "nmc", "lead_acid"}};

using C = PowertrainConfig;

#define LPG_PT_NUMBER(member, ...)                                                                 \
    PowertrainParam {                                                                              \
        __VA_ARGS__, [](C& c) -> double* { return &c.member; }, nullptr, nullptr                   \
    }

#define LPG_PT_CHOICE(member, table, ...)                                                          \
    PowertrainParam {                                                                              \
        __VA_ARGS__, nullptr,                                                                      \
            [](const C& c) -> std::string { return std::string(table.name(c.member)); },           \
            [](C& c, std::string_view v) { return table.parse(v, c.member); }                      \
    }

ParamSpec num(std::string_view key, std::string_view group, std::string_view label,
              std::string_view symbol, std::string_view unit, double min, double max, bool minOpen,
              std::string_view help) {
    return spec::number(key, group, label, symbol, unit, min, max, minOpen, ScaleLaw::None, help);
}

ParamSpec efficiency(std::string_view key, std::string_view group, std::string_view label,
                     std::string_view symbol, std::string_view help) {
    return num(key, group, label, symbol, "", 0, 1, true, help);
}

ParamSpec keywords(std::string_view key, std::string_view group, std::string_view label,
                   std::vector<std::string_view> choices, std::string_view help) {
    return spec::choice(key, group, label, std::move(choices), help);
}

std::vector<std::string_view> supplyNames() {
    std::vector<std::string_view> v;
    for (Supply s : kSupplies)
        v.push_back(supplyName(s));
    return v;
}

std::vector<std::string_view> driveNames() {
    std::vector<std::string_view> v;
    for (Drive d : kDrives)
        v.push_back(driveName(d));
    return v;
}

} // namespace

std::string_view supplyName(Supply s) {
    switch (s) {
    case Supply::OpenCentre:
        return "open_centre";
    case Supply::LoadSensing:
        return "load_sensing";
    case Supply::ElectroHydraulic:
        return "electro_hydraulic";
    }
    return "load_sensing";
}

std::string_view driveName(Drive d) {
    switch (d) {
    case Drive::Diesel:
        return "diesel";
    case Drive::Hvo:
        return "hvo";
    case Drive::H2Engine:
        return "h2_engine";
    case Drive::DieselElectric:
        return "diesel_electric";
    case Drive::Battery:
        return "battery";
    case Drive::Grid:
        return "grid";
    case Drive::FuelCell:
        return "fuel_cell";
    }
    return "diesel";
}

std::span<const Supply> allSupplies() {
    return kSupplies;
}

std::span<const Drive> allDrives() {
    return kDrives;
}

bool parseSupply(std::string_view s, Supply& out) {
    return parseName(s, out, kSupplies, supplyName);
}

bool parseDrive(std::string_view s, Drive& out) {
    return parseName(s, out, kDrives, driveName);
}

bool isEngineDrive(Drive d) {
    return d == Drive::Diesel || d == Drive::Hvo || d == Drive::H2Engine;
}

bool isBusDrive(Drive d) {
    return !isEngineDrive(d);
}

std::span<const PowertrainParam> powertrainParams() {
    static const std::vector<PowertrainParam> table = {
        PowertrainParam{keywords("supply", "Hydraulic supply", "Supply", supplyNames(),
                                 "open_centre: one pump, open-centre valves; load_sensing: one "
                                 "pump, load-sensing control; electro_hydraulic: a pump and "
                                 "e-machine per actuator on a DC bus (powertrain.md §1.3)."),
                        nullptr, [](const C& c) { return std::string(supplyName(c.supply)); },
                        [](C& c, std::string_view v) { return parseSupply(v, c.supply); }},
        PowertrainParam{keywords("drive", "Prime mover", "Drive", driveNames(),
                                 "The prime mover and its energy carrier: a diesel, HVO or H₂ "
                                 "engine on the shaft; diesel-electric, battery, cable (grid) or "
                                 "fuel cell on a DC bus (powertrain.md §2)."),
                        nullptr, [](const C& c) { return std::string(driveName(c.drive)); },
                        [](C& c, std::string_view v) { return parseDrive(v, c.drive); }},
        LPG_PT_CHOICE(fuel, kFuels,
                      keywords("fuel", "Prime mover", "Fuel", kFuels.list(),
                               "Fuel of a combustion engine: density, heating value and CO₂ "
                               "(diesel EN 590, gas oil, HVO, hydrogen).")),
        LPG_PT_NUMBER(engine.P_r_kW, num("engine.P_r_kW", "Engine", "Rated power", "P_r", "kW", 0,
                                         1e5, true, "Rated power of the combustion engine.")),
        LPG_PT_NUMBER(engine.n_r_rpm, num("engine.n_r_rpm", "Engine", "Rated speed", "n_r", "rpm",
                                          0, 1e5, true, "Speed at rated power.")),
        LPG_PT_NUMBER(engine.n_work_rpm,
                      num("engine.n_work_rpm", "Engine", "Working speed", "n_work", "rpm", 0, 1e5,
                          true, "Speed the engine holds with the constant-speed control.")),
        LPG_PT_NUMBER(engine.n_idle_rpm,
                      num("engine.n_idle_rpm", "Engine", "Low idle", "n_idle", "rpm", 0, 1e5, true,
                          "Idle speed: the rest of the shift and the NRTC's 0 %.")),
        LPG_PT_CHOICE(engine.speed, kSpeeds,
                      keywords("engine.speed", "Engine", "Speed control", kSpeeds.list(),
                               "constant: the working speed; droop: n = n_hi − (n_hi − n_r)·P/P_r "
                               "with n_hi = 1.07·n_r.")),
        LPG_PT_NUMBER(engine.eta_i,
                      efficiency("engine.eta_i", "Engine", "Indicated efficiency", "η_i",
                                 "Slope of the Willans line: P_f = P_0 + P_e/η_i.")),
        LPG_PT_NUMBER(engine.a0,
                      num("engine.a0", "Engine", "Friction at zero speed", "a_0", "", 0, 1, false,
                          "P_0 = P_r·(a_0 + a_1·n̂): the fuel power at no load.")),
        LPG_PT_NUMBER(engine.a1, num("engine.a1", "Engine", "Friction per speed", "a_1", "", 0, 1,
                                     false, "Speed-proportional part of the friction power P_0.")),
        LPG_PT_NUMBER(pump.Q_r_l_min,
                      num("pump.Q_r_l_min", "Pump", "Rated flow", "Q_r", "l/min", 0, 1e5, true,
                          "D_max·ω_r of the pump (or of each EH unit).")),
        LPG_PT_NUMBER(pump.p_r_bar, num("pump.p_r_bar", "Pump", "Rated pressure", "p_r", "bar", 0,
                                        2000, true, "Pressure the loss coefficients refer to.")),
        LPG_PT_NUMBER(pump.C_s, num("pump.C_s", "Pump", "Leakage coefficient", "C_s", "", 0, 1,
                                    false, "Laminar leakage Q_L = C_s·Q_r·p̂.")),
        LPG_PT_NUMBER(pump.C_f, num("pump.C_f", "Pump", "Friction coefficient", "C_f", "", 0, 1,
                                    false, "Coulomb friction ∝ pressure.")),
        LPG_PT_NUMBER(pump.phi0,
                      num("pump.phi0", "Pump", "Friction share at zero displacement", "φ0", "", 0,
                          1, false, "Friction at x = 0 relative to full displacement.")),
        LPG_PT_NUMBER(pump.C_v, num("pump.C_v", "Pump", "Viscous drag coefficient", "C_v", "", 0, 1,
                                    false, "Viscous drag ∝ speed².")),
        LPG_PT_CHOICE(pump.drive, kPumpDrives,
                      keywords("pump.drive", "Pump", "Pump drive", kPumpDrives.list(),
                               "constant_speed: a variable pump at the engine's or e-motor's "
                               "speed; variable_speed: an e-motor turns a fixed pump as fast as "
                               "the flow needs.")),
        LPG_PT_NUMBER(ls.dp_bar, num("ls.dp_bar", "Load sensing", "Margin", "Δp_LS", "bar", 0, 100,
                                     false, "Pump pressure above the highest load.")),
        LPG_PT_NUMBER(ls.p_standby_bar,
                      num("ls.p_standby_bar", "Load sensing", "Standby pressure", "p_sb", "bar", 0,
                          100, false, "Pump pressure while no actuator moves.")),
        LPG_PT_NUMBER(ls.bleed_fraction,
                      num("ls.bleed_fraction", "Load sensing", "Bleed flow", "Q_bl/Q_r", "", 0, 1,
                          false, "Flow through the LS bleed orifice, a share of Q_r.")),
        LPG_PT_NUMBER(oc.dp_bar,
                      num("oc.dp_bar", "Open centre", "Pressure above the load", "Δp_OC", "bar", 0,
                          200, false, "Pump pressure above the highest load while moving.")),
        LPG_PT_NUMBER(oc.p_neutral_bar,
                      num("oc.p_neutral_bar", "Open centre", "Neutral pressure", "p_n", "bar", 0,
                          100, false, "Circulation pressure at full flow in neutral.")),
        LPG_PT_NUMBER(oc.f_bp, num("oc.f_bp", "Open centre", "Bypass share", "f_bp", "", 0, 0.99,
                                   false, "Share of the pump flow that bypasses while moving.")),
        LPG_PT_NUMBER(oc.f_sb,
                      num("oc.f_sb", "Open centre", "Standby flow share", "f_sb", "", 0, 1, true,
                          "Negative flow control's standby flow; 1 = a fixed gear pump.")),
        LPG_PT_CHOICE(battery.chemistry, kChemistries,
                      keywords("battery.chemistry", "Battery", "Chemistry", kChemistries.list(),
                               "Pack data (energy density, DoD, resistance, C-rate limits).")),
        LPG_PT_NUMBER(battery.E_nom_kWh,
                      num("battery.E_nom_kWh", "Battery", "Nominal energy", "E_nom", "kWh", 0, 1e5,
                          false,
                          "Pack energy; 0 = \"auto\" (sized for the shift at DoD and "
                          "end-of-life state of health).")),
        LPG_PT_NUMBER(battery.soc0, num("battery.soc0", "Battery", "Initial state of charge",
                                        "SoC_0", "", 0, 1, true, "State of charge at the start.")),
        LPG_PT_NUMBER(fuel_cell.P_r_kW,
                      num("fuel_cell.P_r_kW", "Fuel cell", "Rated power", "P_FC,r", "kW", 0, 1e5,
                          false,
                          "Net rated power; 0 = \"auto\" (1.25 × the mean bus power, "
                          "rounded up to 5 kW).")),
        LPG_PT_NUMBER(fuel_cell.buffer_kWh,
                      num("fuel_cell.buffer_kWh", "Fuel cell", "Buffer battery", "E_buf", "kWh", 0,
                          1e5, true, "NMC high-power buffer (3C charge and continuous, 5C peak).")),
        LPG_PT_NUMBER(fuel_cell.tau_s,
                      num("fuel_cell.tau_s", "Fuel cell", "Filter time constant", "τ", "s", 0, 1e5,
                          true, "Low-pass filter of the bus power the cell follows.")),
        LPG_PT_NUMBER(fuel_cell.K_soc,
                      num("fuel_cell.K_soc", "Fuel cell", "State-of-charge gain", "K_soc", "", 0,
                          100, false,
                          "Correction (SoC_ref − SoC)·P_1C added to the filtered power.")),
        LPG_PT_NUMBER(fuel_cell.soc_ref,
                      num("fuel_cell.soc_ref", "Fuel cell", "Buffer state of charge held",
                          "SoC_ref", "", 0, 1, true, "State of charge the controller holds.")),
        LPG_PT_NUMBER(e_machine.P_r_kW,
                      num("e_machine.P_r_kW", "E-machine", "Rated power", "P_em", "kW", 0, 1e5,
                          true, "The e-machine of the pump (diesel-electric: the generator).")),
        LPG_PT_NUMBER(e_machine.traction_P_r_kW,
                      num("e_machine.traction_P_r_kW", "E-machine", "Traction motor", "P_em,tr",
                          "kW", 0, 1e5, false, "A traction motor of its own; 0 = the pump's.")),
        LPG_PT_NUMBER(aux_kW, num("aux_kW", "Consumers", "Auxiliaries", "P_aux", "kW", 0, 1e4,
                                  false, "Fan, alternator, controls: a constant load.")),
        LPG_PT_NUMBER(hvac_kW, num("hvac_kW", "Consumers", "Air conditioning", "P_hvac", "kW", 0,
                                   1e4, false, "A constant load on top of the auxiliaries.")),
        LPG_PT_NUMBER(eta_traction,
                      efficiency("eta_traction", "Consumers", "Transmission efficiency", "η_tr",
                                 "From LPG's drive demand to the shaft or bus (0.80 for a torque "
                                 "converter, 1 where the drive demand already ends there).")),
        LPG_PT_NUMBER(eta_cylinder, efficiency("eta_cylinder", "Consumers", "Cylinder efficiency",
                                               "η_a", "Friction of the hydraulic cylinders.")),
        LPG_PT_NUMBER(eta_motor, efficiency("eta_motor", "Consumers", "Motor efficiency", "η_a",
                                            "Friction of the hydraulic motors (swing).")),
        LPG_PT_NUMBER(eta_pto, efficiency("eta_pto", "Consumers", "PTO efficiency", "η_pto",
                                          "From the PTO shaft to the prime mover.")),
        LPG_PT_NUMBER(break_charge_kW,
                      num("break_charge_kW", "Shift", "Charging power in breaks", "P_ch", "kW", 0,
                          1e5, false, "Opportunity charging of the battery during breaks.")),
        LPG_PT_NUMBER(break_h, num("break_h", "Shift", "Charging breaks", "t_ch", "h", 0, 24, false,
                                   "Time per shift the battery charges.")),
        LPG_PT_NUMBER(shift.hours, num("shift.hours", "Shift", "Shift length", "h", "h", 0, 24,
                                       true, "Hours per shift.")),
        LPG_PT_NUMBER(shift.work_share,
                      num("shift.work_share", "Shift", "Work share", "w", "", 0, 1, true,
                          "Share of the shift the cycle repeats; the rest idles.")),
    };
    return table;
}

int findPowertrainParam(std::string_view key) {
    const auto t = powertrainParams();
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i].spec.key == key)
            return static_cast<int>(i);
    return -1;
}

PowertrainConfig idealised(PowertrainConfig c) {
    c.ideal = true;
    c.engine.eta_i = 1;
    c.engine.a0 = 0;
    c.engine.a1 = 0;
    c.pump.C_s = c.pump.C_f = c.pump.C_v = 0;
    c.ls.dp_bar = c.ls.p_standby_bar = c.ls.bleed_fraction = 0;
    c.oc.dp_bar = c.oc.p_neutral_bar = 0;
    c.aux_kW = c.hvac_kW = 0;
    c.eta_traction = c.eta_cylinder = c.eta_motor = c.eta_pto = 1;
    return c;
}

} // namespace lpg::pt
