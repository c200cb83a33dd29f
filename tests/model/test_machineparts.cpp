// The machine parts layer (model/machines/parts) and what every machine declares through it:
// the actuator ports (chamber areas by hand, channels that exist with the right role, the DOF
// each actuator moves), the generated a_max.* / default_pose.* parameters, the variants' choice
// parameters, and the parts' equations checked against hand calculations.

#include "modeltest.h"

#include "io/library.h"
#include "machines/machine.h"
#include "machines/parts/drive.h"
#include "machines/parts/pto.h"
#include "machines/parts/swing.h"
#include "plan/plan.h"
#include "profile/profile.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

using namespace lpg;

namespace {

const PresetCatalog& catalog() {
    return lpgtest::presets();
}

std::shared_ptr<const Machine> presetOf(const MachineType& type) {
    return catalog().find(type.default_preset);
}

double parameter(const Machine& m, std::string_view key) {
    const int i = m.findParameter(key);
    if (i < 0)
        qFatal("no parameter %s", std::string(key).c_str());
    return m.number(static_cast<std::size_t>(i));
}

} // namespace

class TestMachineParts : public QObject {
    Q_OBJECT
private slots:
    void portsOfEveryMachine_data();
    void portsOfEveryMachine();
    void cylinderAreasByHand();
    void actuatorsPairWithTheirJoints();
    void dofParametersGenerated_data();
    void dofParametersGenerated();
    void variantsNameTheirParameter();
    void driveSettingsAndForce();
    void swingAndSlewingRing();
    void ptoTorque();
};

void TestMachineParts::portsOfEveryMachine_data() {
    QTest::addColumn<QString>("type");
    for (const MachineType* t : machineTypes())
        QTest::newRow(std::string(t->id).c_str()) << QString::fromUtf8(t->id.data());
}

// Every actuator of every machine has one port; its channels exist with the role the name says.
void TestMachineParts::portsOfEveryMachine() {
    QFETCH(QString, type);
    const MachineType* t = findMachineType(type.toStdString());
    QVERIFY(t);
    const auto m = presetOf(*t);
    QVERIFY(m);
    const ChannelLayout layout = channelLayout(*m);
    const std::vector<ActuatorPort> ports = m->actuators();
    QCOMPARE(layout.actuators.size(), ports.size());
    QVERIFY(!ports.empty());
    std::set<std::string> portIds;
    for (std::size_t i = 0; i < ports.size(); ++i) {
        const ActuatorPort& p = ports[i];
        QCOMPARE(p.colour, static_cast<int>(i));
        QVERIFY2(portIds.insert(p.id).second, p.id.c_str());
        QVERIFY2(p.dof.empty() || m->findDof(p.dof) >= 0, p.dof.c_str());
        auto roleOf = [&](const std::string& name) {
            const int c = layout.find(name);
            if (c < 0)
                qFatal("%s: channel %s of port %s is missing", qPrintable(type), name.c_str(),
                       p.id.c_str());
            return layout.specs[static_cast<std::size_t>(c)].role;
        };
        QCOMPARE(roleOf(p.demand), ChannelRole::Demand);
        QCOMPARE(roleOf(p.recoverable), ChannelRole::Recoverable);
        QCOMPARE(roleOf(p.power), ChannelRole::Power);
        QCOMPARE(layout.specs[static_cast<std::size_t>(layout.find(p.demand))].actuator, p.id);
        switch (p.kind) {
        case ActuatorKind::Cylinder:
            QCOMPARE(roleOf(p.speed), ChannelRole::RodSpeed);
            QCOMPARE(roleOf(p.effort), ChannelRole::Force);
            QCOMPARE(roleOf(p.pressure), ChannelRole::Pressure);
            QVERIFY(p.A_p > 0);
            QVERIFY(p.single_acting ? p.A_a == 0 : (p.A_a > 0 && p.A_a < p.A_p));
            break;
        case ActuatorKind::Rotary:
            QCOMPARE(roleOf(p.speed), ChannelRole::Velocity);
            QCOMPARE(roleOf(p.effort), ChannelRole::Torque);
            break;
        case ActuatorKind::Traction:
            QCOMPARE(roleOf(p.speed), ChannelRole::Velocity);
            QCOMPARE(roleOf(p.effort), ChannelRole::Force);
            break;
        case ActuatorKind::Pto:
            QCOMPARE(roleOf(p.speed), ChannelRole::Position); // the PTO's DOF is its speed
            QCOMPARE(roleOf(p.effort), ChannelRole::Torque);
            break;
        }
    }
    // No actuator without a port.
    for (const ChannelSpec& s : layout.specs)
        if (s.role == ChannelRole::Demand)
            QVERIFY2(portIds.count(s.actuator) == 1, s.name.c_str());
}

