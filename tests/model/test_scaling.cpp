// Scaling of a machine to a new operating mass (model.md §5): the law of every parameter, the
// invariance of pressures (forces grow as k, areas as k), the order "scale, then overrides",
// and `lpg-cli scale`.

#include "machinetest.h"

#include "io/library.h"
#include "machines/machinejson.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <map>

using namespace lpgtest;

namespace {

enum class Law { None, Mass, Length, Bore, Area, Inertia };

//! model.md §5, written out per JSON key (§6): masses × k; lengths, pin distances, r_A, D_L
//! × k^(1/3); bores and rods × k^(1/2); c_dA × k^(2/3); the swing motor displacement × k^(5/3);
//! everything else unchanged. A key that is
//! missing here fails the test, so a new parameter must be given its law explicitly.
const std::map<std::string, Law>& laws() {
    static const std::map<std::string, Law> m = {
        {"operating_mass", Law::Mass},
        {"m_boom", Law::Mass},
        {"m_arm", Law::Mass},
        {"m_grapple", Law::Mass},
        {"L_boom", Law::Length},
        {"L_arm", Law::Length},
        {"r_A", Law::Length},
        {"boom_cylinder.l_AB", Law::Length},
        {"boom_cylinder.x_c", Law::Length},
        {"boom_cylinder.y_c", Law::Length},
        {"arm_cylinder.l_BD", Law::Length},
        {"arm_cylinder.l_DC", Law::Length},
        {"D_L", Law::Length},
        // A position, not a size; 0 in both presets, so the law is not observable here.
        {"default_pose.travel", Law::Length},
        {"boom_cylinder.bore_mm", Law::Bore},
        {"boom_cylinder.rod_mm", Law::Bore},
        {"arm_cylinder.bore_mm", Law::Bore},
        {"arm_cylinder.rod_mm", Law::Bore},
        {"c_dA", Law::Area},
        {"swing_motor.D_eff_m3_per_rad", Law::Inertia}, // the swing torque at the same pressure
        {"boom_cylinder.n", Law::None},
        {"arm_cylinder.n", Law::None},
        {"mu", Law::None},
        {"p_back_bar", Law::None},
        {"p_max_bar", Law::None},
        {"a_max.boom", Law::None},
        {"a_max.arm", Law::None},
        {"a_max.swing", Law::None},
        {"a_max.travel", Law::None},
        {"delta", Law::None},
        {"eta_drive", Law::None},
        {"f", Law::None},
        {"default_pose.boom", Law::None},
        {"default_pose.arm", Law::None},
        {"default_pose.swing", Law::None},
    };
    return m;
}

//! The factor for k = 8: 8, 2, √8, 4, 32 or 1.
double factor8(Law law) {
    switch (law) {
    case Law::Mass:
        return 8;
    case Law::Length:
        return 2;
    case Law::Bore:
        return std::sqrt(8.0);
    case Law::Area:
        return 4;
    case Law::Inertia: // mass × length² = k^(5/3)
        return 32;
    case Law::None:
        return 1;
    }
    return 1;
}

double param(const lpg::Machine& m, const char* key) {
    const int i = m.findParameter(key);
    return i < 0 ? std::nan("") : m.number(static_cast<std::size_t>(i));
}

//! The closed cycle of test_energy plus nothing else, with payload `load` [kg] throughout.
std::string cycleTasks(double load) {
    const std::string l = QByteArray::number(load, 'g', 17).toStdString();
    return "{\"task\": \"boom_lower\", \"params\": {\"time_ini\": 0, \"duration\": 3, "
           "\"value_ini\": "
           "70, \"value_fin\": 45, \"velocity_max\": 15, \"load\": " +
           l +
           "}},"
           "{\"task\": \"arm_lift\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 3, "
           "\"value_ini\": 60, \"value_fin\": 90, \"velocity_max\": 20}},"
           "{\"task\": \"boom_lift\", \"params\": {\"duration\": 4, \"value_ini\": 45, "
           "\"value_fin\": 75, \"velocity_max\": 10}},"
           "{\"task\": \"rotate\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 5, "
           "\"value_ini\": 0, \"value_fin\": 50, \"velocity_max\": 18, \"ramp %\": 0.45}},"
           "{\"task\": \"arm_lower\", \"params\": {\"duration\": 4, \"value_ini\": 90, "
           "\"value_fin\": 60, \"velocity_max\": 15}},"
           "{\"task\": \"boom_lower\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 3, "
           "\"value_ini\": 75, \"value_fin\": 70, \"velocity_max\": 3}}";
}

} // namespace

