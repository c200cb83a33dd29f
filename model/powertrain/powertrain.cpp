// The powertrain stage (powertrain.md §1–§3): actuator ports → hydraulic supply → consumers →
// prime mover → energy carrier, per sample, with a ledger that closes in every sample.

#include "powertrain/powertrain.h"

#include "core/numberformat.h"
#include "core/text.h"
#include "powertrain/components.h"
#include "powertrain/variantkernel.h"
#include "profile/profile.h"

#include <algorithm>
#include <cmath>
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

using namespace detail;

//! Per operating hour with the shift's idle share (fleet.md §2.1). At idle the engine runs at
//! low idle carrying the auxiliaries (fuel power `idleFuelPower`); a battery, the cable or the
//! fuel cell (at its mean efficiency, as the SoC-corrected hydrogen) carries them alone.
void operatingHour(VariantResult& r, const Model& m, double idleFuelPower, bool liquid) {
    const PowertrainConfig& cfg = r.config;
    ShiftFigures& f = r.figures;
    const double ws = m.c.shift.hours > 0 ? m.c.shift.work_share : 1.0;
    const double idle = 1.0 - ws;
    const double auxKWh = m.P_aux * kHour / 3.6e6; // [kWh per idle hour]
    f.op_fuel_kg = f.op_h2_kg = f.op_battery_chemical_kWh = f.op_grid_kWh = 0;
    if (liquid)
        f.op_fuel_kg = ws * f.fuel_kg + idle * idleFuelPower / m.fuel.LHV_J_kg * kHour;
    switch (cfg.drive) {
    case Drive::H2Engine:
        f.op_h2_kg = ws * f.h2_kg + idle * idleFuelPower / kH2LHV * kHour;
        break;
    case Drive::FuelCell:
        f.op_h2_kg = ws * f.h2_kg_soc_corrected + idle * m.P_aux / kEtaFcMean / kH2LHV * kHour;
        break;
    case Drive::Battery:
        f.op_battery_chemical_kWh = ws * f.battery_chemical_kWh + idle * auxKWh;
        f.op_grid_kWh = f.op_battery_chemical_kWh / m.chem.eta_recharge;
        break;
    case Drive::Grid:
        f.op_grid_kWh = ws * f.grid_kWh + idle * auxKWh;
        break;
    default:
        break;
    }
}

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
    const double idleFuelPower = // [W]
        fuelDrive
            ? (m.ideal ? m.P_aux
                       : fuelPower(m.c.engine, m.P_aux, m.c.engine.n_idle_rpm / m.c.engine.n_r_rpm))
            : 0.0;
    operatingHour(r, m, idleFuelPower, liquid);
    if (liquid) {
        const double Pf = idleFuelPower;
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
    detail::Acc acc;
};

struct VariantStage::Impl {
    detail::Variant v;
    double cycles = 1;
    detail::Storage st;
    Impl(const PowertrainConfig& c, const Sizing& sz, std::span<const ActuatorPort> ports,
         std::size_t N, double dt)
        : v(c, sz, ports, N, dt) {}
};

VariantStage::VariantStage(const PowertrainConfig& c, const Sizing& sizing,
                           std::vector<ActuatorPort> ports, std::size_t N, double dt, double cycles)
    : ports_(std::move(ports))
    , config_(c)
    , sizing_(sizing) {
    d_ = std::make_unique<Impl>(c, sizing, ports_, N, dt);
    d_->cycles = cycles;
}

VariantStage::~VariantStage() = default;

const std::vector<ChannelSpec>& VariantStage::channels() const {
    return d_->v.specs;
}

bool VariantStage::hasStorage() const {
    return d_->v.m.storage;
}

void VariantStage::SumsDeleter::operator()(Sums* s) const {
    delete s;
}

VariantStage::SumsPtr VariantStage::newSums() const {
    SumsPtr s(new Sums);
    s->acc.flows.assign(d_->v.flows.names.size(), 0.0);
    return s;
}

void VariantStage::merge(Sums& into, const Sums& next) const {
    detail::mergeAcc(into.acc, next.acc);
}

void VariantStage::evaluate(Sums& sums, std::size_t k0, std::size_t n,
                            std::span<const PortSamples> ports, const double* time,
                            std::span<double* const> channels, double* bus) const {
    detail::evaluateBlock(d_->v, sums.acc, k0, n, ports, time, channels, bus);
}

void VariantStage::storage(Sums& sums, std::size_t k0, std::size_t n, const double* bus,
                           const double* time, std::span<double* const> channels) {
    detail::storageBlock(d_->v, sums.acc, d_->st, k0, n, bus, time, channels);
}

VariantResult VariantStage::finish(const Sums& total) const {
    VariantResult r;
    r.config = config_;
    r.sizing = sizing_;
    r.cycles = d_->cycles;
    const detail::Acc& acc = total.acc;
    r.ledger = acc.L;
    r.ledger.seconds = static_cast<double>(d_->v.N) * d_->v.dt;
    r.ledger.residual = acc.residualA + acc.residualB;
    const std::vector<Flow>& names = d_->v.flows.names;
    for (std::size_t i = 0; i < names.size(); ++i)
        r.flows.push_back({names[i].from, names[i].to, i < acc.flows.size() ? acc.flows[i] : 0.0});
    const detail::Model& m = d_->v.m;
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
        const VariantStage probe(c, sz, ports_, n_, dt_, 1);
        auto sums = probe.newSums();
        std::vector<double> bus(2 * n_);
        probe.evaluate(*sums, 0, n_, samples_, time_, {}, bus.data());
        const double sum = sums->acc.shaftSum;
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