// A_p = n·π·D²/4, A_a = n·π·(D² − d²)/4 from the presets' numbers; a plunger has no annulus.
void TestMachineParts::cylinderAreasByHand() {
    const auto mh = catalog().find("material_handler_35t");
    QVERIFY(mh);
    const auto ports = mh->actuators();
    const auto boom = std::find_if(ports.begin(), ports.end(),
                                   [](const ActuatorPort& p) { return p.id == "boom"; });
    QVERIFY(boom != ports.end());
    // 2 cylinders, D = 150 mm, d = 100 mm (preset).
    QCOMPARE(parameter(*mh, "boom_cylinder.n"), 2.0);
    QCOMPARE(parameter(*mh, "boom_cylinder.bore_mm"), 150.0);
    QCOMPARE(parameter(*mh, "boom_cylinder.rod_mm"), 100.0);
    QVERIFY(std::fabs(boom->A_p - 0.0353429173528852) < 1e-15);
    QVERIFY(std::fabs(boom->A_a - 0.0196349540849362) < 1e-15);
    QVERIFY(!boom->single_acting);

    const auto fl = catalog().find("forklift_2_5t");
    QVERIFY(fl);
    const auto flPorts = fl->actuators();
    const ActuatorPort& lift = flPorts.front();
    QCOMPARE(lift.id, std::string("lift"));
    QCOMPARE(parameter(*fl, "lift_cylinder.rod_mm"), 0.0);
    const double n = parameter(*fl, "lift_cylinder.n");
    const double D = parameter(*fl, "lift_cylinder.bore_mm") * 1e-3;
    QVERIFY(lift.single_acting);
    QCOMPARE(lift.A_a, 0.0);
    QVERIFY(std::fabs(lift.A_p - n * std::numbers::pi * D * D / 4) < 1e-15);
}

// The port says which joint an actuator moves: the GUI colours the joint like its actuator.
void TestMachineParts::actuatorsPairWithTheirJoints() {
    auto pairs = [](const char* preset) {
        std::vector<std::pair<std::string, std::string>> p;
        for (const ActuatorPort& a : catalog().find(preset)->actuators())
            p.emplace_back(a.id, a.dof);
        return p;
    };
    using V = std::vector<std::pair<std::string, std::string>>;
    QCOMPARE(pairs("material_handler_35t"),
             (V{{"boom", "boom"}, {"arm", "arm"}, {"swing", "swing"}, {"drive", "travel"}}));
    // The tilt cylinder holds the bucket attitude ψ (before: paired with travel by order).
    QCOMPARE(pairs("wheel_loader_19t"),
             (V{{"lift", "lift"}, {"tilt", "bucket"}, {"drive", "travel"}}));
    QCOMPARE(pairs("tractor_120kw"), (V{{"hitch", "hitch"}, {"pto", "pto"}, {"drive", "travel"}}));
    const auto tractor = catalog().find("tractor_120kw")->actuators();
    QCOMPARE(tractor[1].speed, std::string("pto_speed_rpm"));
    QCOMPARE(tractor[2].power, std::string("drawbar_power_kW"));
}

void TestMachineParts::dofParametersGenerated_data() {
    portsOfEveryMachine_data();
}