class TestScaling : public QObject {
    Q_OBJECT

private slots:
    void identity_data();
    void identity();
    void lawsAtK8_data();
    void lawsAtK8();
    void pressuresUnchanged_data();
    void pressuresUnchanged();
    void scaleThenOverride();
    void cliScale();
};

void TestScaling::identity_data() {
    QTest::addColumn<QString>("machine");
    QTest::newRow("material handler") << QString(kMH);
    QTest::newRow("forwarder") << QString(kFF);
}

// k = 1 gives the preset back, parameter by parameter (bit for bit: 1^(1/3) = 1^(1/2) = 1).
void TestScaling::identity() {
    QFETCH(QString, machine);
    const auto ref = presets().find(machine.toStdString());
    QVERIFY(ref);
    const auto m = lpg::scaleMachine(*ref, ref->operatingMass());
    const auto specs = ref->parameterSpecs();
    QVERIFY(specs.size() > 30);
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const QByteArray key(specs[i].key.data(), static_cast<qsizetype>(specs[i].key.size()));
        switch (specs[i].type) {
        case lpg::ParamType::Number:
            QVERIFY2(m->number(i) == ref->number(i), key.constData());
            break;
        case lpg::ParamType::Choice:
            QVERIFY2(m->choice(i) == ref->choice(i), key.constData());
            break;
        case lpg::ParamType::Boxes:
            QVERIFY2(m->boxes(i) == ref->boxes(i), key.constData());
            break;
        }
    }
    QCOMPARE(&m->type(), &ref->type());
}

void TestScaling::lawsAtK8_data() {
    identity_data();
}

// k = 8: every length doubles, masses × 8, bores × √8, c_dA × 4, the rest unchanged.
void TestScaling::lawsAtK8() {
    QFETCH(QString, machine);
    const auto ref = presets().find(machine.toStdString());
    QVERIFY(ref);
    const auto m = lpg::scaleMachine(*ref, 8 * ref->operatingMass());
    const auto specs = ref->parameterSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const std::string key(specs[i].key);
        if (specs[i].type == lpg::ParamType::Choice) {
            QVERIFY2(m->choice(i) == ref->choice(i), key.c_str());
            continue;
        }
        if (specs[i].type == lpg::ParamType::Boxes) {
            const auto a = ref->boxes(i);
            const auto b = m->boxes(i);
            QCOMPARE(b.size(), a.size());
            for (std::size_t j = 0; j < a.size(); ++j) {
                QCOMPARE(b[j].name, a[j].name);
                LPG_NEAR("box mass × 8", b[j].mass, 8 * a[j].mass, 1e-15, 0);
                LPG_NEAR("box length × 2", b[j].length, 2 * a[j].length, 1e-15, 0);
                LPG_NEAR("box width × 2", b[j].width, 2 * a[j].width, 1e-15, 0);
                LPG_NEAR("box offset × 2", b[j].d, 2 * a[j].d, 1e-15, 0);
            }
            continue;
        }
        const auto law = laws().find(key);
        QVERIFY2(law != laws().end(), ("no scaling law listed for " + key).c_str());
        LPG_NEAR(key.c_str(), m->number(i), factor8(law->second) * ref->number(i), 1e-15, 0);
    }
    // Spot checks with the §6 numbers.
    if (machine == QLatin1String(kMH)) {
        LPG_NEAR("L_boom 8 → 16", param(*m, "L_boom"), 16, 1e-15, 0);
        LPG_NEAR("m_boom 3200 → 25600", param(*m, "m_boom"), 25600, 1e-15, 0);
        LPG_NEAR("boom bore 150 → 424.26", param(*m, "boom_cylinder.bore_mm"), 424.26406871192853,
                 1e-15, 0);
        LPG_NEAR("c_dA 6 → 24", param(*m, "c_dA"), 24, 1e-15, 0);
        LPG_NEAR("p_max unchanged", param(*m, "p_max_bar"), 350, 0, 0);
    }
}

