// The powertrain stage against powertrain.md §4: T1 closure in every sample and every Sankey node,
// T2/T3 the ideal limits, T4 the SYN-1 fixture computed by hand, T5 the material-handler reference
// figures, T6 the saving band, T7 the components. Every expected number is the spec's or derived
// by hand in the comments, never the code's own output.

#include "modeltest.h"

#include "io/library.h"
#include "powertrain/components.h"
#include "powertrain/powertrain.h"
#include "profile/compute.h"

#include <QtTest>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>

using namespace lpg;
using namespace lpg::pt;

namespace {

const PresetCatalog& catalog() {
    return lpgtest::presets();
}

//! A computed example and a powertrain run on it.
struct Example {
    Computation c;
    std::vector<const double*> cols;
    std::unique_ptr<PowertrainRun> run;
};

std::shared_ptr<Example> example(const std::string& id) {
    static std::map<std::string, std::shared_ptr<Example>> cache;
    if (auto it = cache.find(id); it != cache.end())
        return it->second;
    auto e = std::make_shared<Example>();
    io::LoadedPlan lp = io::loadPlanFile(io::examplePlanPath(id), catalog());
    if (!lp.ok())
        qFatal("cannot load %s", id.c_str());
    e->c = compute(lp.plan);
    for (const auto& col : e->c.profile.columns)
        e->cols.push_back(col.data());
    e->run = std::make_unique<PowertrainRun>(e->c.profile.layout, e->cols, e->c.profile.size,
                                             e->c.profile.dt, e->c.schedule.cycles);
    cache[id] = e;
    return e;
}

VariantResult runVariant(const Example& e, PowertrainConfig c) {
    return e.run->run(c, e.run->size(c));
}

//! |a − b| ≤ tol·|b|.
bool near(double a, double b, double tol) {
    return std::fabs(a - b) <= tol * std::fabs(b);
}

QString text(double a, double b) {
    return QStringLiteral("got %1, expected %2").arg(a, 0, 'g', 10).arg(b, 0, 'g', 10);
}

//! Every node that is neither a source nor a sink balances: Σ in = Σ out.
double worstNodeImbalance(const std::vector<Flow>& flows) {
    std::map<std::string, std::pair<double, double>> io; // in, out
    for (const Flow& f : flows) {
        io[f.to].first += f.value;
        io[f.from].second += f.value;
    }
    double worst = 0;
    for (const auto& [node, v] : io) {
        const bool source = v.first == 0 || node == "load" || node == "battery";
        const bool sink =
            v.second == 0 || node.rfind("loss:", 0) == 0 || node == "work" || node == "aux";
        if (source || sink)
            continue;
        worst = std::max(worst, std::fabs(v.first - v.second) / std::max(v.first, 1.0));
    }
    return worst;
}

//! ∫ΣP dt of the actuators' power channels (trapezoid), independently of the powertrain.
double powerIntegral(const Example& e) {
    double sum = 0;
    const Profile& p = e.c.profile;
    for (const ActuatorPort& a : p.layout.actuators) {
        const Eigen::ArrayXd& x = p.column(a.power);
        const Eigen::Index n = x.size();
        sum += p.dt * (x.sum() - 0.5 * (x[0] + x[n - 1]));
    }
    return sum;
}

PowertrainConfig variant(Supply s, Drive d) {
    PowertrainConfig c; // the defaults are the material handler's (§2.5)
    c.supply = s;
    c.drive = d;
    c.id = std::string(supplyName(s)) + ":" + std::string(driveName(d));
    return c;
}

} // namespace

class TestPowertrain : public QObject {
    Q_OBJECT
private slots:
    void closureEverywhere_data();
    void closureEverywhere();
    void idealLoadSensing();
    void idealElectroHydraulic();
    void syn1Fixture();
    void materialHandlerReference();
    void savingBand();
    void pumpEfficiencyPoints();
    void engineFuelPoints();
    void batteryStateAndWarnings();
    void eMachineAndFuelCellCurves();
};

