#include "powertrain/variantmodel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lpg::pt::detail {

bool isHydraulic(const ActuatorPort& p) {
    return p.kind == ActuatorKind::Cylinder || p.kind == ActuatorKind::Rotary;
}

namespace {

double at(const double* x, std::size_t k) {
    return x ? x[k] : 0.0;
}

ChannelSpec out(std::string name, std::string label, std::string unit, double scale) {
    ChannelSpec c;
    c.name = std::move(name);
    c.label = std::move(label);
    c.unit = std::move(unit);
    c.scale = scale;
    c.role = ChannelRole::Other;
    return c;
}

} // namespace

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
    m.fuelDrive = m.engineShaft || c.drive == Drive::DieselElectric;
    m.storage = c.drive == Drive::Battery || c.drive == Drive::FuelCell;
    m.etaTr = m.ideal ? 1.0 : c.eta_traction;
    m.etaPto = m.ideal ? 1.0 : c.eta_pto;
    m.etaCyl = m.ideal ? 1.0 : c.eta_cylinder;
    m.etaMot = m.ideal ? 1.0 : c.eta_motor;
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
    m.fuel = fuelData(burnedFuel(c));
    return m;
}

double emPower(const Model& m, double P_m, double P_r, double P_nl) {
    if (m.ideal)
        return P_m;
    return eMachinePower(P_m, P_r, P_nl, m.minus);
}

namespace {

std::string lossNode(Loss l) {
    return "loss:" + std::string(lossKey(l));
}

std::string_view fuelNode(const PowertrainConfig& c) {
    const Fuel f = burnedFuel(c);
    return f == Fuel::H2 ? "h2" : f == Fuel::Hvo ? "hvo" : "diesel";
}

} // namespace

int Flows::id(const std::string& from, const std::string& to) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i].from == from && names[i].to == to)
            return static_cast<int>(i);
    names.push_back({from, to, 0});
    return static_cast<int>(names.size() - 1);
}

Flows::Flows(const Model& m, std::span<const ActuatorPort> ports) {
    const PowertrainConfig& c = m.c;
    const std::string feed = m.bus ? "bus" : "shaft";
    switch (c.drive) {
    case Drive::Diesel:
    case Drive::Hvo:
    case Drive::H2Engine:
    case Drive::DieselElectric:
        fuel = id(std::string(fuelNode(c)), "engine");
        engineLoss = id("engine", lossNode(Loss::Engine));
        engineShaft = id("engine", "shaft");
        shaftEngine = id("shaft", "engine");
        shaftCurtailed = id("shaft", lossNode(Loss::Curtailed));
        if (c.drive == Drive::DieselElectric) {
            shaftBus = id("shaft", "bus");
            genLoss = id("shaft", lossNode(Loss::EMachine));
        }
        break;
    case Drive::Grid:
        grid = id("grid", "inverter");
        inverterLoss = id("inverter", lossNode(Loss::Inverter));
        inverterBus = id("inverter", "bus");
        break;
    case Drive::FuelCell:
        h2 = id("h2", "fuel_cell");
        fcLoss = id("fuel_cell", lossNode(Loss::FuelCell));
        fcBus = id("fuel_cell", "bus");
        [[fallthrough]];
    case Drive::Battery:
        batteryBus = id("battery", "bus");
        busBattery = id("bus", "battery");
        batteryLoss = id("battery", lossNode(Loss::Battery));
        break;
    }
    if (m.bus)
        busCurtailed = id("bus", lossNode(Loss::Curtailed));
    aux = id(feed, "aux");
    if (!m.eh) {
        pump = id(feed, "pump");
        pumpLoss = id("pump", lossNode(Loss::Pump));
        pumpEm = id("pump", lossNode(Loss::EMachine));
        pumpValves = id("pump", "valves");
        throttling = id("valves", lossNode(Loss::Throttling));
        bypass = id("valves", lossNode(Loss::BypassBleed));
    } else {
        units = id("bus", "units");
        unitsBus = id("units", "bus");
        unitsLoss = id("units", lossNode(Loss::Pump));
        unitsEm = id("units", lossNode(Loss::EMachine));
    }
    port.resize(ports.size());
    for (std::size_t i = 0; i < ports.size(); ++i) {
        const ActuatorPort& p = ports[i];
        PortIds& d = port[i];
        d.load = id("load", p.id);
        d.work = id(p.id, "work");
        d.friction = id(p.id, lossNode(Loss::ActuatorFriction));
        if (isHydraulic(p)) {
            if (!m.eh) {
                d.supplied = id("valves", p.id);
                d.meterout = id(p.id, lossNode(Loss::MeterOut));
                d.fillLoss = id(p.id, lossNode(Loss::Fill));
            } else {
                d.supplied = id("units", p.id);
                d.toUnits = id(p.id, "units");
            }
        } else {
            const std::string node = p.kind == ActuatorKind::Traction ? "traction" : "pto";
            d.supplied = id(node, p.id);
            d.back = id(p.id, node);
            d.brakes = id(p.id, lossNode(Loss::Brakes));
            d.transmission = id(p.id, lossNode(Loss::Transmission));
        }
    }
    traction = id(feed, "traction");
    tractionBus = id("traction", "bus");
    tractionEm = id("traction", lossNode(Loss::EMachine));
    pto = id(feed, "pto");
    ptoEm = id("pto", lossNode(Loss::EMachine));
}

void Acc::second(std::size_t j, double P, double n, double count) {
    if (secC.empty())
        secFirst = j;
    if (j < secFirst)
        return; // blocks are in grid order within a stretch
    const std::size_t i = j - secFirst;
    if (i >= secC.size()) {
        secP.resize(i + 1, 0.0);
        secN.resize(i + 1, 0.0);
        secC.resize(i + 1, 0.0);
    }
    secP[i] += P;
    secN[i] += n;
    secC[i] += count;
}

namespace {

void mergeWarning(Warning& into, const Warning& next) {
    if (next.count == 0)
        return;
    if (into.count == 0) {
        into.time = next.time;
        into.value = next.value;
    }
    into.count += next.count;
}

//! The ledger's energies and masses that add up from stretch to stretch (besides the losses).
constexpr double Ledger::*kLedgerSums[] = {
    &Ledger::carrier,     &Ledger::work,       &Ledger::recoverable,      &Ledger::recovered,
    &Ledger::aux,         &Ledger::standby,    &Ledger::fuel_kg,          &Ledger::h2_kg,
    &Ledger::fc_out,      &Ledger::grid,       &Ledger::battery_terminal, &Ledger::battery_chemical,
    &Ledger::prime_mover, &Ledger::pump_shaft, &Ledger::pump_hydraulic,   &Ledger::traction,
    &Ledger::pto};

} // namespace

//! Folds a later stretch into `into` (sums add, first times stay).
void mergeAcc(Acc& into, const Acc& n) {
    for (double Ledger::*sum : kLedgerSums)
        into.L.*sum += n.L.*sum;
    for (std::size_t l = 0; l < kLossCount; ++l)
        into.L.loss[l] += n.L.loss[l];
    if (into.flows.size() < n.flows.size())
        into.flows.resize(n.flows.size(), 0.0);
    for (std::size_t i = 0; i < n.flows.size(); ++i)
        into.flows[i] += n.flows[i];
    into.peakPm = std::max(into.peakPm, n.peakPm);
    into.shaftSum += n.shaftSum;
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

} // namespace lpg::pt::detail
