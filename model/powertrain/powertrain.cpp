// The powertrain stage (powertrain.md §1–§3): actuator ports → hydraulic supply → consumers →
// prime mover → energy carrier, per sample, with a ledger that closes in every sample.

#include "powertrain/powertrain.h"

#include "core/numberformat.h"
#include "core/text.h"
#include "powertrain/components.h"
#include "profile/profile.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>

namespace lpg::pt {

std::string_view lossKey(Loss l) {
    switch (l) {
    case Loss::Engine:
        return "engine";
    case Loss::FuelCell:
        return "fuel_cell";
    case Loss::Battery:
        return "battery";
    case Loss::EMachine:
        return "e_machine";
    case Loss::Inverter:
        return "inverter";
    case Loss::Pump:
        return "pump";
    case Loss::Throttling:
        return "throttling";
    case Loss::BypassBleed:
        return "bypass_bleed";
    case Loss::Fill:
        return "fill";
    case Loss::MeterOut:
        return "meter_out";
    case Loss::ActuatorFriction:
        return "actuator_friction";
    case Loss::Transmission:
        return "transmission";
    case Loss::Brakes:
        return "brakes";
    case Loss::Curtailed:
        return "curtailed";
    case Loss::Count:
        break;
    }
    return {};
}

namespace {

constexpr double kLpm = 1.0 / 60000; // l/min → m³/s
constexpr double kBar = 1e5;         // bar → Pa
constexpr double kHour = 3600;       // s

bool isHydraulic(const ActuatorPort& p) {
    return p.kind == ActuatorKind::Cylinder || p.kind == ActuatorKind::Rotary;
}

double at(const double* x, std::size_t k) {
    return x ? x[k] : 0.0;
}

//! The channel indices of the §3.1 outputs (−1 = the variant has none).
struct OutIndex {
    int pump_pressure = -1, pump_flow = -1, pump_shaft = -1, throttling = -1, bypass = -1,
        pump_loss = -1, meterout = -1;
    std::vector<int> eh; //!< per port
    int em_loss = -1, aux = -1, prime_mover = -1, engine_speed = -1, engine_torque = -1;
    int fuel_g_s = -1, fuel_l_h = -1, co2_g_s = -1;
    int bus = -1, battery = -1, soc = -1, c_rate = -1, fc = -1, h2 = -1;
    int recovered = -1, curtailed = -1;
};

ChannelSpec out(std::string name, std::string label, std::string unit, double scale) {
    ChannelSpec c;
    c.name = std::move(name);
    c.label = std::move(label);
    c.unit = std::move(unit);
    c.scale = scale;
    c.role = ChannelRole::Other;
    return c;
}

//! Builds the channel list and, in the same order, the indices.
std::vector<ChannelSpec> channelsOf(const PowertrainConfig& c, std::span<const ActuatorPort> ports,
                                    OutIndex& ix) {
    std::vector<ChannelSpec> s;
    auto add = [&](int& i, std::string name, std::string label, std::string unit, double scale) {
        i = static_cast<int>(s.size());
        s.push_back(out(std::move(name), std::move(label), std::move(unit), scale));
    };
    const bool eh = c.supply == Supply::ElectroHydraulic;
    const bool engine = isEngineDrive(c.drive) || c.drive == Drive::DieselElectric;
    const bool bus = isBusDrive(c.drive);
    const bool storage = c.drive == Drive::Battery || c.drive == Drive::FuelCell;
    if (!eh) {
        add(ix.pump_pressure, "pump_pressure_bar", "Pump pressure", "bar", 1e-5);
        add(ix.pump_flow, "pump_flow_l_min", "Pump flow", "l/min", 60000);
        add(ix.pump_shaft, "pump_shaft_kW", "Pump shaft power", "kW", 1e-3);
        add(ix.throttling, "throttling_loss_kW", "Throttling loss", "kW", 1e-3);
        add(ix.bypass, "bypass_bleed_loss_kW", "Bypass and bleed loss", "kW", 1e-3);
        add(ix.pump_loss, "pump_loss_kW", "Pump loss", "kW", 1e-3);
        add(ix.meterout, "meterout_loss_kW", "Meter-out loss", "kW", 1e-3);
    } else {
        ix.eh.assign(ports.size(), -1);
        for (std::size_t i = 0; i < ports.size(); ++i)
            if (isHydraulic(ports[i]))
                add(ix.eh[i], "eh_" + ports[i].id + "_shaft_kW",
                    ports[i].label + " unit shaft power", "kW", 1e-3);
        add(ix.pump_loss, "pump_loss_kW", "Unit loss", "kW", 1e-3);
    }
    if (bus)
        add(ix.em_loss, "em_loss_kW", "E-machine loss", "kW", 1e-3);
    add(ix.aux, "aux_kW", "Auxiliaries", "kW", 1e-3);
    add(ix.prime_mover, "prime_mover_kW", "Prime-mover power", "kW", 1e-3);
    if (engine) {
        add(ix.engine_speed, "engine_speed_rpm", "Engine speed", "rpm", 1);
        add(ix.engine_torque, "engine_torque_Nm", "Engine torque", "Nm", 1);
        add(ix.fuel_g_s, "fuel_g_s", "Fuel", "g/s", 1e3);
        if (c.fuel != Fuel::H2 && c.drive != Drive::H2Engine) {
            add(ix.fuel_l_h, "fuel_l_h", "Fuel rate", "l/h", 1);
            add(ix.co2_g_s, "co2_g_s", "CO₂", "g/s", 1e3);
        }
    }
    if (bus)
        add(ix.bus, "bus_kW", "Bus power", "kW", 1e-3);
    if (storage) {
        add(ix.battery, "battery_kW", "Battery power", "kW", 1e-3);
        add(ix.soc, "battery_soc_pct", "State of charge", "%", 100);
        add(ix.c_rate, "battery_c_rate", "C-rate", "1/h", 1);
    }
    if (c.drive == Drive::FuelCell)
        add(ix.fc, "fc_kW", "Fuel-cell power", "kW", 1e-3);
    if (c.drive == Drive::FuelCell || c.drive == Drive::H2Engine)
        add(ix.h2, "h2_g_s", "Hydrogen", "g/s", 1e3);
    add(ix.recovered, "recovered_kW", "Recovered", "kW", 1e-3);
    add(ix.curtailed, "curtailed_kW", "Curtailed", "kW", 1e-3);
    return s;
}

//! Records the first sample of a condition and the count as one warning.
struct Warning {
    const char* code = "";
    std::size_t count = 0;
    double time = 0;
    double value = 0;
    void hit(double t, double v) {
        if (count++ == 0) {
            time = t;
            value = v;
        }
    }
};

//! The variant's constants in SI, ideal applied.
struct Model {
    PowertrainConfig c;
    bool ideal = false;
    bool eh = false, engineShaft = false, bus = false;
    HydraulicUnit pump;
    double sPump = 1; //!< pump speed fraction (constant speed)
    std::vector<HydraulicUnit> units;
    std::vector<double> unitPem;
    double P_aux = 0;
    double P_em = 0, P_nl = 0, P_tr_em = 0, minus = 0;
    double etaTr = 1, etaPto = 1;
    // storage
    ChemistryData chem;
    double E_nom = 0, P_1C = 0, P_fc = 0, meanBus = 0;
    FuelData fuel;
};

Model makeModel(const PowertrainConfig& cfg, const Sizing& sz,
                std::span<const ActuatorPort> ports) {
    Model m;
    m.c = cfg.ideal ? idealised(cfg) : cfg;
    const PowertrainConfig& c = m.c;
    m.ideal = c.ideal;
    m.eh = c.supply == Supply::ElectroHydraulic;
    m.engineShaft = isEngineDrive(c.drive);
    m.bus = isBusDrive(c.drive);
    m.pump = {c.pump.Q_r_l_min * kLpm,
              c.pump.p_r_bar * kBar,
              c.pump.C_s,
              c.pump.C_f,
              c.pump.phi0,
              c.pump.C_v};
    m.sPump = c.engine.n_r_rpm > 0 ? c.engine.n_work_rpm / c.engine.n_r_rpm : 1.0;
    if (c.engine.speed == EngineSpeed::Droop)
        m.sPump = 1; // the pump turns at about rated speed on the droop line (docs §11)
    m.units.assign(ports.size(), {});
    m.unitPem.assign(ports.size(), 0);
    for (std::size_t i = 0; i < ports.size(); ++i) {
        m.units[i] = m.pump;
        m.units[i].Q_r = i < sz.unit_Q_r.size() ? sz.unit_Q_r[i] : 0.0;
        m.unitPem[i] = i < sz.unit_P_em.size() ? sz.unit_P_em[i] : 0.0;
    }
    m.P_aux = (c.aux_kW + c.hvac_kW) * 1e3;
    m.P_em = c.e_machine.P_r_kW * 1e3;
    m.P_tr_em = c.e_machine.traction_P_r_kW > 0 ? c.e_machine.traction_P_r_kW * 1e3 : m.P_em;
    m.P_nl = m.ideal || c.pump.drive == PumpDrive::VariableSpeed ? 0.0 : 0.01 * m.P_em;
    m.minus = c.battery.chemistry == Chemistry::LeadAcid ? 0.03 : 0.0; // low-voltage motors
    m.etaTr = c.eta_traction;
    m.etaPto = c.eta_pto;
    m.chem = chemistryData(c.drive == Drive::FuelCell ? Chemistry::Nmc : c.battery.chemistry);
    if (c.drive == Drive::FuelCell) {
        m.chem.c_charge = 3; // buffer of high-power cells (§2.4)
        m.chem.c_cont = 3;
        m.chem.c_peak = 5;
    }
    if (m.ideal) {
        m.chem.r_1C = 0;
        m.chem.c_charge = m.chem.c_cont = m.chem.c_peak = std::numeric_limits<double>::infinity();
    }
    m.E_nom = sz.battery_E_nom;
    m.P_1C = m.E_nom / kHour;
    m.P_fc = sz.fc_P_r;
    m.meanBus = sz.mean_bus;
    m.fuel = fuelData(c.drive == Drive::H2Engine ? Fuel::H2 : c.fuel);
    return m;
}

double eta(const Model& m, double eta_value) {
    return m.ideal ? 1.0 : eta_value;
}

double emPower(const Model& m, double P_m, double P_r, double P_nl) {
    if (m.ideal)
        return P_m;
    return eMachinePower(P_m, P_r, P_nl, m.minus);
}

//! The Sankey flows of a variant: (from, to) pairs registered once, by id.
class FlowNames {
public:
    int id(const std::string& from, const std::string& to) {
        for (std::size_t i = 0; i < flows_.size(); ++i)
            if (flows_[i].from == from && flows_[i].to == to)
                return static_cast<int>(i);
        flows_.push_back({from, to, 0});
        return static_cast<int>(flows_.size() - 1);
    }
    const std::vector<Flow>& flows() const { return flows_; }

private:
    std::vector<Flow> flows_;
};

//! What a stretch of samples adds up to: the ledger's sums, the flows, the warnings' first times.
struct Acc {
    Ledger L;
    std::vector<double> flows;
    double w = 0; //!< integration weight of the current sample [s]
    // Engines: per second j (samples with j ≤ t < j + 1) the sums of P_e and n, and the count.
    std::size_t secFirst = 0;
    std::vector<double> secP, secN, secC;
    void second(double t, double P, double n) {
        const auto j = static_cast<std::size_t>(std::max(0.0, std::floor(t + 1e-9)));
        if (secC.empty())
            secFirst = j;
        if (j < secFirst)
            return; // blocks are in grid order within a Sums
        const std::size_t i = j - secFirst;
        if (i >= secC.size()) {
            secP.resize(i + 1, 0.0);
            secN.resize(i + 1, 0.0);
            secC.resize(i + 1, 0.0);
        }
        secP[i] += P;
        secN[i] += n;
        secC[i] += 1;
    }
    double peakPm = 0;
    double residualA = 0, residualB = 0;
    Warning flow{"powertrain.flow"}, saturated{"powertrain.saturated"},
        overload{"powertrain.overload"}, emOver{"powertrain.e_machine"}, cPeak{"powertrain.c_rate"},
        empty{"powertrain.soc"};
    void add(int i, double v) {
        if (v != 0)
            flows[static_cast<std::size_t>(i)] += v * w;
    }
};

void mergeWarning(Warning& into, const Warning& next) {
    if (next.count == 0)
        return;
    if (into.count == 0) {
        into.time = next.time;
        into.value = next.value;
    }
    into.count += next.count;
}

//! Folds a later stretch into `into` (sums add, first times stay).
void mergeAcc(Acc& into, const Acc& n) {
    Ledger& a = into.L;
    const Ledger& b = n.L;
    a.carrier += b.carrier;
    a.work += b.work;
    a.recoverable += b.recoverable;
    a.recovered += b.recovered;
    a.aux += b.aux;
    a.standby += b.standby;
    for (std::size_t l = 0; l < kLossCount; ++l)
        a.loss[l] += b.loss[l];
    a.fuel_kg += b.fuel_kg;
    a.h2_kg += b.h2_kg;
    a.fc_out += b.fc_out;
    a.grid += b.grid;
    a.battery_terminal += b.battery_terminal;
    a.battery_chemical += b.battery_chemical;
    a.prime_mover += b.prime_mover;
    a.pump_shaft += b.pump_shaft;
    a.pump_hydraulic += b.pump_hydraulic;
    a.traction += b.traction;
    a.pto += b.pto;
    if (into.flows.size() < n.flows.size())
        into.flows.resize(n.flows.size(), 0.0);
    for (std::size_t i = 0; i < n.flows.size(); ++i)
        into.flows[i] += n.flows[i];
    into.peakPm = std::max(into.peakPm, n.peakPm);
    into.residualA = std::max(into.residualA, n.residualA);
    into.residualB = std::max(into.residualB, n.residualB);
    if (!n.secC.empty()) {
        if (into.secC.empty())
            into.secFirst = n.secFirst;
        const std::size_t end = n.secFirst + n.secC.size();
        if (end > into.secFirst + into.secC.size()) {
            const std::size_t size = end - into.secFirst;
            into.secP.resize(size, 0.0);
            into.secN.resize(size, 0.0);
            into.secC.resize(size, 0.0);
        }
        for (std::size_t i = 0; i < n.secC.size(); ++i) {
            const std::size_t j = n.secFirst + i - into.secFirst;
            into.secP[j] += n.secP[i];
            into.secN[j] += n.secN[i];
            into.secC[j] += n.secC[i];
        }
    }
    mergeWarning(into.flow, n.flow);
    mergeWarning(into.saturated, n.saturated);
    mergeWarning(into.overload, n.overload);
    mergeWarning(into.emOver, n.emOver);
    mergeWarning(into.cPeak, n.cPeak);
    mergeWarning(into.empty, n.empty);
}

std::string lossNode(Loss l) {
    return "loss:" + std::string(lossKey(l));
}

std::string_view fuelNode(const PowertrainConfig& c) {
    if (c.drive == Drive::H2Engine || c.fuel == Fuel::H2)
        return "h2";
    return c.fuel == Fuel::Hvo ? "hvo" : "diesel";
}

//! The flow ids of one port.
struct PortIds {
    int load = -1, supplied = -1, fill = -1, work = -1, friction = -1, meterout = -1, fillLoss = -1,
        toUnits = -1, brakes = -1, transmission = -1, back = -1;
};

//! The algebraic part of one sample, up to the shaft (engine drives) or the bus.
struct SampleA {
    double P_work = 0, P_rec = 0, P_aux = 0, P_recovered = 0;
    std::array<double, kLossCount> loss{};
    double pump_p = 0, pump_Q = 0, pump_shaft = 0, pump_hyd = 0;
    double P_tr = 0, P_pto = 0;
    double shaft = 0; //!< engine drives: P_e; bus drives: P_bus
    bool moving = false;
    bool flowOver = false, saturated = false, emOver = false;
    double flowValue = 0;
};

struct SampleB {
    double carrier = 0;
    double P_e = 0, n_rpm = 0, torque = 0, fuel_kg_s = 0, h2_kg_s = 0;
    double P_t = 0, P_chem = 0, soc = 0, c_rate = 0, fc = 0, grid = 0;
    double curtailed = 0;
    std::array<double, kLossCount> loss{};
    bool overload = false;
};

//! Battery and fuel-cell state carried from sample to sample.
struct Storage {
    double E = 0;      //!< battery energy [J]
    double lpf = 0;    //!< the fuel cell's filtered bus power [W]
    double fcPrev = 0; //!< fuel-cell power of the previous sample [W]
    bool started = false;
    double socMin = 1;
    double peakC = 0;
    std::deque<double> window; //!< C-rates of the last 60 s
    double windowSum = 0;
    double c60 = 0;
};

//! Port flow Q [m³/s], port pressure p [Pa] and hydraulic power H [W] of a hydraulic actuator
//! (§1.1). `valve`: valve supply (an overrunning actuator is filled at p_back), else pump
//! control (an overrunning actuator hands η_a·R back to its unit).
struct PortFlow {
    double Q = 0, p = 0, H = 0;
    bool driving = false;
};

PortFlow portFlow(const ActuatorPort& port, const PortSamples& s, std::size_t k, double etaA,
                  bool valve) {
    PortFlow f;
    const double v = at(s.speed, k);
    if (v == 0)
        return f;
    const double P = at(s.power, k);
    const double speed = std::fabs(v);
    const bool rotary = port.kind == ActuatorKind::Rotary;
    const double fillArea =
        rotary ? port.D_eff : (port.single_acting || v > 0 ? port.A_p : port.A_a);
    f.driving = P >= 0;
    if (f.driving) {
        f.Q = fillArea * speed;
        f.H = at(s.demand, k) / etaA;
    } else if (valve) {
        // §6.2: the fill flow is D/p_back (LPG's demand holds p_back in the filling chamber).
        const double D = at(s.demand, k);
        f.Q = port.p_back > 0 ? D / port.p_back : fillArea * speed;
        f.H = D;
    } else {
        const double F = at(s.effort, k);
        const double A = rotary ? port.D_eff : (port.single_acting || F >= 0 ? port.A_p : port.A_a);
        f.Q = A * speed;
        f.H = P * etaA; // negative: η_a·R goes back to the unit
    }
    f.p = f.Q > 0 ? std::fabs(f.H) / f.Q : 0.0;
    return f;
}

//! One variant on one run: the model, the flow ids, the per-sample stages.
class Evaluator {
public:
    Evaluator(const PowertrainConfig& cfg, const Sizing& sz, std::span<const ActuatorPort> ports)
        : m_(makeModel(cfg, sz, ports))
        , ports_(ports) {
        const PowertrainConfig& c = m_.c;
        const std::string feed = m_.bus ? "bus" : "shaft";
        const std::string fuel(fuelNode(c));
        switch (c.drive) {
        case Drive::Diesel:
        case Drive::Hvo:
        case Drive::H2Engine:
        case Drive::DieselElectric:
            fFuel_ = names_.id(fuel, "engine");
            fEngineLoss_ = names_.id("engine", lossNode(Loss::Engine));
            fEngineShaft_ = names_.id("engine", "shaft");
            fShaftEngine_ = names_.id("shaft", "engine");
            fShaftCurtailed_ = names_.id("shaft", lossNode(Loss::Curtailed));
            if (c.drive == Drive::DieselElectric) {
                fShaftBus_ = names_.id("shaft", "bus");
                fGenLoss_ = names_.id("shaft", lossNode(Loss::EMachine));
            }
            break;
        case Drive::Grid:
            fGrid_ = names_.id("grid", "inverter");
            fInverterLoss_ = names_.id("inverter", lossNode(Loss::Inverter));
            fInverterBus_ = names_.id("inverter", "bus");
            break;
        case Drive::FuelCell:
            fH2_ = names_.id("h2", "fuel_cell");
            fFcLoss_ = names_.id("fuel_cell", lossNode(Loss::FuelCell));
            fFcBus_ = names_.id("fuel_cell", "bus");
            [[fallthrough]];
        case Drive::Battery:
            fBatteryBus_ = names_.id("battery", "bus");
            fBusBattery_ = names_.id("bus", "battery");
            fBatteryLoss_ = names_.id("battery", lossNode(Loss::Battery));
            break;
        }
        if (m_.bus)
            fBusCurtailed_ = names_.id("bus", lossNode(Loss::Curtailed));
        fAux_ = names_.id(feed, "aux");
        if (!m_.eh) {
            fPump_ = names_.id(feed, "pump");
            fPumpLoss_ = names_.id("pump", lossNode(Loss::Pump));
            fPumpEm_ = names_.id("pump", lossNode(Loss::EMachine));
            fPumpValves_ = names_.id("pump", "valves");
            fThrottling_ = names_.id("valves", lossNode(Loss::Throttling));
            fBypass_ = names_.id("valves", lossNode(Loss::BypassBleed));
        } else {
            fUnits_ = names_.id("bus", "units");
            fUnitsBus_ = names_.id("units", "bus");
            fUnitsLoss_ = names_.id("units", lossNode(Loss::Pump));
            fUnitsEm_ = names_.id("units", lossNode(Loss::EMachine));
        }
        ids_.resize(ports.size());
        for (std::size_t i = 0; i < ports.size(); ++i) {
            const ActuatorPort& p = ports[i];
            PortIds& d = ids_[i];
            d.load = names_.id("load", p.id);
            d.work = names_.id(p.id, "work");
            d.friction = names_.id(p.id, lossNode(Loss::ActuatorFriction));
            if (isHydraulic(p)) {
                if (!m_.eh) {
                    d.supplied = names_.id("valves", p.id);
                    d.meterout = names_.id(p.id, lossNode(Loss::MeterOut));
                    d.fillLoss = names_.id(p.id, lossNode(Loss::Fill));
                } else {
                    d.supplied = names_.id("units", p.id);
                    d.toUnits = names_.id(p.id, "units");
                }
            } else {
                const std::string node = p.kind == ActuatorKind::Traction ? "traction" : "pto";
                d.supplied = names_.id(node, p.id);
                d.back = names_.id(p.id, node);
                d.brakes = names_.id(p.id, lossNode(Loss::Brakes));
                d.transmission = names_.id(p.id, lossNode(Loss::Transmission));
            }
        }
        fTraction_ = names_.id(feed, "traction");
        fTractionBus_ = names_.id("traction", "bus");
        fTractionEm_ = names_.id("traction", lossNode(Loss::EMachine));
        fPto_ = names_.id(feed, "pto");
        fPtoEm_ = names_.id("pto", lossNode(Loss::EMachine));
    }