void TestPowertrain::closureEverywhere_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<int>("supply");
    QTest::addColumn<int>("drive");
    for (const std::string& path : io::examplePlanPaths()) {
        const std::string id = std::filesystem::path(path).stem().stem().string();
        for (Supply s : allSupplies())
            for (Drive d : allDrives()) {
                if (s == Supply::ElectroHydraulic && isEngineDrive(d))
                    continue; // EH needs a bus
                QTest::newRow(
                    (id + " " + std::string(supplyName(s)) + ":" + std::string(driveName(d)))
                        .c_str())
                    << QString::fromStdString(id) << static_cast<int>(s) << static_cast<int>(d);
            }
    }
}

// T1: in every sample carrier + recoverable = work + aux + Σ loss (relative 1e-9), and every
// inner Sankey node balances, for every variant of every example plan.
void TestPowertrain::closureEverywhere() {
    QFETCH(QString, example);
    QFETCH(int, supply);
    QFETCH(int, drive);
    const auto e = ::example(example.toStdString());
    PowertrainConfig c = variant(static_cast<Supply>(supply), static_cast<Drive>(drive));
    c.battery.E_nom_kWh = 300;
    const VariantResult r = runVariant(*e, c);
    QVERIFY2(r.ledger.residual <= 1e-9, qPrintable(QString::number(r.ledger.residual)));
    const Ledger& L = r.ledger;
    double losses = 0;
    for (double l : L.loss)
        losses += l;
    const double lhs = L.carrier + L.recoverable;
    QVERIFY2(std::fabs(lhs - L.work - L.aux - losses) <= 1e-9 * std::max(std::fabs(lhs), 1.0),
             qPrintable(text(lhs, L.work + L.aux + losses)));
    const std::vector<Flow> flows = sankeyFlows(r);
    QVERIFY(!flows.empty());
    QVERIFY2(worstNodeImbalance(flows) <= 1e-9,
             qPrintable(QString::number(worstNodeImbalance(flows))));
    // The Sankey's sinks add up to the same closure, per cycle.
    double sinks = 0, sources = 0;
    for (const Flow& f : flows) {
        if (f.to == "work" || f.to == "aux" || f.to.rfind("loss:", 0) == 0)
            sinks += f.value;
        if (f.from == "load" || f.from == "diesel" || f.from == "hvo" || f.from == "h2" ||
            f.from == "grid" || f.from == "battery")
            sources += f.value;
        if (f.to == "battery")
            sources -= f.value;
    }
    QVERIFY2(std::fabs(sources - sinks) <= 1e-9 * std::max(sinks, 1.0),
             qPrintable(text(sources, sinks)));
}

// T2: ideal components, LS with no margin, standby or bleed, P_f = P_e: on a plan without
// simultaneous motions the carrier energy is LPG's demand (material_handler_cycle 419.516 kJ).
void TestPowertrain::idealLoadSensing() {
    const auto e = example("material_handler_cycle");
    PowertrainConfig c = variant(Supply::LoadSensing, Drive::Diesel);
    c.ideal = true;
    const VariantResult r = runVariant(*e, c);
    QVERIFY2(near(r.ledger.carrier, e->c.summary.energy_demand_J, 1e-9),
             qPrintable(text(r.ledger.carrier, e->c.summary.energy_demand_J)));
    QVERIFY2(near(r.ledger.carrier / 1e3, 419.516, 2e-6),
             qPrintable(text(r.ledger.carrier / 1e3, 419.516)));
    // Open centre keeps its bypass loss even with ideal components.
    PowertrainConfig oc = c;
    oc.supply = Supply::OpenCentre;
    const VariantResult o = runVariant(*e, oc);
    QVERIFY(o.ledger.loss[static_cast<std::size_t>(Loss::BypassBleed)] > 0);
    QVERIFY(o.ledger.carrier > r.ledger.carrier);
}

// T3: ideal EH on a battery: E_carrier = ∫ΣP dt (demand − recoverable when p_back = 0), 136.71 kJ
// for the material handler's cycle.
void TestPowertrain::idealElectroHydraulic() {
    const auto e = example("material_handler_cycle");
    PowertrainConfig c = variant(Supply::ElectroHydraulic, Drive::Battery);
    c.ideal = true;
    c.battery.E_nom_kWh = 300;
    const VariantResult r = runVariant(*e, c);
    const double P = powerIntegral(*e);
    QVERIFY2(near(r.ledger.carrier, P, 1e-9), qPrintable(text(r.ledger.carrier, P)));
    QVERIFY2(std::fabs(r.ledger.carrier / 1e3 - 136.71) <= 0.01,
             qPrintable(text(r.ledger.carrier / 1e3, 136.71)));
}