void TestScaling::pressuresUnchanged_data() {
    QTest::addColumn<QString>("machine");
    QTest::addColumn<double>("load"); // payload on the reference machine [kg]
    QTest::newRow("material handler") << QString(kMH) << 1000.0;
    QTest::newRow("forwarder") << QString(kFF) << 400.0;
}

// The S7 law (quasi-static): torques ∝ m·L ∝ k^(4/3), moment arms ∝ k^(1/3), so forces ∝ k;
// areas ∝ bore² ∝ k; hence pressures are unchanged. The same plan runs on the reference and on
// the machine scaled with k = 8, with the payload scaled too (the payload is part of the
// tip mass). Then also lengths × 2, rod speeds × 2 (angular speeds unchanged), torques and
// powers × 16, swing inertia ∝ m·L² × 32, slewing-ring friction ∝ k^(4/3) × 16.
void TestScaling::pressuresUnchanged() {
    QFETCH(QString, machine);
    QFETCH(double, load);
    const std::string id = machine.toStdString();
    const double m0 = presets().find(id)->operatingMass();
    const std::string pose = "{\"boom\": 70, \"arm\": 60, \"swing\": 0}";
    LPG_RUN(a, planText(preset(id), pose, cycleTasks(load)));
    const std::string scaled = "{\"preset\": \"" + id + "\", \"scale_to_mass\": " +
                               QByteArray::number(8 * m0, 'g', 17).toStdString() + "}";
    LPG_RUN(b, planText(scaled, pose, cycleTasks(8 * load)));
    QCOMPARE(b.c.profile.size, a.c.profile.size);
    struct ChannelLaw {
        const char* channel;
        double factor;
    };
    const ChannelLaw channelLaws[] = {
        {"boom_cyl_pressure_bar", 1}, {"arm_cyl_pressure_bar", 1}, {"boom_cyl_force_kN", 8},
        {"arm_cyl_force_kN", 8},      {"boom_torque_kNm", 16},     {"arm_torque_kNm", 16},
        {"boom_cyl_length_m", 2},     {"arm_cyl_length_m", 2},     {"boom_cyl_speed_m_s", 2},
        {"arm_cyl_speed_m_s", 2},     {"boom_power_kW", 16},       {"arm_power_kW", 16},
        {"boom_demand_kW", 16}, // also in lowering: p_back·A·|v| ∝ k·k^(1/3)
        {"arm_demand_kW", 16},        {"swing_inertia_kgm2", 32},  {"swing_friction_kNm", 16},
    };
    for (const ChannelLaw& law : channelLaws) {
        const Eigen::ArrayXd& x = a.col(law.channel);
        const Eigen::ArrayXd& y = b.col(law.channel);
        const double floor = 1e-12 * maxAbs(x) * law.factor;
        for (Eigen::Index k = 0; k < x.size(); ++k)
            LPG_NEAR(law.channel, y[k], law.factor * x[k], 1e-9, floor);
    }
    QVERIFY(maxAbs(a.col("boom_cyl_pressure_bar")) > 1e6);
}