// a_max.<dof> and default_pose.<dof> exist for every DOF with one set of ranges and the DOF's
// units; the machine's defaultPose/accelLimit read them.
void TestMachineParts::dofParametersGenerated() {
    QFETCH(QString, type);
    const MachineType* t = findMachineType(type.toStdString());
    const auto preset = presetOf(*t);
    QVERIFY(preset);
    std::unique_ptr<Machine> m = preset->clone();
    const auto dofs = m->dofs();
    for (std::size_t d = 0; d < dofs.size(); ++d) {
        const std::string id(dofs[d].id);
        const int a = m->findParameter("a_max." + id);
        const int p = m->findParameter("default_pose." + id);
        QVERIFY2(a >= 0 && p >= 0, id.c_str());
        const ParamSpec& as = m->parameterSpecs()[static_cast<std::size_t>(a)];
        const ParamSpec& ps = m->parameterSpecs()[static_cast<std::size_t>(p)];
        QCOMPARE(as.unit, dofUnit(dofs[d].kind, 2));
        QCOMPARE(ps.unit, dofUnit(dofs[d].kind, 0));
        QCOMPARE(as.min, 0.0);
        QCOMPARE(as.max, 1e5);
        QCOMPARE(as.group, std::string_view("Limits"));
        QCOMPARE(ps.group, std::string_view("Default pose"));
        QCOMPARE(ps.max, dofs[d].kind == DofKind::Angle
                             ? 360.0
                             : (dofs[d].kind == DofKind::Length ? 1e6 : 1e5));
        m->setNumber(static_cast<std::size_t>(a), 7.5 + static_cast<double>(d));
        m->setNumber(static_cast<std::size_t>(p), -3.25 - static_cast<double>(d));
    }
    for (std::size_t d = 0; d < dofs.size(); ++d) {
        QCOMPARE(m->accelLimit(static_cast<int>(d)), 7.5 + static_cast<double>(d));
        QCOMPARE(m->defaultPose(static_cast<int>(d)), -3.25 - static_cast<double>(d));
    }
    // Every key once.
    std::set<std::string_view> keys;
    for (const ParamSpec& s : m->parameterSpecs())
        QVERIFY2(keys.insert(s.key).second, std::string(s.key).c_str());
}

// A variant names a choice parameter of its machine and one of its values.
void TestMachineParts::variantsNameTheirParameter() {
    int checked = 0;
    for (const MachineType* t : machineTypes()) {
        const auto m = presetOf(*t);
        for (const MachineVariant& v : t->variants) {
            if (v.param.empty())
                continue;
            const int i = m->findParameter(v.param);
            QVERIFY2(i >= 0, std::string(v.param).c_str());
            const ParamSpec& s = m->parameterSpecs()[static_cast<std::size_t>(i)];
            QCOMPARE(s.type, ParamType::Choice);
            QVERIFY(std::find(s.choices.begin(), s.choices.end(), v.value) != s.choices.end());
            ++checked;
        }
    }
    QCOMPARE(checked, 4); // material handler and excavator: crawler, wheeled
    // The material handler's preset is wheeled: the MH preset's default preset value.
    QCOMPARE(
        presetOf(*findMachineType("material_handler"))
            ->choice(static_cast<std::size_t>(
                presetOf(*findMachineType("material_handler"))->findParameter("undercarriage"))),
        std::string("wheels"));
}