// T4 SYN-1 (20 s at 0.01 s, phases half-open): boom driving 0–4 s at 160 bar × 250 l/min,
// overrunning 8–12 s returning 140 bar × 200 l/min with 110 l/min filled at 2.5 bar; swing
// driving 0–2 s and 8–10 s at 250 bar × 40 l/min, braking 2–4 s and 10–12 s at that magnitude,
// filled with 40 l/min at 2.5 bar.
void TestPowertrain::syn1Fixture() {
    // Periodic: samples 0 … 1999 and sample 2000 equal to sample 0, so the trapezoid over the
    // 2001 samples is the sum over one period.
    constexpr std::size_t N = 2001;
    constexpr double dt = 0.01;
    const double lpm = 1.0 / 60000;
    // Boom: A_p = 0.01 m², A_a = 0.0055 m² (110/200 of the loaded area); swing: D_eff such that
    // 1 rad/s takes 40 l/min.
    ActuatorPort boom;
    boom.id = "boom";
    boom.kind = ActuatorKind::Cylinder;
    boom.A_p = 0.01;
    boom.A_a = 0.0055;
    boom.p_back = 2.5e5;
    ActuatorPort swing;
    swing.id = "swing";
    swing.kind = ActuatorKind::Rotary;
    swing.D_eff = 40 * lpm;
    swing.p_back = 2.5e5;
    std::vector<double> bv(N), bF(N), bP(N), bD(N), bR(N), sv(N), sM(N), sP(N), sD(N), sR(N);
    for (std::size_t k = 0; k < N; ++k) {
        const double t = static_cast<double>(k % 2000) * dt + 1e-9;
        if (t < 4) { // driving: Q = 250 l/min into A_p, p = 160 bar
            bv[k] = 250 * lpm / boom.A_p;
            bF[k] = 160e5 * boom.A_p;
        } else if (t >= 8 && t < 12) { // overrunning: 200 l/min out of A_p at 140 bar
            bv[k] = -200 * lpm / boom.A_p;
            bF[k] = 140e5 * boom.A_p;
        }
        bP[k] = bF[k] * bv[k];
        bR[k] = bP[k] < 0 ? -bP[k] : 0.0;
        bD[k] = bP[k] >= 0 ? bP[k] : boom.p_back * boom.A_a * std::fabs(bv[k]);
        const double ts = std::fmod(t, 8.0);
        if (t < 12 && ts < 4) {
            sv[k] = 1;
            sM[k] = (ts < 2 ? 1 : -1) * 250e5 * swing.D_eff;
        }
        sP[k] = sM[k] * sv[k];
        sR[k] = sP[k] < 0 ? -sP[k] : 0.0;
        sD[k] = sP[k] >= 0 ? sP[k] : swing.p_back * swing.D_eff * std::fabs(sv[k]);
    }
    std::vector<PortSamples> samples = {{bv.data(), bF.data(), bP.data(), bD.data(), bR.data()},
                                        {sv.data(), sM.data(), sP.data(), sD.data(), sR.data()}};
    const PowertrainRun run({boom, swing}, samples, N, dt);

    // Ideal components except Δp_LS = 20 bar (the pump delivers p_max + 20 bar):
    // 0–2 s 270 bar × 290 l/min, 2–4 s 180 × 290, 8–10 s 270 × 150, 10–12 s 22.5 × 150
    // → 261 + 174 + 135 + 11.25 = 581.25 kJ; throttling 94.33 + 40.33 + 100.75 + 10 = 245.42 kJ;
    // fill 2.5 bar × (110 + 40) l/min × 4 s = 2.50 kJ.
    PowertrainConfig ls = variant(Supply::LoadSensing, Drive::Diesel);
    ls.pump.C_s = ls.pump.C_f = ls.pump.C_v = 0;
    ls.ls.p_standby_bar = ls.ls.bleed_fraction = 0;
    ls.ls.dp_bar = 20;
    ls.aux_kW = 0;
    ls.eta_cylinder = ls.eta_motor = 1;
    ls.engine.eta_i = 1;
    ls.engine.a0 = ls.engine.a1 = 0;
    const VariantResult r = run.run(ls, run.size(ls));
    QVERIFY2(near(r.ledger.pump_shaft / 1e3, 581.25, 0.005),
             qPrintable(text(r.ledger.pump_shaft / 1e3, 581.25)));
    QVERIFY2(near(r.ledger.carrier / 1e3, 581.25, 0.005),
             qPrintable(text(r.ledger.carrier / 1e3, 581.25)));
    QVERIFY2(
        near(r.ledger.loss[static_cast<std::size_t>(Loss::Throttling)] / 1e3, 245.4167, 0.005),
        qPrintable(text(r.ledger.loss[static_cast<std::size_t>(Loss::Throttling)] / 1e3, 245.42)));
    QVERIFY2(near(r.ledger.loss[static_cast<std::size_t>(Loss::Fill)] / 1e3, 2.5, 0.005),
             qPrintable(text(r.ledger.loss[static_cast<std::size_t>(Loss::Fill)] / 1e3, 2.5)));

    // Ideal EH: 66.67·4 − 46.67·4 + 16.67·4 − 16.67·4 = 80.00 kJ.
    PowertrainConfig eh = variant(Supply::ElectroHydraulic, Drive::Battery);
    eh.ideal = true;
    eh.battery.E_nom_kWh = 100;
    const VariantResult e = run.run(eh, run.size(eh));
    QVERIFY2(near(e.ledger.carrier / 1e3, 80.0, 0.005),
             qPrintable(text(e.ledger.carrier / 1e3, 80.0)));
}