    const Model& model() const { return m_; }
    const std::vector<Flow>& flowNames() const { return names_.flows(); }
    std::span<const ActuatorPort> ports() const { return ports_; }

    SampleA stageA(Acc& acc, std::span<const PortSamples> samples, std::size_t k,
                   std::vector<double>* ehShaft) const {
        SampleA a;
        const PowertrainConfig& c = m_.c;
        const double etaCyl = eta(m_, c.eta_cylinder);
        const double etaMot = eta(m_, c.eta_motor);
        double Qsum = 0, pMax = 0, hydIn = 0, P_bus = 0;
        auto loss = [&](Loss l, double v) { a.loss[static_cast<std::size_t>(l)] += v; };
        for (std::size_t i = 0; i < ports_.size(); ++i) {
            const ActuatorPort& port = ports_[i];
            const PortSamples& s = samples[i];
            const PortIds& d = ids_[i];
            const double P = at(s.power, k);
            const double R = at(s.recoverable, k);
            const double D = at(s.demand, k);
            const double work = P > 0 ? P : 0.0;
            a.P_work += work;
            a.P_rec += R;
            acc.add(d.work, work);
            acc.add(d.load, R);
            if (isHydraulic(port)) {
                if (at(s.speed, k) == 0)
                    continue; // holding: load-holding valves, no flow, no power
                a.moving = true;
                const double etaA = port.kind == ActuatorKind::Rotary ? etaMot : etaCyl;
                const PortFlow f = portFlow(port, s, k, etaA, !m_.eh);
                if (!m_.eh) {
                    Qsum += f.Q;
                    pMax = std::max(pMax, f.p);
                    hydIn += f.H;
                    acc.add(d.supplied, f.H);
                    if (f.driving) {
                        loss(Loss::ActuatorFriction, f.H - work);
                        acc.add(d.friction, f.H - work);
                    } else {
                        // The fill is lost; the load's energy is burnt in the meter-out orifice
                        // (η_a·R) and in friction ((1 − η_a)·R).
                        loss(Loss::Fill, f.H);
                        loss(Loss::MeterOut, etaA * R);
                        loss(Loss::ActuatorFriction, R - etaA * R);
                        acc.add(d.fillLoss, f.H);
                        acc.add(d.meterout, etaA * R);
                        acc.add(d.friction, R - etaA * R);
                    }
                    continue;
                }
                // One 4-quadrant unit and e-machine per actuator (§1.3c).
                const UnitPoint u = fixedUnit(m_.units[i], f.p, f.Q, f.H >= 0);
                if (u.over) {
                    a.flowOver = true;
                    a.flowValue = std::max(a.flowValue, u.s);
                }
                const double ploss = m_.ideal ? 0.0 : u.P_loss;
                const double shaft = f.H + ploss;
                const double el = emPower(m_, shaft, m_.unitPem[i], 0.0);
                if (!m_.ideal && std::fabs(shaft) > m_.unitPem[i] * (1 + 1e-9))
                    a.emOver = true;
                loss(Loss::Pump, ploss);
                loss(Loss::EMachine, el - shaft);
                acc.add(fUnitsLoss_, ploss);
                acc.add(fUnitsEm_, el - shaft);
                P_bus += el;
                a.pump_shaft += shaft;
                if (ehShaft)
                    (*ehShaft)[i] = shaft;
                if (el >= 0)
                    acc.add(fUnits_, el);
                else
                    acc.add(fUnitsBus_, -el);
                if (f.driving) {
                    loss(Loss::ActuatorFriction, f.H - work);
                    acc.add(d.supplied, f.H);
                    acc.add(d.friction, f.H - work);
                } else {
                    loss(Loss::ActuatorFriction, R + f.H);
                    acc.add(d.friction, R + f.H);
                    acc.add(d.toUnits, -f.H);
                    if (el < 0)
                        a.P_recovered += -el;
                }
                continue;
            }
            const bool traction = port.kind == ActuatorKind::Traction;
            const double etaX = eta(m_, traction ? m_.etaTr : m_.etaPto);
            if (D > 0) {
                a.moving = true;
                const double Pin = D / etaX;
                (traction ? a.P_tr : a.P_pto) += Pin;
                loss(Loss::Transmission, Pin - work);
                acc.add(d.supplied, Pin);
                acc.add(d.transmission, Pin - work);
            }
            if (R > 0) {
                a.moving = true;
                if (traction && m_.bus) { // electric traction recovers the braking energy
                    const double back = R * etaX;
                    a.P_tr -= back;
                    loss(Loss::Transmission, R - back);
                    acc.add(d.back, back);
                    acc.add(d.transmission, R - back);
                } else {
                    loss(Loss::Brakes, R);
                    acc.add(d.brakes, R);
                }
            }
        }

        // Valve supply: one pump (§1.3a, b).
        if (!m_.eh) {
            const bool moving = Qsum > 0;
            double pp = 0, Qp = 0, throttling = 0, bypass = 0;
            UnitPoint u;
            if (c.supply == Supply::LoadSensing) {
                const double Qbl = c.ls.bleed_fraction * m_.pump.Q_r;
                pp = moving ? pMax + c.ls.dp_bar * kBar : c.ls.p_standby_bar * kBar;
                Qp = Qsum + Qbl;
                throttling = moving ? pp * Qsum - hydIn : 0.0;
                bypass = pp * Qbl;
                u = c.pump.drive == PumpDrive::VariableSpeed
                        ? fixedUnit(m_.pump, pp, Qp, true, 0.1)
                        : variablePump(m_.pump, pp, Qp, m_.sPump);
            } else {
                const double Qfull = m_.sPump * m_.pump.Q_r;
                Qp = c.oc.f_sb >= 1
                         ? Qfull
                         : std::min(Qfull, std::max(c.oc.f_sb * Qfull, Qsum / (1 - c.oc.f_bp)));
                if (Qsum > Qfull * (1 + 1e-12)) {
                    a.saturated = true;
                    a.flowValue = std::max(a.flowValue, Qsum / std::max(Qfull, 1e-300));
                }
                Qp = std::max(Qp, Qsum);
                pp = moving ? pMax + c.oc.dp_bar * kBar
                            : (Qfull > 0 ? c.oc.p_neutral_bar * kBar * (Qp / Qfull) * (Qp / Qfull)
                                         : 0.0);
                throttling = moving ? pp * Qsum - hydIn : 0.0;
                bypass = pp * (Qp - Qsum);
                u = variablePump(m_.pump, pp, Qp, m_.sPump);
                u.over = false; // an open-centre pump delivers at most its flow: `saturated`
            }
            if (u.over) {
                a.flowOver = true;
                a.flowValue = std::max(a.flowValue, std::max(u.x, u.s));
            }
            if (!moving && hydIn != 0) // energy without flow (a motor without displacement)
                throttling = -hydIn;
            const double ploss = m_.ideal ? 0.0 : u.P_loss;
            a.pump_p = pp;
            a.pump_Q = Qp;
            a.pump_hyd = pp * Qp;
            a.pump_shaft = pp * Qp + ploss;
            loss(Loss::Throttling, throttling);
            loss(Loss::BypassBleed, bypass);
            loss(Loss::Pump, ploss);
            acc.add(fPumpLoss_, ploss);
            acc.add(fPumpValves_, pp * Qp);
            acc.add(fThrottling_, throttling);
            acc.add(fBypass_, bypass);
            double pumpIn = a.pump_shaft;
            if (m_.bus) {
                const double el = emPower(m_, a.pump_shaft, m_.P_em, m_.P_nl);
                if (!m_.ideal && a.pump_shaft > m_.P_em * (1 + 1e-9))
                    a.emOver = true;
                loss(Loss::EMachine, el - a.pump_shaft);
                acc.add(fPumpEm_, el - a.pump_shaft);
                P_bus += el;
                pumpIn = el;
            }
            acc.add(fPump_, pumpIn);
        }

        a.P_aux = m_.P_aux;
        acc.add(fAux_, a.P_aux);
        if (m_.bus) {
            if (a.P_tr != 0) {
                const double el = emPower(m_, a.P_tr, m_.P_tr_em, 0.0);
                if (!m_.ideal && std::fabs(a.P_tr) > m_.P_tr_em * (1 + 1e-9))
                    a.emOver = true;
                loss(Loss::EMachine, el - a.P_tr);
                acc.add(fTractionEm_, el - a.P_tr);
                if (el >= 0)
                    acc.add(fTraction_, el);
                else {
                    acc.add(fTractionBus_, -el);
                    a.P_recovered += -el;
                }
                P_bus += el;
            }
            if (a.P_pto != 0) {
                const double el = emPower(m_, a.P_pto, m_.P_em, 0.0);
                loss(Loss::EMachine, el - a.P_pto);
                acc.add(fPtoEm_, el - a.P_pto);
                acc.add(fPto_, el);
                P_bus += el;
            }
            a.shaft = P_bus + a.P_aux;
        } else {
            acc.add(fTraction_, a.P_tr);
            acc.add(fPto_, a.P_pto);
            a.shaft = a.pump_shaft + a.P_tr + a.P_pto + a.P_aux;
        }
        return a;
    }