// "scale_to_mass" with "overrides": the preset is scaled first, then the overrides apply, so an
// overridden value is taken as written (not scaled) and the rest follows the scaling law.
// k = 70000/35000 = 2: L_boom = 8·2^(1/3) = 10.0793684 m, m_boom = 6400 kg, boom rod
// 100·√2 = 141.421356 mm; overrides m_grapple 2000 (scaled preset: 3000), boom bore 200 mm
// (scaled: 212.13), L_arm 7 m (scaled: 8.1894868).
void TestScaling::scaleThenOverride() {
    const std::string machine =
        "{\"preset\": \"material_handler_35t\", \"scale_to_mass\": 70000, \"overrides\": "
        "{\"m_grapple\": 2000, \"boom_cylinder\": {\"bore_mm\": 200}, \"L_arm\": 7}}";
    LPG_RUN(r, planText(machine, "{\"boom\": 45, \"arm\": 90}",
                        "{\"task\": \"wait\", \"params\": {\"duration\": 1}}"));
    const lpg::MachineRef& ref = r.plan.machine;
    QVERIFY(ref.machine && ref.base);
    QCOMPARE(ref.scale_to_mass.value_or(0), 70000.0);
    const lpg::Machine& m = *ref.machine;
    const lpg::Machine& base = *ref.base;
    LPG_NEAR("operating mass", m.operatingMass(), 70000, 0, 0);
    LPG_NEAR("base m_grapple = 2·1500", param(base, "m_grapple"), 3000, 1e-15, 0);
    LPG_NEAR("override m_grapple", param(m, "m_grapple"), 2000, 0, 0);
    LPG_NEAR("override bore", param(m, "boom_cylinder.bore_mm"), 200, 0, 0);
    LPG_NEAR("override L_arm", param(m, "L_arm"), 7, 0, 0);
    LPG_NEAR("scaled L_boom", param(m, "L_boom"), 10.079368399158986, 1e-15, 0);
    LPG_NEAR("scaled m_boom", param(m, "m_boom"), 6400, 1e-15, 0);
    LPG_NEAR("scaled boom rod", param(m, "boom_cylinder.rod_mm"), 141.42135623730951, 1e-15, 0);
    // The mechanics use the final machine: τ_D at (45°, 90°) with L_arm = 7, m_arm = 3200,
    // m_tip = 2000: φ = −45°, τ_D = 9.81·(3200·3.5 + 2000·7)·0.7071068 = 9.81·25200·0.7071068
    // = 247212·0.7071068 = 174805.28 N m.
    LPG_NEAR("tau_D on the final machine", r.col("arm_torque_kNm")[0], 174805.2815906888, 1e-9, 0);
}

// `lpg-cli scale material_handler_35t --mass 70000 -o F` writes a machine file that reads back
// with k = 2.
void TestScaling::cliScale() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString out = dir.filePath("mh70.json");
    QProcess p;
    p.start(QStringLiteral(LPG_BINARY_DIR "/bin/lpg-cli"),
            {"scale", "material_handler_35t", "--mass", "70000", "-o", out});
    QVERIFY2(p.waitForFinished(30000), "lpg-cli did not finish");
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0,
             p.readAllStandardError().constData());
    lpg::Messages msgs;
    const auto m = lpg::io::loadMachineFile(out.toStdString(), msgs);
    QVERIFY2(m, qPrintable(allTexts(msgs)));
    const auto ref = presets().find(kMH);
    const double k = m->operatingMass() / ref->operatingMass();
    QCOMPARE(k, 2.0);
    const double c = std::cbrt(2.0); // 1.2599210
    LPG_NEAR("L_boom", param(*m, "L_boom"), 8 * c, 1e-15, 0);
    LPG_NEAR("r_A", param(*m, "r_A"), 0.8 * c, 1e-15, 0);
    LPG_NEAR("y_c", param(*m, "boom_cylinder.y_c"), -0.7071 * c, 1e-15, 0);
    LPG_NEAR("m_arm", param(*m, "m_arm"), 3200, 1e-15, 0);
    LPG_NEAR("arm bore", param(*m, "arm_cylinder.bore_mm"), 160 * std::sqrt(2.0), 1e-15, 0);
    LPG_NEAR("c_dA", param(*m, "c_dA"), 6 * std::cbrt(4.0), 1e-15, 0);
    LPG_NEAR("mu", param(*m, "mu"), 0.006, 0, 0);
    QCOMPARE(m->choice(static_cast<std::size_t>(m->findParameter("arm_cylinder.layout"))),
             std::string("direct"));
    const auto boxes = m->boxes(static_cast<std::size_t>(m->findParameter("boxes")));
    QCOMPARE(boxes.size(), std::size_t(2));
    LPG_NEAR("counterweight mass", boxes[1].mass, 13000, 1e-15, 0);
    LPG_NEAR("counterweight offset", boxes[1].d, -3 * c, 1e-15, 0);
}

QTEST_GUILESS_MAIN(TestScaling)
#include "test_scaling.moc"