// T5: the material handler's figures with the defaults of §2.5 (BEV pack 300 kWh LFP), ±3 %.
void TestPowertrain::materialHandlerReference() {
    const auto e = example("material_handler_cycle");
    const VariantResult ls = runVariant(*e, variant(Supply::LoadSensing, Drive::Diesel));
    QVERIFY2(near(ls.figures.fuel_l, 8.25, 0.03), qPrintable(text(ls.figures.fuel_l, 8.25)));
    QVERIFY2(near(ls.figures.co2_fossil_kg, 21.9, 0.03),
             qPrintable(text(ls.figures.co2_fossil_kg, 21.9)));
    QVERIFY2(near(ls.figures.shift_fuel_l, 66, 0.03),
             qPrintable(text(ls.figures.shift_fuel_l, 66)));
    const VariantResult oc = runVariant(*e, variant(Supply::OpenCentre, Drive::Diesel));
    QVERIFY2(near(oc.figures.fuel_l, 11.5, 0.03), qPrintable(text(oc.figures.fuel_l, 11.5)));
    const VariantResult deh =
        runVariant(*e, variant(Supply::ElectroHydraulic, Drive::DieselElectric));
    QVERIFY2(near(deh.figures.fuel_l, 6.35, 0.03), qPrintable(text(deh.figures.fuel_l, 6.35)));

    PowertrainConfig bls = variant(Supply::LoadSensing, Drive::Battery);
    bls.battery.E_nom_kWh = 300;
    const VariantResult b1 = runVariant(*e, bls);
    QVERIFY2(near(b1.figures.battery_chemical_kWh, 30.9, 0.03),
             qPrintable(text(b1.figures.battery_chemical_kWh, 30.9)));
    QVERIFY2(near(b1.figures.battery_kWh_bol, 275, 0.03),
             qPrintable(text(b1.figures.battery_kWh_bol, 275)));
    PowertrainConfig beh = variant(Supply::ElectroHydraulic, Drive::Battery);
    beh.battery.E_nom_kWh = 300;
    const VariantResult b2 = runVariant(*e, beh);
    QVERIFY2(near(b2.figures.battery_chemical_kWh, 12.6, 0.03),
             qPrintable(text(b2.figures.battery_chemical_kWh, 12.6)));
    QVERIFY2(near(b2.figures.battery_kWh_bol, 112, 0.03),
             qPrintable(text(b2.figures.battery_kWh_bol, 112)));

    const VariantResult fc = runVariant(*e, variant(Supply::ElectroHydraulic, Drive::FuelCell));
    QCOMPARE(fc.figures.fc_rating_kW, 20.0);
    QVERIFY2(near(fc.figures.h2_kg, 0.70, 0.03), qPrintable(text(fc.figures.h2_kg, 0.70)));
    QVERIFY2(near(fc.figures.h2_kg_soc_corrected, 0.71, 0.03),
             qPrintable(text(fc.figures.h2_kg_soc_corrected, 0.71)));
    QVERIFY2(near(fc.figures.shift_h2_kg, 5.7, 0.03),
             qPrintable(text(fc.figures.shift_h2_kg, 5.7)));
}