    SampleB stageB(Acc& acc, double P, double dt, Storage& st) const {
        SampleB b;
        const PowertrainConfig& c = m_.c;
        auto engine = [&](double P_e) {
            b.P_e = P_e;
            b.n_rpm = engineSpeed(c.engine, std::max(P_e, 0.0));
            const double nHat = c.engine.n_r_rpm > 0 ? b.n_rpm / c.engine.n_r_rpm : 0.0;
            const double omega = b.n_rpm * std::numbers::pi / 30;
            b.torque = omega > 0 ? P_e / omega : 0.0;
            if (!m_.ideal && P_e > maxTorque(c.engine, b.n_rpm) * omega * (1 + 1e-9))
                b.overload = true;
            if (P_e >= 0) {
                const double Pf = m_.ideal ? P_e : fuelPower(c.engine, P_e, nHat);
                b.carrier += Pf;
                b.loss[static_cast<std::size_t>(Loss::Engine)] += Pf - P_e;
                b.fuel_kg_s = Pf / m_.fuel.LHV_J_kg;
                acc.add(fFuel_, Pf);
                acc.add(fEngineLoss_, Pf - P_e);
                acc.add(fEngineShaft_, P_e);
            } else {
                // Overrun: fuel cut; the engine absorbs up to P_0·η_i, the rest is curtailed.
                const double absorb =
                    m_.ideal ? 0.0 : frictionPower(c.engine, nHat) * c.engine.eta_i;
                const double e = std::min(-P_e, absorb);
                b.loss[static_cast<std::size_t>(Loss::Engine)] += e;
                b.curtailed += -P_e - e;
                acc.add(fShaftEngine_, e);
                acc.add(fEngineLoss_, e);
                acc.add(fShaftCurtailed_, -P_e - e);
            }
            if (c.drive == Drive::H2Engine)
                b.h2_kg_s = b.fuel_kg_s;
        };
        auto battery = [&](double Pt, double cCharge) {
            const double limit = -cCharge * m_.P_1C; // what the battery cannot take is curtailed
            if (Pt < limit) {
                b.curtailed += limit - Pt;
                acc.add(fBusCurtailed_, limit - Pt);
                Pt = limit;
            }
            const double loss = m_.P_1C > 0 ? m_.chem.r_1C * Pt * Pt / m_.P_1C : 0.0;
            b.P_t = Pt;
            b.P_chem = Pt + loss;
            b.loss[static_cast<std::size_t>(Loss::Battery)] += loss;
            b.carrier += b.P_chem;
            acc.add(fBatteryLoss_, loss);
            if (Pt >= 0)
                acc.add(fBatteryBus_, Pt);
            else
                acc.add(fBusBattery_, -Pt);
            st.E -= b.P_chem * dt;
            b.soc = m_.E_nom > 0 ? st.E / m_.E_nom : 0.0;
            b.c_rate = m_.P_1C > 0 ? std::fabs(Pt) / m_.P_1C : 0.0;
            st.socMin = std::min(st.socMin, b.soc);
            st.peakC = std::max(st.peakC, b.c_rate);
            const std::size_t W = std::max<std::size_t>(1, static_cast<std::size_t>(60 / dt + 0.5));
            st.window.push_back(b.c_rate);
            st.windowSum += b.c_rate;
            if (st.window.size() > W) {
                st.windowSum -= st.window.front();
                st.window.pop_front();
            }
            st.c60 = std::max(st.c60, st.windowSum / static_cast<double>(W));
        };
        if (!st.started) {
            st.started = true;
            const double soc0 = c.drive == Drive::FuelCell ? c.fuel_cell.soc_ref : c.battery.soc0;
            st.E = soc0 * m_.E_nom;
            st.lpf = m_.meanBus;
            st.fcPrev = std::clamp(m_.meanBus, 0.05 * m_.P_fc, m_.P_fc);
            st.socMin = soc0;
        }
        switch (c.drive) {
        case Drive::Diesel:
        case Drive::Hvo:
        case Drive::H2Engine:
            engine(P);
            break;
        case Drive::DieselElectric: {
            double Pbus = P;
            if (Pbus < 0) { // no storage: the surplus goes to the brake resistor
                b.curtailed += -Pbus;
                acc.add(fBusCurtailed_, -Pbus);
                Pbus = 0;
            }
            const double Pm =
                m_.ideal ? Pbus : Pbus / eMachineEfficiency(m_.P_em > 0 ? Pbus / m_.P_em : 0.0);
            b.loss[static_cast<std::size_t>(Loss::EMachine)] += Pm - Pbus;
            acc.add(fGenLoss_, Pm - Pbus);
            acc.add(fShaftBus_, Pbus);
            engine(Pm);
            break;
        }
        case Drive::Grid: {
            double Pbus = P;
            if (Pbus < 0) {
                b.curtailed += -Pbus;
                acc.add(fBusCurtailed_, -Pbus);
                Pbus = 0;
            }
            b.grid = m_.ideal ? Pbus : Pbus / kEtaGrid;
            b.loss[static_cast<std::size_t>(Loss::Inverter)] += b.grid - Pbus;
            b.carrier += b.grid;
            acc.add(fGrid_, b.grid);
            acc.add(fInverterLoss_, b.grid - Pbus);
            acc.add(fInverterBus_, Pbus);
            break;
        }
        case Drive::Battery:
            battery(P, m_.chem.c_charge);
            break;
        case Drive::FuelCell: {
            // §2.4: P_FC = clamp(LPF(P_bus) + K_soc·(SoC_ref − SoC)·P_1C, P_min, P_FC,r), ramp
            // ≤ 0.1·P_FC,r per second.
            const double tau = c.fuel_cell.tau_s;
            st.lpf += (P - st.lpf) * dt / (tau + dt);
            const double soc = m_.E_nom > 0 ? st.E / m_.E_nom : 0.0;
            double cmd = st.lpf + c.fuel_cell.K_soc * (c.fuel_cell.soc_ref - soc) * m_.P_1C;
            cmd = std::clamp(cmd, 0.05 * m_.P_fc, m_.P_fc);
            const double ramp = 0.1 * m_.P_fc * dt;
            cmd = std::clamp(cmd, st.fcPrev - ramp, st.fcPrev + ramp);
            st.fcPrev = cmd;
            b.fc = cmd;
            const double etaFc =
                m_.ideal ? 1.0 : fuelCellEfficiency(m_.P_fc > 0 ? cmd / m_.P_fc : 0.0);
            const double Ph2 = cmd / etaFc;
            b.h2_kg_s = Ph2 / kH2LHV;
            b.carrier += Ph2;
            b.loss[static_cast<std::size_t>(Loss::FuelCell)] += Ph2 - cmd;
            acc.add(fH2_, Ph2);
            acc.add(fFcLoss_, Ph2 - cmd);
            acc.add(fFcBus_, cmd);
            battery(P - cmd, m_.chem.c_charge);
            break;
        }
        }
        return b;
    }

private:
    Model m_;
    std::span<const ActuatorPort> ports_;
    FlowNames names_;
    std::vector<PortIds> ids_;
    int fFuel_ = -1, fEngineLoss_ = -1, fEngineShaft_ = -1, fShaftEngine_ = -1,
        fShaftCurtailed_ = -1, fShaftBus_ = -1, fGenLoss_ = -1;
    int fGrid_ = -1, fInverterLoss_ = -1, fInverterBus_ = -1;
    int fH2_ = -1, fFcLoss_ = -1, fFcBus_ = -1;
    int fBatteryBus_ = -1, fBusBattery_ = -1, fBatteryLoss_ = -1, fBusCurtailed_ = -1;
    int fAux_ = -1, fPump_ = -1, fPumpLoss_ = -1, fPumpEm_ = -1, fPumpValves_ = -1,
        fThrottling_ = -1, fBypass_ = -1;
    int fUnits_ = -1, fUnitsBus_ = -1, fUnitsLoss_ = -1, fUnitsEm_ = -1;
    int fTraction_ = -1, fTractionBus_ = -1, fTractionEm_ = -1, fPto_ = -1, fPtoEm_ = -1;
};

//! Per hour and per shift (§3.2): the run repeats for hours·work_share, the rest idles.
void shiftFigures(VariantResult& r, const Model& m, const Storage& st, double peakPm) {
    const PowertrainConfig& cfg = r.config;
    const Ledger& L = r.ledger;
    ShiftFigures& f = r.figures;
    const double T = std::max(L.seconds, 1e-300);
    const double perH = kHour / T;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const bool fuelDrive = m.engineShaft || cfg.drive == Drive::DieselElectric;
    const bool liquid = fuelDrive && cfg.drive != Drive::H2Engine && m.fuel.rho_kg_l > 0;
    const bool h2 = cfg.drive == Drive::FuelCell || cfg.drive == Drive::H2Engine;
    const bool batteryDrive = cfg.drive == Drive::Battery || cfg.drive == Drive::FuelCell;
    const double workH = m.c.shift.hours * m.c.shift.work_share;
    const double idleH = m.c.shift.hours - workH;
    f.fuel_kg = liquid ? L.fuel_kg * perH : nan;
    f.fuel_l = liquid ? f.fuel_kg / m.fuel.rho_kg_l : nan;
    f.co2_fossil_kg = liquid ? f.fuel_l * m.fuel.co2_fossil_kg_l : 0.0;
    f.co2_biogenic_kg = liquid ? f.fuel_l * m.fuel.co2_biogenic_kg_l : 0.0;
    f.battery_terminal_kWh = batteryDrive ? L.battery_terminal * perH / 3.6e6 : nan;
    f.battery_chemical_kWh = batteryDrive ? L.battery_chemical * perH / 3.6e6 : nan;
    f.grid_kWh =
        cfg.drive == Drive::Grid
            ? L.grid * perH / 3.6e6
            : (cfg.drive == Drive::Battery ? f.battery_chemical_kWh / m.chem.eta_recharge : nan);
    f.h2_kg = h2 ? L.h2_kg * perH : nan;
    // The buffer's net chemical energy, converted at η̄_FC (§2.4).
    f.h2_kg_soc_corrected = cfg.drive == Drive::FuelCell
                                ? (L.h2_kg + L.battery_chemical / kEtaFcMean / kH2LHV) * perH
                                : f.h2_kg;
    f.prime_mover_mean_kW = L.prime_mover / T * 1e-3;
    f.prime_mover_peak_kW = peakPm * 1e-3;
    f.engine_load_factor = fuelDrive ? L.prime_mover / T / (m.c.engine.P_r_kW * 1e3) : nan;
    // Idle: the engine at low idle carrying the auxiliaries; e-motors stopped.
    if (liquid) {
        const double nHat = m.c.engine.n_idle_rpm / m.c.engine.n_r_rpm;
        const double Pf = m.ideal ? m.P_aux : fuelPower(m.c.engine, m.P_aux, nHat);
        const double idleL = Pf / m.fuel.LHV_J_kg * kHour / m.fuel.rho_kg_l;
        f.shift_fuel_l = f.fuel_l * workH + idleL * idleH;
    } else {
        f.shift_fuel_l = nan;
    }
    if (batteryDrive) {
        const double idleChem = m.P_aux * idleH * kHour; // [J]
        const double charged = m.c.break_charge_kW * 1e3 * m.c.break_h * kHour;
        const double shiftChem =
            std::max(0.0, f.battery_chemical_kWh * 3.6e6 * workH + idleChem - charged);
        f.battery_kWh_bol = shiftChem / m.chem.DoD / 3.6e6;
        f.battery_kWh_eol = f.battery_kWh_bol / kSoHEoL;
        const double installed = cfg.drive == Drive::FuelCell ? m.E_nom / 3.6e6 : m.E_nom / 3.6e6;
        f.battery_mass_kg = installed * 1e3 / m.chem.Wh_kg;
        f.battery_volume_l = installed * 1e3 / m.chem.Wh_l;
        f.peak_c_rate = st.peakC;
        f.c_rate_60s = st.c60;
        // Over the shift the run repeats: its net drop accumulates (the fuel cell holds SoC_ref).
        const double runs = workH * kHour / T;
        const double drop = m.E_nom > 0 ? L.battery_chemical / m.E_nom : 0.0;
        f.soc_min = cfg.drive == Drive::FuelCell
                        ? st.socMin
                        : st.socMin - std::max(0.0, runs - 1) * std::max(0.0, drop);
        if (cfg.drive == Drive::Battery && f.soc_min < 0 && drop > 0)
            r.messages.add(
                {Severity::Warning,
                 substitute(translate("Powertrain",
                                      "variant %1: the battery runs empty after %2 h of the "
                                      "%3 h shift (state of charge %4 % at its end)"),
                            {cfg.id, formatRounded(cfg.battery.soc0 / drop * T / kHour, 3),
                             formatRounded(m.c.shift.hours, 3), formatRounded(f.soc_min * 100, 3)}),
                 -1, "battery.E_nom_kWh", std::nullopt, "powertrain.soc"});
    } else {
        f.battery_kWh_bol = f.battery_kWh_eol = f.battery_mass_kg = f.battery_volume_l = nan;
        f.peak_c_rate = f.c_rate_60s = f.soc_min = nan;
    }
    f.fc_rating_kW = cfg.drive == Drive::FuelCell ? m.P_fc * 1e-3 : nan;
    if (h2) {
        f.shift_h2_kg = f.h2_kg_soc_corrected * workH;
        const double stored = f.shift_h2_kg / 0.95; // 95 % usable
        f.h2_tank_mass_kg = stored / 0.05;          // 5.0 wt% (350 bar, est.)
        f.h2_tank_volume_l = stored * 1e3 / 17;     // 17 g/l (350 bar, est.)
    } else {
        f.shift_h2_kg = f.h2_tank_mass_kg = f.h2_tank_volume_l = nan;
    }
}

} // namespace

std::vector<ChannelSpec> powertrainChannels(const PowertrainConfig& c,
                                            std::span<const ActuatorPort> ports) {
    OutIndex ix;
    return channelsOf(c, ports, ix);
}

std::vector<PortSamples> portSamplesOf(std::span<const ActuatorPort> ports,
                                       const ChannelLayout& layout,
                                       std::span<const double* const> columns) {
    auto col = [&](const std::string& name) -> const double* {
        if (name.empty())
            return nullptr;
        const int i = layout.find(name);
        return i >= 0 && static_cast<std::size_t>(i) < columns.size()
                   ? columns[static_cast<std::size_t>(i)]
                   : nullptr;
    };
    std::vector<PortSamples> out;
    for (const ActuatorPort& p : ports)
        out.push_back(
            {col(p.speed), col(p.effort), col(p.power), col(p.demand), col(p.recoverable)});
    return out;
}

std::vector<PortColumns> portColumnsOf(std::span<const ActuatorPort> ports,
                                       const ChannelLayout& layout) {
    std::vector<PortColumns> out;
    auto find = [&](const std::string& name) { return name.empty() ? -1 : layout.find(name); };
    for (const ActuatorPort& p : ports)
        out.push_back(
            {find(p.speed), find(p.effort), find(p.power), find(p.demand), find(p.recoverable)});
    return out;
}

void portSamplesAt(std::span<const PortColumns> ports, std::span<const double* const> columns,
                   std::vector<PortSamples>& out) {
    out.resize(ports.size());
    auto at = [&](int c) -> const double* {
        return c >= 0 && static_cast<std::size_t>(c) < columns.size()
                   ? columns[static_cast<std::size_t>(c)]
                   : nullptr;
    };
    for (std::size_t i = 0; i < ports.size(); ++i)
        out[i] = {at(ports[i].speed), at(ports[i].effort), at(ports[i].power), at(ports[i].demand),
                  at(ports[i].recoverable)};
}

// --- VariantStage ------------------------------------------------------------------------------

struct VariantStage::Sums {
    Acc acc;
};

struct VariantStage::Impl {
    Evaluator ev;
    OutIndex ix;
    std::vector<ChannelSpec> specs;
    std::size_t N = 0;
    double dt = 0, cycles = 1;
    Storage st;
    Impl(const PowertrainConfig& c, const Sizing& sz, std::span<const ActuatorPort> ports)
        : ev(c, sz, ports) {
        specs = channelsOf(ev.model().c, ports, ix);
    }
};

VariantStage::VariantStage(const PowertrainConfig& c, const Sizing& sizing,
                           std::vector<ActuatorPort> ports, std::size_t N, double dt, double cycles)
    : ports_(std::move(ports))
    , config_(c)
    , sizing_(sizing) {
    d_ = std::make_unique<Impl>(c, sizing, ports_);
    d_->N = N;
    d_->dt = dt;
    d_->cycles = cycles;
}

VariantStage::~VariantStage() = default;

const std::vector<ChannelSpec>& VariantStage::channels() const {
    return d_->specs;
}

bool VariantStage::hasStorage() const {
    return config_.drive == Drive::Battery || config_.drive == Drive::FuelCell;
}

void VariantStage::SumsDeleter::operator()(Sums* s) const {
    delete s;
}

VariantStage::SumsPtr VariantStage::newSums() const {
    SumsPtr s(new Sums);
    s->acc.flows.assign(d_->ev.flowNames().size(), 0.0);
    return s;
}

void VariantStage::merge(Sums& into, const Sums& next) const {
    mergeAcc(into.acc, next.acc);
}

namespace {

//! The sample's weight in the trapezoid integrals (the first and the last count half).
double weight(std::size_t k, std::size_t N, double dt) {
    return (k == 0 || k + 1 == N) && N > 1 ? 0.5 * dt : dt;
}

//! Sums and writes what stage B decided for one sample (both evaluate() and storage()).
void accountB(Acc& acc, const Model& m, const OutIndex& ix, const SampleB& b, double Pin,
              double recoveredA, double t, std::span<double* const> ch, std::size_t i,
              bool fuelDrive) {
    Ledger& L = acc.L;
    const double w = acc.w;
    double lossB = b.curtailed;
    for (std::size_t l = 0; l < kLossCount; ++l) {
        L.loss[l] += b.loss[l] * w;
        lossB += b.loss[l];
    }
    L.loss[static_cast<std::size_t>(Loss::Curtailed)] += b.curtailed * w;
    L.carrier += b.carrier * w;
    const double recovered = std::max(0.0, recoveredA - b.curtailed);
    L.recovered += recovered * w;
    const bool h2Engine = m.c.drive == Drive::H2Engine;
    L.fuel_kg += (fuelDrive && !h2Engine ? b.fuel_kg_s : 0.0) * w;
    L.h2_kg += b.h2_kg_s * w;
    L.fc_out += b.fc * w;
    L.grid += b.grid * w;
    L.battery_terminal += b.P_t * w;
    L.battery_chemical += b.P_chem * w;
    // Stage B closes: carrier = what the bus or shaft needs + its own losses.
    acc.residualB =
        std::max(acc.residualB, std::fabs(b.carrier - Pin - lossB) /
                                    std::max(std::fabs(b.carrier) + std::fabs(Pin), 1.0));
    if (b.overload)
        acc.overload.hit(t, b.P_e);
    if (m.P_1C > 0 && b.c_rate > m.chem.c_peak * (1 + 1e-9))
        acc.cPeak.hit(t, b.c_rate);
    if (m.E_nom > 0 && b.soc < 0)
        acc.empty.hit(t, b.soc);
    if (fuelDrive) {
        L.prime_mover += b.P_e * w;
        acc.peakPm = std::max(acc.peakPm, b.P_e);
        acc.second(t, b.P_e, b.n_rpm);
    }
    if (ch.empty())
        return;
    auto put = [&](int c, double v) {
        if (c >= 0)
            ch[static_cast<std::size_t>(c)][i] = v;
    };
    if (fuelDrive)
        put(ix.prime_mover, b.P_e);
    put(ix.engine_speed, b.n_rpm);
    put(ix.engine_torque, b.torque);
    put(ix.fuel_g_s, b.fuel_kg_s);
    const double lps = m.fuel.rho_kg_l > 0 ? b.fuel_kg_s / m.fuel.rho_kg_l : 0.0;
    put(ix.fuel_l_h, lps * kHour);
    put(ix.co2_g_s, lps * m.fuel.co2_fossil_kg_l);
    put(ix.battery, b.P_t);
    put(ix.soc, b.soc);
    put(ix.c_rate, b.c_rate);
    put(ix.fc, b.fc);
    put(ix.h2, b.h2_kg_s);
    put(ix.recovered, recovered);
    put(ix.curtailed, b.curtailed);
    if (ix.em_loss >= 0)
        ch[static_cast<std::size_t>(ix.em_loss)][i] +=
            b.loss[static_cast<std::size_t>(Loss::EMachine)];
}

} // namespace

void VariantStage::evaluate(Sums& sums, std::size_t k0, std::size_t n,
                            std::span<const PortSamples> ports, const double* time,
                            std::span<double* const> channels, double* bus) const {
    Acc& acc = sums.acc;
    const Evaluator& ev = d_->ev;
    const Model& m = ev.model();
    const OutIndex& ix = d_->ix;
    const bool write = !channels.empty() && channels.size() >= d_->specs.size();
    const std::span<double* const> ch = write ? channels : std::span<double* const>{};
    const bool storage = hasStorage();
    const bool fuelDrive = m.engineShaft || config_.drive == Drive::DieselElectric;
    std::vector<double> ehShaft(ports_.size(), 0.0);
    Storage none;
    Ledger& L = acc.L;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = k0 + i;
        acc.w = weight(k, d_->N, d_->dt);
        const double w = acc.w;
        const double t = time ? time[i] : static_cast<double>(k) * d_->dt;
        if (write)
            std::fill(ehShaft.begin(), ehShaft.end(), 0.0);
        const SampleA a = ev.stageA(acc, ports, i, write ? &ehShaft : nullptr);
        double lossA = 0;
        for (std::size_t l = 0; l < kLossCount; ++l) {
            L.loss[l] += a.loss[l] * w;
            lossA += a.loss[l];
        }
        L.work += a.P_work * w;
        L.recoverable += a.P_rec * w;
        L.aux += a.P_aux * w;
        L.pump_shaft += a.pump_shaft * w;
        L.pump_hydraulic += a.pump_hyd * w;
        L.traction += a.P_tr * w;
        L.pto += a.P_pto * w;
        // Stage A closes: what the shaft or bus delivers + recoverable = work + aux + losses.
        acc.residualA =
            std::max(acc.residualA, std::fabs(a.shaft + a.P_rec - a.P_work - a.P_aux - lossA) /
                                        std::max(std::fabs(a.shaft) + a.P_rec, 1.0));
        if (!a.moving)
            L.standby += lossA * w;
        if (a.flowOver)
            acc.flow.hit(t, a.flowValue);
        if (a.saturated)
            acc.saturated.hit(t, a.flowValue);
        if (a.emOver)
            acc.emOver.hit(t, a.shaft);
        if (!fuelDrive) {
            L.prime_mover += a.shaft * w;
            acc.peakPm = std::max(acc.peakPm, a.shaft);
        }
        if (write) {
            auto put = [&](int c, double v) {
                if (c >= 0)
                    ch[static_cast<std::size_t>(c)][i] = v;
            };
            auto lossOf = [&](Loss l) { return a.loss[static_cast<std::size_t>(l)]; };
            put(ix.pump_pressure, a.pump_p);
            put(ix.pump_flow, a.pump_Q);
            put(ix.pump_shaft, a.pump_shaft);
            put(ix.throttling, lossOf(Loss::Throttling));
            put(ix.bypass, lossOf(Loss::BypassBleed));
            put(ix.pump_loss, lossOf(Loss::Pump));
            put(ix.meterout, lossOf(Loss::MeterOut));
            for (std::size_t j = 0; j < ix.eh.size(); ++j)
                put(ix.eh[j], ehShaft[j]);
            put(ix.em_loss, lossOf(Loss::EMachine));
            put(ix.aux, a.P_aux);
            if (!fuelDrive)
                put(ix.prime_mover, a.shaft);
            put(ix.bus, a.shaft);
        }
        if (storage) {
            // The battery or fuel cell follows in grid order (storage()); keep what it needs.
            bus[2 * i] = a.shaft;
            bus[2 * i + 1] = a.P_recovered;
            continue;
        }
        // Engines, diesel-electric, grid: no state, the rest of the sample here.
        Storage& st = none;
        const SampleB b = ev.stageB(acc, a.shaft, d_->dt, st);
        accountB(acc, m, ix, b, a.shaft, a.P_recovered, t, ch, i, fuelDrive);
    }
}