// S5 by hand: the ground, the override and the grade of a drive task; the traction force.
void TestMachineParts::driveSettingsAndForce() {
    Task t;
    t.name = "drive";
    t.extra.push_back({"surface", TaskValue{std::string("gravel")}});
    parts::DriveSettings d = parts::resolveDrive(t, 0.02, "surface", parts::groundSurfaces());
    QCOMPARE(d.f, 0.04);
    QCOMPARE(d.sin_a, 0.0);
    t.extra.push_back({"rolling_resistance", TaskValue{0.1}});
    t.extra.push_back({"grade_percent", TaskValue{10.0}});
    d = parts::resolveDrive(t, 0.02, "surface", parts::groundSurfaces());
    QCOMPARE(d.f, 0.1);
    QVERIFY(std::fabs(d.sin_a - 0.1 / std::sqrt(1.01)) < 1e-15);
    QVERIFY(std::fabs(d.cos_a - 1 / std::sqrt(1.01)) < 1e-15);
    // Unknown surface or none: the machine's f.
    Task plain;
    QCOMPARE(parts::resolveDrive(plain, 0.02, "surface", parts::groundSurfaces()).f, 0.02);

    // m = 1000 kg, δ = 1.05, c_dA = 2 m², v = 2 m/s, a = 0.5 m/s², f = 0.04, level:
    // F = 1.05·1000·0.5 + 0.04·1000·9.81 + ½·1.2·2·2² = 525 + 392.4 + 4.8 = 922.2 N.
    parts::DriveSettings level;
    level.f = 0.04;
    QVERIFY(std::fabs(parts::driveForce(level, 1000, 1.05, 2, 2, 0.5, 0) - 922.2) < 1e-9);
    // Reversing: rolling and drag oppose the motion, F = 525 − 397.2 = 127.8 N.
    QVERIFY(std::fabs(parts::driveForce(level, 1000, 1.05, 2, -2, 0.5, 0) - 127.8) < 1e-9);
    // Standing: only inertia and the slope, plus a process force.
    QVERIFY(std::fabs(parts::driveForce(d, 1000, 1.05, 2, 0, 0, 100) -
                      (1000 * 9.81 * 0.1 / std::sqrt(1.01) + 100)) < 1e-9);
}

// model.md §4.4 by hand.
void TestMachineParts::swingAndSlewingRing() {
    // μ 0.006, D_L 1.25 m, M_k 100 kNm, F_a 200 kN: M_f = 0.003·(440000 + 250000) = 2070 N m.
    QVERIFY(std::fabs(parts::slewingRingFriction(0.006, 1.25, 1e5, 2e5) - 2070) < 1e-9);
    // I 100, İ 10, ψ̈ 2, ψ̇ −1, M_f 5, brake 3: friction −5, M = 200 − 10 − 5 = 185 N m,
    // P = −185 W (braking): demand = 3·|ψ̇| = 3 W, recoverable 185 W.
    const parts::SwingSample s = parts::swingSample(100, 10, 2, -1, 5, 3);
    QCOMPARE(s.friction, -5.0);
    QCOMPARE(s.torque, 185.0);
    QCOMPARE(s.power, -185.0);
    QCOMPARE(s.demand, 3.0);
    QCOMPARE(s.recoverable, 185.0);
    // Driving: demand = P.
    const parts::SwingSample up = parts::swingSample(100, 0, 1, 1, 5, 3);
    QCOMPARE(up.demand, 105.0);
    QCOMPARE(up.recoverable, 0.0);
}

// machines.md §3: T = (P_ss/ω_n)·(ω/ω_n)² + J·ω̇.
void TestMachineParts::ptoTorque() {
    const double wn = 1000 * std::numbers::pi / 30; // 104.72 rad/s
    // At half speed a 50 kW implement needs a quarter of its rated torque 477.465 N m, plus
    // J·ω̇ = 2·1: 119.366 + 2 = 121.366 N m.
    QVERIFY(std::fabs(parts::ptoTorque(50e3, wn, 2, wn / 2, 1) - (50e3 / wn / 4 + 2)) < 1e-12);
    QVERIFY(std::fabs(parts::ptoTorque(50e3, wn, 2, wn / 2, 1) - 121.366) < 1e-3);
    // At the rated speed P = T·ω = P_ss.
    QVERIFY(std::fabs(parts::ptoTorque(50e3, wn, 0, wn, 0) * wn - 50e3) < 1e-9);
}

QTEST_GUILESS_MAIN(TestMachineParts)
#include "test_machineparts.moc"