// T6: EH saves 15–50 % fuel against LS (the prototype: 23 % on the sequential paper cycle).
void TestPowertrain::savingBand() {
    const auto e = example("material_handler_cycle");
    const std::vector<PowertrainConfig> v = {
        variant(Supply::LoadSensing, Drive::Diesel),
        variant(Supply::ElectroHydraulic, Drive::DieselElectric)};
    const std::vector<VariantResult> r = e->run->runAll(v);
    QVERIFY(r[1].saving_fuel);
    QVERIFY2(*r[1].saving_fuel >= 0.15 && *r[1].saving_fuel <= 0.50,
             qPrintable(QString::number(*r[1].saving_fuel)));
    QVERIFY2(std::fabs(*r[1].saving_fuel - 0.23) <= 0.03,
             qPrintable(QString::number(*r[1].saving_fuel)));
    QVERIFY(r[0].saving_fuel && *r[0].saving_fuel == 0);
}

// T7: η_t = 0.91 at (x 1, p̂ 1), 0.88 at (0.5, 0.5), 0.79 at (0.25, 0.6), 0.58 at (0.1, 0.6);
// at 25 bar standby (p̂ = 25/350, x ≈ 0) the loss is about 1.1 % of Q_r·p_r.
void TestPowertrain::pumpEfficiencyPoints() {
    const HydraulicUnit u{1, 1, 0.04, 0.04, 0.3, 0.01};
    QVERIFY(std::fabs(pumpEfficiency(u, 1, 1) - 0.91) < 0.005);
    QVERIFY(std::fabs(pumpEfficiency(u, 0.5, 0.5) - 0.88) < 0.005);
    QVERIFY(std::fabs(pumpEfficiency(u, 0.25, 0.6) - 0.79) < 0.005);
    QVERIFY(std::fabs(pumpEfficiency(u, 0.1, 0.6) - 0.58) < 0.005);
    // x = 1: P_loss = 0.04 + 0.04·1·1 + 0.01 = 0.09 of Q_r·p_r; delivered 0.96 → η = 0.96/1.05.
    QVERIFY(std::fabs(pumpEfficiency(u, 1, 1) - 0.96 / 1.05) < 1e-12);
    const double standby = unitLoss(u, 25.0 / 350, 1, 0);
    QVERIFY2(std::fabs(standby - 0.011) < 0.001, qPrintable(QString::number(standby)));
}

// §2.1: BSFC at rated speed 209 g/kWh full load, 219 (50 %), 239 (25 %), 300 (10 %); at low idle
// P_0 = 0.08·P_r; no fuel in overrun.
void TestPowertrain::engineFuelPoints() {
    EngineParams e; // 140 kW, η_i 0.42, a0 0.05, a1 0.07
    const double LHV = fuelData(Fuel::Diesel).LHV_J_kg;
    auto bsfc = [&](double load) {
        const double Pe = load * e.P_r_kW * 1e3;
        return fuelPower(e, Pe, 1.0) / LHV * 3.6e9 / Pe; // g/kWh
    };
    // The spec gives whole g/kWh (25 %: 16.8 + 35/0.42 = 100.13 kW for 35 kW → 239.5 g/kWh).
    QVERIFY(std::fabs(bsfc(1.0) - 209) < 1);
    QVERIFY(std::fabs(bsfc(0.5) - 219) < 1);
    QVERIFY(std::fabs(bsfc(0.25) - 239) < 1);
    QVERIFY(std::fabs(bsfc(0.1) - 300) < 1);
    QVERIFY(std::fabs(frictionPower(e, 0.45) - 0.0815 * 140e3) < 1);
    QCOMPARE(fuelPower(e, -50e3, 1.0), 0.0);
    // Droop: n_hi = 1.07·n_r at no load, n_r at rated power.
    EngineParams d = e;
    d.speed = EngineSpeed::Droop;
    QVERIFY(std::fabs(engineSpeed(d, 0) - 1.07 * 1800) < 1e-9);
    QVERIFY(std::fabs(engineSpeed(d, 140e3) - 1800) < 1e-9);
    // Lug curve: 1.20·T_r at 0.70·n_r.
    const double Tr = 140e3 / (1800 * std::numbers::pi / 30);
    QVERIFY(std::fabs(maxTorque(e, 0.7 * 1800) - 1.2 * Tr) < 1e-9);
}