void VariantStage::storage(Sums& sums, std::size_t k0, std::size_t n, const double* bus,
                           const double* time, std::span<double* const> channels) {
    Acc& acc = sums.acc;
    const Evaluator& ev = d_->ev;
    const bool write = !channels.empty() && channels.size() >= d_->specs.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = k0 + i;
        acc.w = weight(k, d_->N, d_->dt);
        const double t = time ? time[i] : static_cast<double>(k) * d_->dt;
        const SampleB b = ev.stageB(acc, bus[2 * i], d_->dt, d_->st);
        accountB(acc, ev.model(), d_->ix, b, bus[2 * i], bus[2 * i + 1], t,
                 write ? channels : std::span<double* const>{}, i, false);
    }
}

VariantResult VariantStage::finish(const Sums& total) const {
    VariantResult r;
    r.config = config_;
    r.sizing = sizing_;
    r.cycles = d_->cycles;
    const Acc& acc = total.acc;
    r.ledger = acc.L;
    r.ledger.seconds = static_cast<double>(d_->N) * d_->dt;
    r.ledger.residual = acc.residualA + acc.residualB;
    const std::vector<Flow>& names = d_->ev.flowNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        r.flows.push_back({names[i].from, names[i].to, i < acc.flows.size() ? acc.flows[i] : 0.0});
    const Model& m = d_->ev.model();
    const PowertrainConfig& cfg = config_;
    auto warn = [&](const Warning& wv, const std::string& text) {
        if (wv.count == 0)
            return;
        r.messages.add(
            {Severity::Warning,
             substitute(translate("Powertrain", "variant %1: at t = %2 s: %3 (%4 samples)"),
                        {cfg.id, formatRounded(wv.time, 6), text, std::to_string(wv.count)}),
             -1, "powertrain", wv.time, wv.code});
    };
    warn(acc.flow,
         substitute(translate("Powertrain", "the flow demand exceeds the unit (%1 of its rating)"),
                    {formatRounded(acc.flow.value, 3)}));
    warn(acc.saturated,
         substitute(
             translate("Powertrain", "flow saturated: the actuators need %1 × the pump's flow"),
             {formatRounded(acc.saturated.value, 3)}));
    warn(acc.overload,
         substitute(translate("Powertrain", "the engine is overloaded at %1 kW (lug curve)"),
                    {formatRounded(acc.overload.value * 1e-3, 4)}));
    warn(acc.emOver,
         substitute(translate("Powertrain", "an e-machine runs above its rating (%1 kW)"),
                    {formatRounded(acc.emOver.value * 1e-3, 4)}));
    warn(acc.cPeak,
         substitute(translate("Powertrain", "the battery's C-rate %1 exceeds its peak limit %2"),
                    {formatRounded(acc.cPeak.value, 3), formatRounded(m.chem.c_peak, 3)}));
    warn(acc.empty,
         substitute(translate("Powertrain", "the battery runs empty (state of charge %1 %)"),
                    {formatRounded(acc.empty.value * 100, 3)}));
    const Storage& st = d_->st;
    if (m.P_1C > 0 && st.c60 > m.chem.c_cont * (1 + 1e-9))
        r.messages.add(
            {Severity::Warning,
             substitute(translate("Powertrain", "variant %1: the battery's 60 s mean C-rate %2 "
                                                "exceeds its continuous limit %3"),
                        {cfg.id, formatRounded(st.c60, 3), formatRounded(m.chem.c_cont, 3)}),
             -1, "powertrain", std::nullopt, "powertrain.c_rate_60s"});
    shiftFigures(r, m, st, acc.peakPm);
    for (std::size_t i = 0; i < acc.secC.size(); ++i)
        if (acc.secC[i] > 0) {
            r.engine.P_e.push_back(acc.secP[i] / acc.secC[i]);
            r.engine.n.push_back(acc.secN[i] / acc.secC[i]);
        }
    return r;
}

// --- PowertrainRun: one in-memory run --------------------------------------------------------

PowertrainRun::PowertrainRun(const ChannelLayout& layout, std::span<const double* const> columns,
                             std::size_t n, double dt, double cycles)
    : ports_(layout.actuators)
    , n_(n)
    , dt_(dt)
    , cycles_(cycles) {
    samples_ = portSamplesOf(ports_, layout, columns);
    const int t = layout.find("time_s");
    time_ = t >= 0 && static_cast<std::size_t>(t) < columns.size()
                ? columns[static_cast<std::size_t>(t)]
                : nullptr;
}

PowertrainRun::PowertrainRun(std::vector<ActuatorPort> ports, std::vector<PortSamples> samples,
                             std::size_t n, double dt, double cycles)
    : ports_(std::move(ports))
    , samples_(std::move(samples))
    , n_(n)
    , dt_(dt)
    , cycles_(cycles) {}

VariantResult PowertrainRun::run(const PowertrainConfig& cfg, const Sizing& sizing,
                                 std::span<double* const> channels, EngineSeconds* seconds) const {
    VariantStage stage(cfg, sizing, ports_, n_, dt_, cycles_);
    auto sums = stage.newSums();
    std::vector<double> bus(stage.hasStorage() ? 2 * n_ : 0);
    stage.evaluate(*sums, 0, n_, samples_, time_, channels, bus.data());
    if (stage.hasStorage())
        stage.storage(*sums, 0, n_, bus.data(), time_, channels);
    VariantResult r = stage.finish(*sums);
    if (seconds && !channels.empty()) {
        // 1-s means of the engine from its channels: second [j, j + 1).
        const auto& specs = stage.channels();
        const double* P = nullptr;
        const double* nn = nullptr;
        for (std::size_t c = 0; c < specs.size() && c < channels.size(); ++c) {
            if (specs[c].name == "prime_mover_kW")
                P = channels[c];
            if (specs[c].name == "engine_speed_rpm")
                nn = channels[c];
        }
        if (P && nn)
            *seconds = engineSeconds(P, nn, time_, n_, dt_);
    }
    return r;
}