// §2.3: SoC_end = SoC_0 − ∫P_chem dt/E_nom; the C-rate warning triggers on a small pack; an
// overloaded engine warns.
void TestPowertrain::batteryStateAndWarnings() {
    const auto e = example("material_handler_cycle");
    PowertrainConfig b = variant(Supply::LoadSensing, Drive::Battery);
    b.battery.E_nom_kWh = 300;
    const Sizing sz = e->run->size(b);
    std::vector<ChannelSpec> specs = powertrainChannels(b, e->run->ports());
    std::vector<std::vector<double>> data(specs.size(), std::vector<double>(e->c.profile.size));
    std::vector<double*> ptrs;
    for (auto& d : data)
        ptrs.push_back(d.data());
    const VariantResult r = e->run->run(b, sz, ptrs);
    int soc = -1;
    for (std::size_t i = 0; i < specs.size(); ++i)
        if (specs[i].name == "battery_soc_pct")
            soc = static_cast<int>(i);
    QVERIFY(soc >= 0);
    // The last sample's SoC: 0.95 − Σ P_chem·Δt / E_nom (Euler, every sample a full Δt).
    const double expected = 0.95 - r.ledger.battery_chemical / (300 * 3.6e6);
    QVERIFY2(std::fabs(data[static_cast<std::size_t>(soc)].back() - expected) < 2e-5,
             qPrintable(text(data[static_cast<std::size_t>(soc)].back(), expected)));
    // A 5 kWh pack: the peak C-rate (2C for LFP) is exceeded.
    PowertrainConfig small = b;
    small.battery.E_nom_kWh = 5;
    const VariantResult s = e->run->run(small, e->run->size(small));
    bool cWarn = false;
    for (const Message& m : s.messages.items())
        cWarn = cWarn || m.code == "powertrain.c_rate";
    QVERIFY(cWarn);
    // A 20 kW engine cannot carry the cycle's 85 kW peak.
    PowertrainConfig weak = variant(Supply::LoadSensing, Drive::Diesel);
    weak.engine.P_r_kW = 20;
    const VariantResult w = runVariant(*e, weak);
    bool over = false;
    for (const Message& m : w.messages.items())
        over = over || m.code == "powertrain.overload";
    QVERIFY(over);
}

// §2.2 and §2.4 curves at their points and between them.
void TestPowertrain::eMachineAndFuelCellCurves() {
    QCOMPARE(eMachineEfficiency(0.4), 0.95);
    QVERIFY(std::fabs(eMachineEfficiency(0.15) - 0.93) < 1e-12); // halfway 0.10 → 0.20
    QVERIFY(std::fabs(eMachineEfficiency(0.5, 0.03) - 0.92) < 1e-12);
    QVERIFY(std::fabs(eMachinePower(50e3, 100e3, 1e3) - (50e3 / 0.95 + 1e3)) < 1e-6);
    QVERIFY(std::fabs(eMachinePower(-50e3, 100e3, 0) - (-50e3 * 0.95)) < 1e-6);
    QCOMPARE(fuelCellEfficiency(0.4), 0.596);
    QVERIFY(std::fabs(fuelCellEfficiency(0.3) - (0.559 + 0.596) / 2) < 1e-12);
}

QTEST_GUILESS_MAIN(TestPowertrain)
#include "test_powertrain.moc"