EngineSeconds engineSeconds(const double* P_e, const double* n_rpm, const double* time,
                            std::size_t n, double dt) {
    EngineSeconds s;
    double sp = 0, sn = 0;
    std::size_t count = 0;
    double end = 1;
    for (std::size_t k = 0; k < n; ++k) {
        const double t = time ? time[k] : static_cast<double>(k) * dt;
        while (t >= end - 1e-9) {
            if (count > 0) {
                s.P_e.push_back(sp / static_cast<double>(count));
                s.n.push_back(sn / static_cast<double>(count));
            }
            sp = sn = 0;
            count = 0;
            end += 1;
        }
        sp += P_e[k];
        sn += n_rpm[k];
        ++count;
    }
    if (count > 0) {
        s.P_e.push_back(sp / static_cast<double>(count));
        s.n.push_back(sn / static_cast<double>(count));
    }
    return s;
}

Sizing PowertrainRun::size(const PowertrainConfig& cfg) const {
    Sizing sz;
    const PowertrainConfig c = cfg.ideal ? idealised(cfg) : cfg;
    sz.unit_Q_r.assign(ports_.size(), 0);
    sz.unit_P_em.assign(ports_.size(), 0);
    if (c.supply == Supply::ElectroHydraulic) {
        // §1.3c: Q_r,i = 1.1·max(A_load·|v|), P_em,i = 1.2·max|P_h|.
        for (std::size_t i = 0; i < ports_.size(); ++i) {
            if (!isHydraulic(ports_[i]))
                continue;
            const double etaA =
                ports_[i].kind == ActuatorKind::Rotary ? c.eta_motor : c.eta_cylinder;
            double qMax = 0, pMax = 0;
            for (std::size_t k = 0; k < n_; ++k) {
                const PortFlow f = portFlow(ports_[i], samples_[i], k, etaA, false);
                qMax = std::max(qMax, f.Q);
                pMax = std::max(pMax, std::fabs(f.H));
            }
            sz.unit_Q_r[i] = 1.1 * qMax;
            sz.unit_P_em[i] = 1.2 * pMax;
        }
    }
    if (c.drive != Drive::Battery && c.drive != Drive::FuelCell)
        return sz;
    // The bus power without storage: its mean starts the FC filter and rates the cell.
    {
        const Evaluator probe(c, sz, ports_);
        Acc acc;
        acc.flows.assign(probe.flowNames().size(), 0.0);
        double sum = 0;
        for (std::size_t k = 0; k < n_; ++k)
            sum += probe.stageA(acc, samples_, k, nullptr).shaft;
        sz.mean_bus = n_ > 0 ? sum / static_cast<double>(n_) : 0.0;
    }
    const double T = std::max(static_cast<double>(n_) * dt_, 1e-300);
    if (c.drive == Drive::FuelCell) {
        const double autoKW = std::max(5.0, std::ceil(1.25 * sz.mean_bus / 1e3 / 5 - 1e-9) * 5);
        sz.fc_P_r = (c.fuel_cell.P_r_kW > 0 ? c.fuel_cell.P_r_kW : autoKW) * 1e3;
        sz.battery_E_nom = c.fuel_cell.buffer_kWh * 3.6e6;
        return sz;
    }
    if (c.battery.E_nom_kWh > 0) {
        sz.battery_E_nom = c.battery.E_nom_kWh * 3.6e6;
        return sz;
    }
    // Sized for the shift, E_nom = E_shift,chem/(DoD·SoH_EoL); the loss depends on the size,
    // so a few rounds (each changes E_nom by far less than 0.1 % after the second).
    const ChemistryData chem = chemistryData(c.battery.chemistry);
    const double workH = c.shift.hours * c.shift.work_share;
    double E = std::max(3.6e6, sz.mean_bus * workH * kHour / (chem.DoD * kSoHEoL));
    for (int round = 0; round < 4; ++round) {
        Sizing s2 = sz;
        s2.battery_E_nom = E;
        const VariantResult r = run(c, s2);
        E = std::max(3.6e6, r.figures.battery_kWh_eol * 3.6e6);
    }
    sz.battery_E_nom = E;
    (void)T;
    return sz;
}

std::vector<VariantResult> PowertrainRun::runAll(std::span<const PowertrainConfig> variants) const {
    std::vector<VariantResult> out;
    for (const PowertrainConfig& c : variants)
        out.push_back(run(c, size(c)));
    fillSavings(out);
    return out;
}

void fillSavings(std::vector<VariantResult>& results) {
    if (results.empty())
        return;
    const Ledger& first = results.front().ledger;
    for (VariantResult& r : results) {
        if (first.carrier != 0)
            r.saving_carrier = 1 - r.ledger.carrier / first.carrier;
        if (first.fuel_kg > 0 && std::isfinite(r.figures.fuel_kg))
            r.saving_fuel = 1 - r.ledger.fuel_kg / first.fuel_kg;
    }
}

std::vector<Flow> sankeyFlows(const VariantResult& r) {
    std::vector<Flow> f;
    for (const Flow& x : r.flows)
        if (x.value != 0)
            f.push_back({x.from, x.to, r.cycles > 0 ? x.value / r.cycles : x.value});
    return f;
}

} // namespace lpg::pt
