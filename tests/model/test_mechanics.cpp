// Mechanics of the boom-arm crane (model.md §4): joint torques, boom and arm cylinders in both
// layouts, the power identities, rod speeds, the lowering rule, rigid-body dynamics, swing and
// drive. Every expected value is worked out by hand from the spec (arithmetic in the comments)
// or checked along an independent route (finite differences, law of cosines, angular momentum).

#include "machinetest.h"

#include <QFileInfo>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace lpgtest;

namespace {

//! The boom–arm crane (material handler, forest forwarder), for which the example identities
//! below are written; the other machine types check theirs in their own suites.
bool isBoomArmCrane(const lpg::Machine& m) {
    return m.findParameter("boom_cylinder.n") >= 0 && m.findParameter("arm_cylinder.layout") >= 0;
}

//! A plan that holds the pose (θ1, θ2, ψ = 0) for 0.1 s with the given payload.
std::string holdPlan(const std::string& presetId, double boom, double arm, double payload,
                     const std::string& extra = {}) {
    const std::string pose = "{\"boom\": " + QByteArray::number(boom).toStdString() +
                             ", \"arm\": " + QByteArray::number(arm).toStdString() +
                             ", \"swing\": 0}";
    const std::string task = "{\"task\": \"wait\", \"params\": {\"time_ini\": 0, \"duration\": "
                             "0.1, \"load\": " +
                             QByteArray::number(payload).toStdString() + "}}";
    return planText(preset(presetId), pose, task, 0.05, extra);
}

} // namespace

class TestMechanics : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void poseTable_data();
    void poseTable();
    void powerIdentity_data();
    void powerIdentity();
    void rodSpeedFiniteDifference_data();
    void rodSpeedFiniteDifference();
    void lowering_data();
    void lowering();
    void rigidBodyAtRest();
    void rigidBodyCruise_data();
    void rigidBodyCruise();
    void rigidBodyRamp();
    void drive_data();
    void drive();
    void driveOnlyInDriveTasks();
    void swingInertia_data();
    void swingInertia();
    void swingFriction_data();
    void swingFriction();
    void swingInertiaRate();
};

void TestMechanics::initTestCase() {
    QVERIFY(presets().find(kMH));
    QVERIFY(presets().find(kFF));
}

// §4.1–4.3 at held poses, with and without payload. Columns are SI: torques [N m], lengths and
// moment arms [m], forces [N], pressures [Pa].
void TestMechanics::poseTable_data() {
    QTest::addColumn<QString>("machine");
    QTest::addColumn<double>("boom");    // θ1 [deg]
    QTest::addColumn<double>("arm");     // θ2 [deg]
    QTest::addColumn<double>("payload"); // [kg]
    QTest::addColumn<double>("tauA");
    QTest::addColumn<double>("tauD");
    QTest::addColumn<double>("boomLength");
    QTest::addColumn<double>("boomArm");
    QTest::addColumn<double>("boomForce");
    QTest::addColumn<double>("boomPressure");
    QTest::addColumn<double>("armLength");
    QTest::addColumn<double>("armArm");
    QTest::addColumn<double>("armForce");
    QTest::addColumn<double>("armPressure");

    // Material handler (direct layout): L_b 8, L_a 6.5, m_b 3200, m_a 1600, m_grapple 1500,
    // l_AB 3, C = (0.7071, −0.7071), l_BD 3.5, l_DC 1 (s = +1). Forwarder (lever layout):
    // L_b = L_a = 3.5, m_b 500, m_a 300, m_grapple 260, l_AB 0.5, C = (0.25, −1.5), l_BD 2,
    // l_DC 0.45 (s = −1). u(x) = (cos x, sin x); a × b = a_x·b_y − a_y·b_x; r = signed moment arm.
    // Areas n·π·D²/4 and n·π·(D² − d²)/4: material handler boom (2 × Ø150/Ø100)
    // 0.03534292 | 0.01963495 m², arm (Ø160/Ø110) 0.02010619 | 0.01060288 m²; forwarder boom
    // (Ø140/Ø80) 0.0153938 | 0.01036726 m², arm (Ø110/Ø60) 0.009503318 | 0.006675884 m².
    // Values "a | b" are without | with payload.
    // (45°, 90°): φ = -45°; cos θ1 = 0.7071068, sin θ1 = 0.7071068, cos φ = 0.7071068.
    //   m_tip = 1500 | 3500: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 37600 | 53600 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 14950 | 27950 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 364524.506 | 565689.314 N m,
    //   τ_D = g·k2·cos φ = 103703.927 | 193881.255 N m.
    //   boom: B = 3·u(θ1) = (2.12132, 2.12132), B − C = (1.41422, 2.82842),
    //     l = 3.16227463 m, r = (B × (B − C))/l = 2.999971/3.162275
    //     = 0.94867511 m; F = τ_A/r = 384245.884 | 596294.04 N,
    //     p = |F|/A_piston = 10871934.5 | 16871670 Pa.
    //   arm: B' = −3.5·u(θ1) = (-2.474874, -2.474874),
    //     C' = +1·u(φ) = (0.7071068, -0.7071068), C' − B' = (3.181981, 1.767767),
    //     l = 3.64005494 m, r = (C' × (C' − B'))/l = 3.5/3.640055
    //     = 0.961523948 m; F = τ_D/r = 107853.712 | 201639.549 N,
    //     p = |F|/A_piston = 5364203.56 | 10028728.4 Pa.
    QTest::newRow("MH 45/90 empty")
        << QString(kMH) << 45.0 << 90.0 << 0.0 << 364524.5059 << 103703.927 << 3.162274628
        << 0.9486751099 << 384245.8836 << 10871934.53 << 3.640054945 << 0.9615239476 << 107853.712
        << 5364203.563;
    QTest::newRow("MH 45/90 load 2000")
        << QString(kMH) << 45.0 << 90.0 << 2000.0 << 565689.314 << 193881.2548 << 3.162274628
        << 0.9486751099 << 596294.0401 << 16871670.05 << 3.640054945 << 0.9615239476 << 201639.5486
        << 10028728.4;
    // (70°, 60°): φ = -50°; cos θ1 = 0.3420201, sin θ1 = 0.9396926, cos φ = 0.6427876.
    //   m_tip = 1500 | 3500: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 37600 | 53600 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 14950 | 27950 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 220427.091 | 356085.277 N m,
    //   τ_D = g·k2·cos φ = 94270.9094 | 176245.613 N m.
    //   boom: B = 3·u(θ1) = (1.02606, 2.819078), B − C = (0.3189604, 3.526178),
    //     l = 3.54057426 m, r = (B × (B − C))/l = 2.718897/3.540574
    //     = 0.767925508 m; F = τ_A/r = 287042.283 | 463697.68 N,
    //     p = |F|/A_piston = 8121635.25 | 13119960.5 Pa.
    //   arm: B' = −3.5·u(θ1) = (-1.197071, -3.288924),
    //     C' = +1·u(φ) = (0.6427876, -0.7660444), C' − B' = (1.839858, 2.52288),
    //     l = 3.122499 m, r = (C' × (C' − B'))/l = 3.031089/3.122499
    //     = 0.970725343 m; F = τ_D/r = 97113.8851 | 181560.742 N,
    //     p = |F|/A_piston = 4830048.39 | 9030090.47 Pa.
    QTest::newRow("MH 70/60 empty")
        << QString(kMH) << 70.0 << 60.0 << 0.0 << 220427.0914 << 94270.90944 << 3.540574258
        << 0.7679255083 << 287042.2834 << 8121635.251 << 3.122498999 << 0.9707253434 << 97113.88508
        << 4830048.392;
    QTest::newRow("MH 70/60 load 2000")
        << QString(kMH) << 70.0 << 60.0 << 2000.0 << 356085.277 << 176245.6133 << 3.540574258
        << 0.7679255083 << 463697.6805 << 13119960.52 << 3.122498999 << 0.9707253434 << 181560.7417
        << 9030090.471;
    // (0°, 170°): φ = -10°; cos θ1 = 1, sin θ1 = 0, cos φ = 0.9848078.
    //   m_tip = 1500 | 3500: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 37600 | 53600 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 14950 | 27950 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 513287.413 | 795839.945 N m,
    //   τ_D = g·k2·cos φ = 144431.413 | 270023.945 N m.
    //   boom: B = 3·u(θ1) = (3, 0), B − C = (2.2929, 0.7071),
    //     l = 2.39945428 m, r = (B × (B − C))/l = 2.1213/2.399454
    //     = 0.884076026 m; F = τ_A/r = 580591.937 | 900194.013 N,
    //     p = |F|/A_piston = 16427391.4 | 25470280.3 Pa.
    //   arm: B' = −3.5·u(θ1) = (-3.5, -0),
    //     C' = +1·u(φ) = (0.9848078, -0.1736482), C' − B' = (4.484808, -0.1736482),
    //     l = 4.48816825 m, r = (C' × (C' − B'))/l = 0.6077686/4.488168
    //     = 0.135415739 m; F = τ_D/r = 1066577.74 | 1994036.64 N,
    //     p = |F|/A_piston = 53047224.7 | 99175246.1 Pa.
    QTest::newRow("MH 0/170 empty")
        << QString(kMH) << 0.0 << 170.0 << 0.0 << 513287.4127 << 144431.4127 << 2.399454275
        << 0.8840760258 << 580591.9374 << 16427391.42 << 4.488168253 << 0.1354157392 << 1066577.737
        << 53047224.68;
    QTest::newRow("MH 0/170 load 2000")
        << QString(kMH) << 0.0 << 170.0 << 2000.0 << 795839.9454 << 270023.9454 << 2.399454275
        << 0.8840760258 << 900194.0129 << 25470280.34 << 4.488168253 << 0.1354157392 << 1994036.638
        << 99175246.14;
    // (60°, 120°): φ = 0°; cos θ1 = 0.5, sin θ1 = 0.8660254, cos φ = 1.
    //   m_tip = 1500 | 3500: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 37600 | 53600 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 14950 | 27950 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 331087.5 | 537097.5 N m,
    //   τ_D = g·k2·cos φ = 146659.5 | 274189.5 N m.
    //   boom: B = 3·u(θ1) = (1.5, 2.598076), B − C = (0.7929, 3.305176),
    //     l = 3.39895281 m, r = (B × (B − C))/l = 2.89775/3.398953
    //     = 0.852541901 m; F = τ_A/r = 388353.346 | 629995.428 N,
    //     p = |F|/A_piston = 10988151.9 | 17825224.3 Pa.
    //   arm: B' = −3.5·u(θ1) = (-1.75, -3.031089),
    //     C' = +1·u(φ) = (1, 0), C' − B' = (2.75, 3.031089),
    //     l = 4.09267639 m, r = (C' × (C' − B'))/l = 3.031089/4.092676
    //     = 0.740612897 m; F = τ_D/r = 198024.502 | 370219.721 N,
    //     p = |F|/A_piston = 9848930.73 | 18413218.3 Pa.
    QTest::newRow("MH 60/120 empty") << QString(kMH) << 60.0 << 120.0 << 0.0 << 331087.5 << 146659.5
                                     << 3.398952809 << 0.8525419009 << 388353.3462 << 10988151.95
                                     << 4.092676386 << 0.7406128967 << 198024.502 << 9848930.731;
    QTest::newRow("MH 60/120 load 2000")
        << QString(kMH) << 60.0 << 120.0 << 2000.0 << 537097.5 << 274189.5 << 3.398952809
        << 0.8525419009 << 629995.4283 << 17825224.27 << 4.092676386 << 0.7406128967 << 370219.721
        << 18413218.32;
    // (30°, 135°): φ = -15°; cos θ1 = 0.8660254, sin θ1 = 0.5, cos φ = 0.9659258.
    //   m_tip = 1500 | 3500: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 37600 | 53600 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 14950 | 27950 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 461100.865 | 720216.733 N m,
    //   τ_D = g·k2·cos φ = 141662.199 | 264846.719 N m.
    //   boom: B = 3·u(θ1) = (2.598076, 1.5), B − C = (1.890976, 2.2071),
    //     l = 2.90638632 m, r = (B × (B − C))/l = 2.89775/2.906386
    //     = 0.997028395 m; F = τ_A/r = 462475.158 | 722363.311 N,
    //     p = |F|/A_piston = 13085370.2 | 20438700.7 Pa.
    //   arm: B' = −3.5·u(θ1) = (-3.031089, -1.75),
    //     C' = +1·u(φ) = (0.9659258, -0.258819), C' − B' = (3.997015, 1.491181),
    //     l = 4.2661162 m, r = (C' × (C' − B'))/l = 2.474874/4.266116
    //     = 0.580123376 m; F = τ_D/r = 244193.226 | 456535.162 N,
    //     p = |F|/A_piston = 12145174.7 | 22706196.2 Pa.
    QTest::newRow("MH 30/135 empty")
        << QString(kMH) << 30.0 << 135.0 << 0.0 << 461100.8651 << 141662.1987 << 2.90638632
        << 0.9970283954 << 462475.1584 << 13085370.22 << 4.266116204 << 0.5801233758 << 244193.2262
        << 12145174.69;
    QTest::newRow("MH 30/135 load 2000")
        << QString(kMH) << 30.0 << 135.0 << 2000.0 << 720216.7331 << 264846.7193 << 2.90638632
        << 0.9970283954 << 722363.3112 << 20438700.75 << 4.266116204 << 0.5801233758 << 456535.162
        << 22706196.16;
    // (75°, 120°): φ = 15°; cos θ1 = 0.258819, sin θ1 = 0.9659258, cos φ = 0.9659258.
    //   m_tip = 1500 | 3500: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 37600 | 53600 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 14950 | 27950 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 237129.156 | 400937.914 N m,
    //   τ_D = g·k2·cos φ = 141662.199 | 264846.719 N m.
    //   boom: B = 3·u(θ1) = (0.7764571, 2.897777), B − C = (0.06935714, 3.604877),
    //     l = 3.60554463 m, r = (B × (B − C))/l = 2.598051/3.605545
    //     = 0.720571111 m; F = τ_A/r = 329085.017 | 556416.859 N,
    //     p = |F|/A_piston = 9311201.28 | 15743376.6 Pa.
    //   arm: B' = −3.5·u(θ1) = (-0.9058667, -3.38074),
    //     C' = +1·u(φ) = (0.9659258, 0.258819), C' − B' = (1.871792, 3.639559),
    //     l = 4.09267639 m, r = (C' × (C' − B'))/l = 3.031089/4.092676
    //     = 0.740612897 m; F = τ_D/r = 191276.981 | 357604.79 N,
    //     p = |F|/A_piston = 9513336.55 | 17785803.1 Pa.
    QTest::newRow("MH 75/120 empty")
        << QString(kMH) << 75.0 << 120.0 << 0.0 << 237129.1564 << 141662.1987 << 3.605544626
        << 0.7205711107 << 329085.0173 << 9311201.28 << 4.092676386 << 0.7406128967 << 191276.9807
        << 9513336.554;
    QTest::newRow("MH 75/120 load 2000")
        << QString(kMH) << 75.0 << 120.0 << 2000.0 << 400937.9144 << 264846.7193 << 3.605544626
        << 0.7205711107 << 556416.8594 << 15743376.64 << 4.092676386 << 0.7406128967 << 357604.79
        << 17785803.12;
    // (100°, 175°): φ = 95°; cos θ1 = -0.1736482, sin θ1 = 0.9848078, cos φ = -0.08715574.
    //   m_tip = 1500 | 3500: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 37600 | 53600 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 14950 | 27950 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = -76833.3899 | -115204.18 N m,
    //   τ_D = g·k2·cos φ = -12782.2177 | -23897.1895 N m.
    //   boom: B = 3·u(θ1) = (-0.5209445, 2.954423), B − C = (-1.228045, 3.661523),
    //     l = 3.86197436 m, r = (B × (B − C))/l = 1.720713/3.861974
    //     = 0.445552623 m; F = τ_A/r = -172445.152 | -258564.698 N,
    //     p = |F|/A_annulus = 8782559.47 | 13168592 Pa.
    //   arm: B' = −3.5·u(θ1) = (0.6077686, -3.446827),
    //     C' = +1·u(φ) = (-0.08715574, 0.9961947), C' − B' = (-0.6949244, 4.443022),
    //     l = 4.49703935 m, r = (C' × (C' − B'))/l = 0.3050451/4.497039
    //     = 0.0678324284 m; F = τ_D/r = -188438.155 | -352297.42 N,
    //     p = |F|/A_annulus = 17772363.7 | 33226593.1 Pa.
    QTest::newRow("MH 100/175 empty")
        << QString(kMH) << 100.0 << 175.0 << 0.0 << -76833.38988 << -12782.21765 << 3.861974359
        << 0.4455526234 << -172445.152 << 8782559.474 << 4.497039347 << 0.06783242843
        << -188438.1549 << 17772363.74;
    QTest::newRow("MH 100/175 load 2000")
        << QString(kMH) << 100.0 << 175.0 << 2000.0 << -115204.1797 << -23897.18953 << 3.861974359
        << 0.4455526234 << -258564.6985 << 13168591.96 << 4.497039347 << 0.06783242843 << -352297.42
        << 33226593.08;
    // (85°, 190°): φ = 95°; cos θ1 = 0.08715574, sin θ1 = 0.9961947, cos φ = -0.08715574.
    //   m_tip = 1500 | 3500: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 37600 | 53600 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 14950 | 27950 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 19365.701 | 21930.6945 N m,
    //   τ_D = g·k2·cos φ = -12782.2177 | -23897.1895 N m.
    //   boom: B = 3·u(θ1) = (0.2614672, 2.988584), B − C = (-0.4456328, 3.695684),
    //     l = 3.72245477 m, r = (B × (B − C))/l = 2.298111/3.722455
    //     = 0.617364464 m; F = τ_A/r = 31368.3442 | 35523.0918 N,
    //     p = |F|/A_piston = 887542.584 | 1005097.89 Pa.
    //   arm: B' = −3.5·u(θ1) = (-0.3050451, -3.486681),
    //     C' = +1·u(φ) = (-0.08715574, 0.9961947), C' − B' = (0.2178894, 4.482876),
    //     l = 4.48816825 m, r = (C' × (C' − B'))/l = -0.6077686/4.488168
    //     = -0.135415739 m; F = τ_D/r = 94392.4076 | 176472.762 N,
    //     p = |F|/A_piston = 4694693.21 | 8777035.12 Pa.
    QTest::newRow("MH 85/190 empty")
        << QString(kMH) << 85.0 << 190.0 << 0.0 << 19365.70099 << -12782.21765 << 3.722454767
        << 0.6173644635 << 31368.34421 << 887542.5844 << 4.488168253 << -0.1354157392 << 94392.4076
        << 4694693.206;
    QTest::newRow("MH 85/190 load 2000")
        << QString(kMH) << 85.0 << 190.0 << 2000.0 << 21930.6945 << -23897.18953 << 3.722454767
        << 0.6173644635 << 35523.09179 << 1005097.894 << 4.488168253 << -0.1354157392 << 176472.762
        << 8777035.125;
    // (65°, 120°): φ = 5°; cos θ1 = 0.4226183, sin θ1 = 0.9063078, cos φ = 0.9961947.
    //   m_tip = 260 | 660: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 2835 | 4235 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 1435 | 2835 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 25777.3658 | 45263.343 N m,
    //   τ_D = g·k2·cos φ = 14023.7814 | 27705.5194 N m.
    //   boom: B = 0.5·u(θ1) = (0.2113091, 0.4531539), B − C = (-0.03869087, 1.953154),
    //     l = 1.95353708 m, r = (B × (B − C))/l = 0.4302522/1.953537
    //     = 0.220242643 m; F = τ_A/r = 117040.758 | 205515.8 N,
    //     p = |F|/A_piston = 7603108.21 | 13350553.2 Pa.
    //   arm: B' = −2·u(θ1) = (-0.8452365, -1.812616),
    //     C' = −0.45·u(φ) = (-0.4482876, -0.03922008), C' − B' = (0.3969489, 1.773395),
    //     l = 1.81727818 m, r = (C' × (C' − B'))/l = -0.7794229/1.817278
    //     = -0.428895735 m; F = τ_D/r = -32697.414 | -64597.3301 N,
    //     p = |F|/A_annulus = 4897840.06 | 9676220.61 Pa.
    QTest::newRow("FF 65/120 empty")
        << QString(kFF) << 65.0 << 120.0 << 0.0 << 25777.36583 << 14023.78143 << 1.953537078
        << 0.2202426432 << 117040.7576 << 7603108.213 << 1.817278185 << -0.4288957354
        << -32697.41402 << 4897840.064;
    QTest::newRow("FF 65/120 load 400")
        << QString(kFF) << 65.0 << 120.0 << 400.0 << 45263.34302 << 27705.51942 << 1.953537078
        << 0.2202426432 << 205515.8 << 13350553.25 << 1.817278185 << -0.4288957354 << -64597.33014
        << 9676220.614;
    // (30°, 90°): φ = -60°; cos θ1 = 0.8660254, sin θ1 = 0.5, cos φ = 0.5.
    //   m_tip = 260 | 660: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 2835 | 4235 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 1435 | 2835 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 31124.0106 | 49885.0035 N m,
    //   τ_D = g·k2·cos φ = 7038.675 | 13905.675 N m.
    //   boom: B = 0.5·u(θ1) = (0.4330127, 0.25), B − C = (0.1830127, 1.75),
    //     l = 1.75954359 m, r = (B × (B − C))/l = 0.7120191/1.759544
    //     = 0.404661218 m; F = τ_A/r = 76913.7472 | 123275.968 N,
    //     p = |F|/A_piston = 4996409.41 | 8008154.99 Pa.
    //   arm: B' = −2·u(θ1) = (-1.732051, -1),
    //     C' = −0.45·u(φ) = (-0.225, 0.3897114), C' − B' = (1.507051, 1.389711),
    //     l = 2.05 m, r = (C' × (C' − B'))/l = -0.9/2.05
    //     = -0.43902439 m; F = τ_D/r = -16032.5375 | -31674.0375 N,
    //     p = |F|/A_annulus = 2401560.09 | 4744545.54 Pa.
    QTest::newRow("FF 30/90 empty")
        << QString(kFF) << 30.0 << 90.0 << 0.0 << 31124.01061 << 7038.675 << 1.759543591
        << 0.4046612181 << 76913.74716 << 4996409.409 << 2.05 << -0.4390243902 << -16032.5375
        << 2401560.088;
    QTest::newRow("FF 30/90 load 400")
        << QString(kFF) << 30.0 << 90.0 << 400.0 << 49885.00351 << 13905.675 << 1.759543591
        << 0.4046612181 << 123275.9683 << 8008154.99 << 2.05 << -0.4390243902 << -31674.0375
        << 4744545.54;
    // (65°, 70°): φ = -45°; cos θ1 = 0.4226183, sin θ1 = 0.9063078, cos φ = 0.7071068.
    //   m_tip = 260 | 660: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 2835 | 4235 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 1435 | 2835 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 21707.774 | 37223.4178 N m,
    //   τ_D = g·k2·cos φ = 9954.18965 | 19665.5942 N m.
    //   boom: B = 0.5·u(θ1) = (0.2113091, 0.4531539), B − C = (-0.03869087, 1.953154),
    //     l = 1.95353708 m, r = (B × (B − C))/l = 0.4302522/1.953537
    //     = 0.220242643 m; F = τ_A/r = 98562.9927 | 169010.947 N,
    //     p = |F|/A_piston = 6402770.41 | 10979154.2 Pa.
    //   arm: B' = −2·u(θ1) = (-0.8452365, -1.812616),
    //     C' = −0.45·u(φ) = (-0.3181981, 0.3181981), C' − B' = (0.5270385, 2.130814),
    //     l = 2.19502534 m, r = (C' × (C' − B'))/l = -0.8457234/2.195025
    //     = -0.385290931 m; F = τ_D/r = -25835.515 | -51040.8955 N,
    //     p = |F|/A_annulus = 3869976.4 | 7645563.13 Pa.
    QTest::newRow("FF 65/70 empty")
        << QString(kFF) << 65.0 << 70.0 << 0.0 << 21707.77404 << 9954.189646 << 1.953537078
        << 0.2202426432 << 98562.99272 << 6402770.407 << 2.195025343 << -0.3852909313
        << -25835.51503 << 3869976.4;
    QTest::newRow("FF 65/70 load 400")
        << QString(kFF) << 65.0 << 70.0 << 400.0 << 37223.41778 << 19665.59418 << 1.953537078
        << 0.2202426432 << 169010.9474 << 10979154.17 << 2.195025343 << -0.3852909313
        << -51040.89555 << 7645563.131;
    // (30°, 120°): φ = -30°; cos θ1 = 0.8660254, sin θ1 = 0.5, cos φ = 0.8660254.
    //   m_tip = 260 | 660: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 2835 | 4235 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 1435 | 2835 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 36276.6783 | 60064.6641 N m,
    //   τ_D = g·k2·cos φ = 12191.3427 | 24085.3356 N m.
    //   boom: B = 0.5·u(θ1) = (0.4330127, 0.25), B − C = (0.1830127, 1.75),
    //     l = 1.75954359 m, r = (B × (B − C))/l = 0.7120191/1.759544
    //     = 0.404661218 m; F = τ_A/r = 89647.0349 | 148431.976 N,
    //     p = |F|/A_piston = 5823579.08 | 9642319.45 Pa.
    //   arm: B' = −2·u(θ1) = (-1.732051, -1),
    //     C' = −0.45·u(φ) = (-0.3897114, 0.225), C' − B' = (1.342339, 1.225),
    //     l = 1.81727818 m, r = (C' × (C' − B'))/l = -0.7794229/1.817278
    //     = -0.428895735 m; F = τ_D/r = -28424.9567 | -56156.6218 N,
    //     p = |F|/A_annulus = 4257856.35 | 8411862.54 Pa.
    QTest::newRow("FF 30/120 empty")
        << QString(kFF) << 30.0 << 120.0 << 0.0 << 36276.67833 << 12191.34272 << 1.759543591
        << 0.4046612181 << 89647.03488 << 5823579.075 << 1.817278185 << -0.4288957354
        << -28424.95672 << 4257856.348;
    QTest::newRow("FF 30/120 load 400")
        << QString(kFF) << 30.0 << 120.0 << 400.0 << 60064.66412 << 24085.33561 << 1.759543591
        << 0.4046612181 << 148431.9758 << 9642319.453 << 1.817278185 << -0.4288957354
        << -56156.62182 << 8411862.541;
    // (80°, 130°): φ = 30°; cos θ1 = 0.1736482, sin θ1 = 0.9848078, cos φ = 0.8660254.
    //   m_tip = 260 | 660: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 2835 | 4235 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 1435 | 2835 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 17020.733 | 31299.6099 N m,
    //   τ_D = g·k2·cos φ = 12191.3427 | 24085.3356 N m.
    //   boom: B = 0.5·u(θ1) = (0.08682409, 0.4924039), B − C = (-0.1631759, 1.992404),
    //     l = 1.99907468 m, r = (B × (B − C))/l = 0.2533371/1.999075
    //     = 0.126727183 m; F = τ_A/r = 134310.04 | 246984.185 N,
    //     p = |F|/A_piston = 8724941.54 | 16044389.4 Pa.
    //   arm: B' = −2·u(θ1) = (-0.3472964, -1.969616),
    //     C' = −0.45·u(φ) = (-0.3897114, -0.225), C' − B' = (-0.04241508, 1.744616),
    //     l = 1.74513103 m, r = (C' × (C' − B'))/l = -0.68944/1.745131
    //     = -0.395064891 m; F = τ_D/r = -30859.0892 | -60965.5177 N,
    //     p = |F|/A_annulus = 4622472.08 | 9132200.95 Pa.
    QTest::newRow("FF 80/130 empty")
        << QString(kFF) << 80.0 << 130.0 << 0.0 << 17020.73296 << 12191.34272 << 1.999074682
        << 0.1267271826 << 134310.04 << 8724941.537 << 1.745131027 << -0.3950648908 << -30859.08923
        << 4622472.085;
    QTest::newRow("FF 80/130 load 400")
        << QString(kFF) << 80.0 << 130.0 << 400.0 << 31299.60993 << 24085.33561 << 1.999074682
        << 0.1267271826 << 246984.1851 << 16044389.35 << 1.745131027 << -0.3950648908
        << -60965.51775 << 9132200.948;
    // (45°, 150°): φ = 15°; cos θ1 = 0.7071068, sin θ1 = 0.7071068, cos φ = 0.9659258.
    //   m_tip = 260 | 660: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 2835 | 4235 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 1435 | 2835 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = 33263.2701 | 56240.6999 N m,
    //   τ_D = g·k2·cos φ = 13597.6759 | 26863.7012 N m.
    //   boom: B = 0.5·u(θ1) = (0.3535534, 0.3535534), B − C = (0.1035534, 1.853553),
    //     l = 1.85644377 m, r = (B × (B − C))/l = 0.6187184/1.856444
    //     = 0.333281537 m; F = τ_A/r = 99805.319 | 168748.321 N,
    //     p = |F|/A_piston = 6483473.41 | 10962093.7 Pa.
    //   arm: B' = −2·u(θ1) = (-1.414214, -1.414214),
    //     C' = −0.45·u(φ) = (-0.4346666, -0.1164686), C' − B' = (0.9795469, 1.297745),
    //     l = 1.62593182 m, r = (C' × (C' − B'))/l = -0.45/1.625932
    //     = -0.276764373 m; F = τ_D/r = -49130.8754 | -97063.4368 N,
    //     p = |F|/A_annulus = 7359455.7 | 14539412.5 Pa.
    QTest::newRow("FF 45/150 empty")
        << QString(kFF) << 45.0 << 150.0 << 0.0 << 33263.27011 << 13597.67593 << 1.856443771
        << 0.333281537 << 99805.31897 << 6483473.413 << 1.625931817 << -0.2767643731 << -49130.8754
        << 7359455.698;
    QTest::newRow("FF 45/150 load 400")
        << QString(kFF) << 45.0 << 150.0 << 400.0 << 56240.69994 << 26863.70123 << 1.856443771
        << 0.333281537 << 168748.3214 << 10962093.67 << 1.625931817 << -0.2767643731 << -97063.43677
        << 14539412.48;
    // (120°, 160°): φ = 100°; cos θ1 = -0.5, sin θ1 = 0.8660254, cos φ = -0.1736482.
    //   m_tip = 260 | 660: k1 = m_b·L_b/2 + (m_a + m_tip)·L_b = 2835 | 4235 kg m,
    //   k2 = m_a·L_a/2 + m_tip·L_a = 1435 | 2835 kg m;
    //   τ_A = g·(k1·cos θ1 + k2·cos φ) = -16350.1812 | -25602.0652 N m,
    //   τ_D = g·k2·cos φ = -2444.50617 | -4829.39025 N m.
    //   boom: B = 0.5·u(θ1) = (-0.25, 0.4330127), B − C = (-0.5, 1.933013),
    //     l = 1.99663169 m, r = (B × (B − C))/l = -0.2667468/1.996632
    //     = -0.133598413 m; F = τ_A/r = 122383.05 | 191634.502 N,
    //     p = |F|/A_piston = 7950149.92 | 12448807.4 Pa.
    //   arm: B' = −2·u(θ1) = (1, -1.732051),
    //     C' = −0.45·u(φ) = (0.07814168, -0.4431635), C' − B' = (-0.9218583, 1.288887),
    //     l = 1.58463033 m, r = (C' × (C' − B'))/l = -0.3078181/1.58463
    //     = -0.194252327 m; F = τ_D/r = 12584.1796 | 24861.428 N,
    //     p = |F|/A_piston = 1324188.03 | 2616078.79 Pa.
    QTest::newRow("FF 120/160 empty")
        << QString(kFF) << 120.0 << 160.0 << 0.0 << -16350.18117 << -2444.506174 << 1.99663169
        << -0.1335984127 << 122383.0496 << 7950149.919 << 1.58463033 << -0.194252327 << 12584.17962
        << 1324188.027;
    QTest::newRow("FF 120/160 load 400")
        << QString(kFF) << 120.0 << 160.0 << 400.0 << -25602.06525 << -4829.390246 << 1.99663169
        << -0.1335984127 << 191634.5017 << 12448807.43 << 1.58463033 << -0.194252327 << 24861.42803
        << 2616078.785;
}

void TestMechanics::poseTable() {
    QFETCH(QString, machine);
    QFETCH(double, boom);
    QFETCH(double, arm);
    QFETCH(double, payload);
    QFETCH(double, tauA);
    QFETCH(double, tauD);
    QFETCH(double, boomLength);
    QFETCH(double, boomArm);
    QFETCH(double, boomForce);
    QFETCH(double, boomPressure);
    QFETCH(double, armLength);
    QFETCH(double, armArm);
    QFETCH(double, armForce);
    QFETCH(double, armPressure);

    // Independent check of the table's geometry (law of cosines in the triangles A-B-C and
    // B'-D-C'; |r| = twice the triangle's area / l), so a typo in the table cannot hide.
    {
        const bool mh = machine == QLatin1String(kMH);
        const double lAB = mh ? 3.0 : 0.5;
        const double xc = mh ? 0.7071 : 0.25;
        const double yc = mh ? -0.7071 : -1.5;
        const double c = std::hypot(xc, yc);
        const double gamma = boom * kDeg - std::atan2(yc, xc); // angle C-A-B
        const double lb = std::sqrt(lAB * lAB + c * c - 2 * lAB * c * std::cos(gamma));
        LPG_NEAR("table boom length", boomLength, lb, 1e-9, 0);
        LPG_NEAR("table |boom moment arm|", std::fabs(boomArm),
                 lAB * c * std::fabs(std::sin(gamma)) / lb, 1e-9, 0);
        const double lBD = mh ? 3.5 : 2.0;
        const double lDC = mh ? 1.0 : 0.45;
        const double delta = mh ? arm * kDeg : (180 - arm) * kDeg; // angle B'-D-C'
        const double la = std::sqrt(lBD * lBD + lDC * lDC - 2 * lBD * lDC * std::cos(delta));
        LPG_NEAR("table arm length", armLength, la, 1e-9, 0);
        LPG_NEAR("table |arm moment arm|", std::fabs(armArm),
                 lBD * lDC * std::fabs(std::sin(delta)) / la, 1e-9, 0);
    }

    LPG_RUN(r, holdPlan(machine.toStdString(), boom, arm, payload));
    QVERIFY(r.c.profile.size >= 3);
    // The table has 10 significant digits.
    const double rel = 2e-9;
    for (Eigen::Index k : {Eigen::Index(0), Eigen::Index(r.c.profile.size - 1)}) {
        LPG_NEAR("boom angle", r.col("boom_angle_deg")[k], boom * kDeg, 1e-14, 1e-14);
        LPG_NEAR("payload", r.col("payload_kg")[k], payload, 0, 0);
        LPG_NEAR("tau_A", r.col("boom_torque_kNm")[k], tauA, rel, 0);
        LPG_NEAR("tau_D", r.col("arm_torque_kNm")[k], tauD, rel, 0);
        LPG_NEAR("boom cylinder length", r.col("boom_cyl_length_m")[k], boomLength, rel, 0);
        LPG_NEAR("boom cylinder force", r.col("boom_cyl_force_kN")[k], boomForce, rel, 0);
        LPG_NEAR("boom cylinder pressure", r.col("boom_cyl_pressure_bar")[k], boomPressure, rel, 0);
        LPG_NEAR("arm cylinder length", r.col("arm_cyl_length_m")[k], armLength, rel, 0);
        LPG_NEAR("arm cylinder force", r.col("arm_cyl_force_kN")[k], armForce, rel, 0);
        LPG_NEAR("arm cylinder pressure", r.col("arm_cyl_pressure_bar")[k], armPressure, rel, 0);
        // The moment arm is not a channel: F·r must give back the joint torque.
        LPG_NEAR("boom F·r = tau_A", r.col("boom_cyl_force_kN")[k] * boomArm, tauA, rel, 0);
        LPG_NEAR("arm F·r = tau_D", r.col("arm_cyl_force_kN")[k] * armArm, tauD, rel, 0);
        // Held pose: no rate, so no rod speed, power, demand or recoverable power.
        for (const char* c :
             {"boom_cyl_speed_m_s", "boom_power_kW", "boom_demand_kW", "boom_recoverable_kW",
              "arm_cyl_speed_m_s", "arm_power_kW", "arm_demand_kW", "arm_recoverable_kW"})
            LPG_NEAR(c, r.col(c)[k], 0.0, 0, 0);
    }
}

// P = τ·θ̇ = F·v at every sample of every bundled crane example, and the demand and recoverable
// channels follow §4.3 from P and v at every sample.
void TestMechanics::powerIdentity_data() {
    addExampleRows();
}

void TestMechanics::powerIdentity() {
    QFETCH(QString, example);
    const Run r = runExample(example.toStdString());
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const lpg::Machine& machine = *r.plan.machine.machine;
    if (!isBoomArmCrane(machine))
        QSKIP("not a boom-arm crane");
    // Areas from the machine's cylinder parameters, n·π·D²/4 and n·π·(D² − d²)/4 (for the
    // presets: boom 0.03534292 | 0.01963495 m², arm 0.02010619 | 0.01060288 m² on the material
    // handler; boom 0.0153938 | 0.01036726 m², arm 0.009503318 | 0.006675884 m² on the forwarder).
    auto value = [&](const std::string& key) {
        return machine.number(static_cast<std::size_t>(machine.findParameter(key)));
    };
    auto areas = [&](const std::string& c) {
        const double n = value(c + ".n");
        const double D = value(c + ".bore_mm") * 1e-3;
        const double d = value(c + ".rod_mm") * 1e-3;
        return std::pair<double, double>(n * std::numbers::pi * D * D / 4,
                                         n * std::numbers::pi * (D * D - d * d) / 4);
    };
    const auto [boomPiston, boomAnnulus] = areas("boom_cylinder");
    const auto [armPiston, armAnnulus] = areas("arm_cylinder");
    const double pBack = value("p_back_bar") * 1e5;
    int lowering = 0;
    struct Cyl {
        const char* id;
        const char* rate;
        double piston, annulus;
    };
    for (const Cyl& cyl : {Cyl{"boom", "boom_rate_deg_s", boomPiston, boomAnnulus},
                           Cyl{"arm", "arm_rate_deg_s", armPiston, armAnnulus}}) {
        const std::string id = cyl.id;
        const Eigen::ArrayXd& tau = r.col(id + "_torque_kNm");
        const Eigen::ArrayXd& rate = r.col(cyl.rate);
        const Eigen::ArrayXd& F = r.col(id + "_cyl_force_kN");
        const Eigen::ArrayXd& v = r.col(id + "_cyl_speed_m_s");
        const Eigen::ArrayXd& P = r.col(id + "_power_kW");
        const Eigen::ArrayXd& dem = r.col(id + "_demand_kW");
        const Eigen::ArrayXd& rec = r.col(id + "_recoverable_kW");
        QVERIFY(P.size() == static_cast<Eigen::Index>(r.c.profile.size));
        const double scale = maxAbs(P);
        QVERIFY2(scale > 100, "the cylinder never moves"); // [W]
        for (Eigen::Index k = 0; k < P.size(); ++k) {
            // Rounding only: the three products agree to ~1e-15 relative.
            LPG_NEAR("P = tau·rate", P[k], tau[k] * rate[k], 0, 1e-12 * scale);
            LPG_NEAR("P = F·v", P[k], F[k] * v[k], 0, 1e-12 * scale);
            if (P[k] >= 0) {
                LPG_NEAR("demand = P when P >= 0", dem[k], P[k], 0, 0);
                LPG_NEAR("recoverable = 0 when P >= 0", rec[k], 0.0, 0, 0);
            } else {
                ++lowering;
                const double fill = v[k] > 0 ? cyl.piston : cyl.annulus;
                LPG_NEAR("lowering demand = p_back·A_fill·|v|", dem[k],
                         pBack * fill * std::fabs(v[k]), 1e-8, 0);
                LPG_NEAR("recoverable = -P", rec[k], -P[k], 0, 0);
            }
        }
    }
    QVERIFY2(lowering > 0, "no lowering sample: the p_back rule is not exercised");
}

// Rod speed, on every bundled crane example: central difference of the length channel against
// the speed channel.
// Error bound of (l(t+h) − l(t−h))/(2h) − l'(t): in a smooth stretch h²/6·|l'''| with
// |l'''| ≲ 3·|l''|·θ̇·θ̈ + … ≈ 1.5 m/s³ here (l'' ≲ 3 m, θ̇ ≤ 0.35 rad/s, θ̈ ≤ 0.44 rad/s²),
// i.e. ≤ 2.5e-5 m/s at h = 0.01 s; where the joint acceleration jumps by Δα inside the window
// the rod speed has a kink and the error is at most |r|·Δα·h/4, with |r| ≤ 1 m for all four
// cylinders (the distance of a joint from the cylinder line is at most the shorter pin
// distance: l_AB, |C|, l_BD, l_DC).
void TestMechanics::rodSpeedFiniteDifference_data() {
    addExampleRows();
}

void TestMechanics::rodSpeedFiniteDifference() {
    QFETCH(QString, example);
    const Run r = runExample(example.toStdString());
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    if (!isBoomArmCrane(*r.plan.machine.machine))
        QSKIP("not a boom-arm crane");
    const double h = r.c.profile.dt;
    for (const char* id : {"boom", "arm"}) {
        const std::string s = id;
        const Eigen::ArrayXd& l = r.col(s + "_cyl_length_m");
        const Eigen::ArrayXd& v = r.col(s + "_cyl_speed_m_s");
        const Eigen::ArrayXd& acc = r.col(s + "_accel_deg_s2");
        QVERIFY(maxAbs(v) > 0.01);
        double worst = 0;
        for (Eigen::Index k = 1; k + 1 < l.size(); ++k) {
            const double fd = (l[k + 1] - l[k - 1]) / (2 * h);
            const double jump =
                std::max({std::fabs(acc[k + 1] - acc[k - 1]), std::fabs(acc[k + 1] - acc[k]),
                          std::fabs(acc[k] - acc[k - 1])});
            const double tol = 1.0 * jump * h / 4 + 2.5e-5 * (h / 0.01) * (h / 0.01) + 1e-9;
            worst = std::max(worst, std::fabs(fd - v[k]));
            QVERIFY2(std::fabs(fd - v[k]) <= tol,
                     qPrintable(QString("%1 at t = %2 s: finite difference %3, channel %4, tol %5")
                                    .arg(id)
                                    .arg(static_cast<double>(k) * h)
                                    .arg(fd, 0, 'g', 10)
                                    .arg(v[k], 0, 'g', 10)
                                    .arg(tol)));
        }
        qInfo("%s: largest |finite difference − speed| = %.3g m/s", id, worst);
    }
}

// §4.3 lowering rule at one instant of a lowering, by hand. p_back = 2.5 bar. Which area fills
// follows from the sign of v = r·θ̇: the boom cylinders of both presets and the material
// handler's direct arm cylinder have r > 0 (see poseTable), so lowering (θ̇ < 0) retracts them
// and oil fills the annulus; the forwarder's lever arm cylinder has r < 0, so the arm lowering
// extends it and oil fills the piston side.
void TestMechanics::lowering_data() {
    QTest::addColumn<QString>("machine");
    QTest::addColumn<double>("boom0");
    QTest::addColumn<double>("arm0");
    QTest::addColumn<QString>("task");
    QTest::addColumn<QString>("actuator");
    QTest::addColumn<double>("t");        // [s]
    QTest::addColumn<double>("speed");    // v [m/s]
    QTest::addColumn<double>("power");    // P [W]
    QTest::addColumn<double>("demand");   // [W]
    QTest::addColumn<double>("fillArea"); // [m²]

    // MH boom_lower 70→45, D 3, v 15 (arm 60): r = 1 − 25/45 = 0.4444, Ta = 1.3333 s; at
    // t = 1.5 s (cruise) θ1 = 70 − 15·(1.5 − 0.6667) = 57.5°, θ̇1 = −15°/s = −0.261799 rad/s.
    // φ = 57.5 + 60 − 180 = −62.5°. τ_A = 9.81·(37600·cos 57.5° + 14950·cos(−62.5°))
    //   = 9.81·(37600·0.5372996 + 14950·0.4617486) = 9.81·(20202.46 + 6903.14) = 265906.0 N m.
    // B = 3·u(57.5°) = (1.611899, 2.530174), B − C = (0.904799, 3.237274), l = 3.361340,
    // r = (1.611899·3.237274 − 2.530174·0.904799)/3.361340 = 2.928860/3.361340 = 0.8713370 m.
    // v = 0.8713370·(−0.261799) = −0.2281155 m/s (retracting → annulus 0.01963495 m²),
    // P = 265906.0·(−0.261799) = −69614.03 W, demand = 2.5e5·0.01963495·0.2281155 = 1119.759 W.
    QTest::newRow("MH boom lower, annulus")
        << QString(kMH) << 70.0 << 60.0
        << QString("{\"task\": \"boom_lower\", \"params\": {\"time_ini\": 0, \"duration\": 3, "
                   "\"value_ini\": 70, \"value_fin\": 45, \"velocity_max\": 15}}")
        << QString("boom") << 1.5 << -0.2281155003612233 << -69614.029341831 << 1119.7593439137167
        << 0.0196349541;
    // MH arm_lower 105→60, D 4, v 15 (boom 75): r = 1 − 45/60 = 0.25, Ta = 1 s; at t = 2 s
    // θ2 = 105 − 15·1.5 = 82.5°, φ = −22.5°, θ̇2 = −0.261799 rad/s.
    // τ_D = 9.81·14950·cos 22.5° = 146659.5·0.9238795 = 135495.7 N m.
    // Law of cosines: l² = 3.5² + 1² − 2·3.5·cos 82.5° = 13.25 − 0.913683 → l = 3.512309;
    // r = 3.5·1·sin 82.5°/l = 3.470057/3.512309 = 0.9879702 m (> 0, direct layout).
    // v = −0.2586500 m/s → annulus 0.01060288 m²; P = −35472.69 W;
    // demand = 2.5e5·0.01060288·0.2586500 = 685.6084 W.
    QTest::newRow("MH arm lower, annulus")
        << QString(kMH) << 75.0 << 105.0
        << QString("{\"task\": \"arm_lower\", \"params\": {\"time_ini\": 0, \"duration\": 4, "
                   "\"value_ini\": 105, \"value_fin\": 60, \"velocity_max\": 15}}")
        << QString("arm") << 2.0 << -0.2586500000994812 << -35472.69400551607 << 685.608418262978
        << 0.0106028752;
    // FF boom_lower 65→30, D 3, v 8 (arm 90): v·D = 24 < 35 → unreachable: r = 0.25,
    // D' = 35/(8·0.75) = 5.8333 s, Ta = 1.4583 s; at t = 3 s θ1 = 65 − 8·(3 − 0.72917)
    // = 46.8333°, φ = −43.1667°, θ̇1 = −8°/s = −0.1396263 rad/s.
    // τ_A = 9.81·(2835·cos 46.8333° + 1435·cos 43.1667°) = 9.81·(1939.49 + 1046.64)
    //   = 29293.93 N m. B = 0.5·u(46.8333°) = (0.342061, 0.364683), B − C = (0.092061, 1.864683),
    // l = 1.866955, r = (0.342061·1.864683 − 0.364683·0.092061)/1.866955 = 0.604263/1.866955
    //   = 0.3236624 m. v = −0.04519180 m/s → annulus π·(0.14² − 0.08²)/4 = 0.01036726 m²;
    // P = −4090.205 W; demand = 2.5e5·0.01036726·0.04519180 = 117.1287 W.
    QTest::newRow("FF boom lower, annulus")
        << QString(kFF) << 65.0 << 90.0
        << QString("{\"task\": \"boom_lower\", \"params\": {\"time_ini\": 0, \"duration\": 3, "
                   "\"value_ini\": 65, \"value_fin\": 30, \"velocity_max\": 8}}")
        << QString("boom") << 3.0 << -0.04519179739541619 << -4090.204563216806
        << 117.12873042746526 << 0.0103672558;
    // FF arm_lower 120→70, D 8, v 7 (boom 65): r = 1 − 50/56 = 0.107143, Ta = 0.857143 s; at
    // t = 4 s θ2 = 120 − 7·(4 − 0.428571) = 95°, φ = −20°, θ̇2 = −0.1221730 rad/s.
    // τ_D = 9.81·1435·cos 20° = 14077.35·0.9396926 = 13228.38 N m.
    // Lever layout: B' = −2·u(65°) = (−0.845237, −1.812616), C' = −0.45·u(−20°)
    //   = (−0.422862, 0.153909), C' − B' = (0.422375, 1.966525), l = 2.011373,
    // r = (−0.422862·1.966525 − 0.153909·0.422375)/2.011373 = −0.896575/2.011373 = −0.4457529 m.
    // v = −0.4457529·(−0.1221730) = +0.05445899 m/s → extending → piston π·0.11²/4
    //   = 0.009503318 m²; P = 13228.38·(−0.1221730) = −1616.152 W;
    // demand = 2.5e5·0.009503318·0.05445899 = 129.3853 W.
    QTest::newRow("FF arm lower, piston")
        << QString(kFF) << 65.0 << 120.0
        << QString("{\"task\": \"arm_lower\", \"params\": {\"time_ini\": 0, \"duration\": 8, "
                   "\"value_ini\": 120, \"value_fin\": 70, \"velocity_max\": 7}}")
        << QString("arm") << 4.0 << 0.05445899435310701 << -1616.151733923099 << 129.38528228984183
        << 0.0095033178;
}

void TestMechanics::lowering() {
    QFETCH(QString, machine);
    QFETCH(double, boom0);
    QFETCH(double, arm0);
    QFETCH(QString, task);
    QFETCH(QString, actuator);
    QFETCH(double, t);
    QFETCH(double, speed);
    QFETCH(double, power);
    QFETCH(double, demand);
    QFETCH(double, fillArea);
    const std::string pose = "{\"boom\": " + QByteArray::number(boom0).toStdString() +
                             ", \"arm\": " + QByteArray::number(arm0).toStdString() + "}";
    LPG_RUN(r, planText(preset(machine.toStdString()), pose, task.toStdString()));
    const auto k = static_cast<Eigen::Index>(std::llround(t / r.c.profile.dt));
    const std::string a = actuator.toStdString();
    // Hand values carry 7 significant digits in the comments, 16 in the table.
    LPG_NEAR("rod speed", r.col(a + "_cyl_speed_m_s")[k], speed, 1e-9, 0);
    LPG_NEAR("power", r.col(a + "_power_kW")[k], power, 1e-9, 0);
    LPG_NEAR("demand", r.col(a + "_demand_kW")[k], demand, 1e-8, 0);
    LPG_NEAR("recoverable", r.col(a + "_recoverable_kW")[k], -power, 1e-9, 0);
    LPG_NEAR("demand = p_back·A_fill·|v|", demand, 2.5e5 * fillArea * std::fabs(speed), 1e-8, 0);
    // Throughout the lowering the demand is the small back-pressure power, never P itself.
    const Eigen::ArrayXd& P = r.col(a + "_power_kW");
    const Eigen::ArrayXd& D = r.col(a + "_demand_kW");
    const Eigen::ArrayXd& V = r.col(a + "_cyl_speed_m_s");
    for (Eigen::Index i = 0; i < P.size(); ++i) {
        QVERIFY(P[i] <= 0);
        LPG_NEAR("demand during lowering", D[i], 2.5e5 * fillArea * std::fabs(V[i]), 1e-8, 0);
    }
}

// rigid_body with every rate and acceleration zero (a held pose) is the quasi-static model.
void TestMechanics::rigidBodyAtRest() {
    const std::string rigid = "\"dynamics\": \"rigid_body\"";
    for (const char* m : {kMH, kFF}) {
        LPG_RUN(q, holdPlan(m, 50, 100, 700));
        LPG_RUN(rb, holdPlan(m, 50, 100, 700, rigid));
        QCOMPARE(rb.plan.dynamics, lpg::Dynamics::RigidBody);
        for (const char* c :
             {"boom_torque_kNm", "arm_torque_kNm", "boom_cyl_force_kN", "arm_cyl_pressure_bar"})
            for (Eigen::Index k = 0; k < q.col(c).size(); ++k)
                LPG_NEAR(c, rb.col(c)[k], q.col(c)[k], 1e-14, 0);
    }
}

// Constant-speed cruise of ONE joint: the accelerations vanish, but Coriolis/centrifugal terms
// do not all vanish. With the boom turning at ω1 and the arm locked, the arm (and tip) move on
// circles about A; the d'Alembert force m·ω1²·r (outwards from A) has no moment about A (it
// passes through A for every point), so τ_A is quasi-static, but about D its moment is
// Σ m·ω1²·((r − D) × D) = k2·ω1²·L_b·sin θ2, so τ_D = τ_D,qs − k2·L_b·sin θ2·ω1².
// With the arm turning at ω2 and the boom locked, the arm's points circle D: no moment about D
// (τ_D quasi-static), and about A: τ_A = τ_A,qs + k2·L_b·sin θ2·ω2².
// (k2 = m_a·L_a/2 + m_tip·L_a, the arm's first moment about D.)
void TestMechanics::rigidBodyCruise_data() {
    QTest::addColumn<QString>("task");
    QTest::addColumn<double>("t");     // instant in the cruise [s]
    QTest::addColumn<double>("dTauA"); // rigid − quasi-static [N m]
    QTest::addColumn<double>("dTauD");
    // Boom lift 45→60, D 3, v 7.5 (arm 90, payload 2000): r = 1 − 15/22.5 = 1/3, Ta = 1 s;
    // cruise 1 … 2 s. k2 = 1600·3.25 + 3500·6.5 = 27950 kg m, ω1 = 7.5°/s = 0.1308997 rad/s:
    // ΔτD = −27950·8·sin 90°·0.1308997² = −223600·0.01713473 = −3831.326 N m.
    QTest::newRow("boom cruise")
        << QString("{\"task\": \"boom_lift\", \"params\": {\"time_ini\": 0, \"duration\": 3, "
                   "\"value_ini\": 45, \"value_fin\": 60, \"velocity_max\": 7.5, \"load\": 2000}}")
        << 1.5 << 0.0 << -3831.3255973673267;
    // Arm lift 90→120, D 4, v 10 (boom 45, payload 2000): r = 1 − 30/40 = 0.25, Ta = 1 s; at
    // t = 2 s θ2 = 90 + 10·1.5 = 105°, ω2 = 0.1745329 rad/s:
    // ΔτA = 27950·8·sin 105°·0.1745329² = 223600·0.9659258·0.03046174 = 6579.158 N m.
    QTest::newRow("arm cruise")
        << QString("{\"task\": \"arm_lift\", \"params\": {\"time_ini\": 0, \"duration\": 4, "
                   "\"value_ini\": 90, \"value_fin\": 120, \"velocity_max\": 10, \"load\": 2000}}")
        << 2.0 << 6579.157943856878 << 0.0;
}

void TestMechanics::rigidBodyCruise() {
    QFETCH(QString, task);
    QFETCH(double, t);
    QFETCH(double, dTauA);
    QFETCH(double, dTauD);
    const std::string pose = "{\"boom\": 45, \"arm\": 90}";
    const std::string m = preset(kMH);
    LPG_RUN(q, planText(m, pose, task.toStdString()));
    LPG_RUN(rb, planText(m, pose, task.toStdString(), 0.01, "\"dynamics\": \"rigid_body\""));
    const auto k = static_cast<Eigen::Index>(std::llround(t / 0.01));
    LPG_NEAR("boom accel is zero", q.col("boom_accel_deg_s2")[k], 0.0, 0, 0);
    LPG_NEAR("arm accel is zero", q.col("arm_accel_deg_s2")[k], 0.0, 0, 0);
    const double scale = std::fabs(q.col("boom_torque_kNm")[k]);
    LPG_NEAR("rigid − quasi-static tau_A",
             rb.col("boom_torque_kNm")[k] - q.col("boom_torque_kNm")[k], dTauA, 1e-6,
             1e-12 * scale);
    LPG_NEAR("rigid − quasi-static tau_D", rb.col("arm_torque_kNm")[k] - q.col("arm_torque_kNm")[k],
             dTauD, 1e-6, 1e-12 * scale);
}

// In the acceleration ramp of a boom-only lift (d'Alembert, independent of the code's M, C):
// boom lift 45→60, D 3, v 7.5, arm 90, payload 2000 (m_tip 3500). At t = 0.5 s: θ1 = 45 +
// 7.5·0.5²/2 = 45.9375°, ω1 = 3.75°/s = 0.06544985 rad/s, α1 = 7.5°/s² = 0.1308997 rad/s².
// τ_A − τ_A,qs = I_A·α1 (the centrifugal forces pass through A), with the inertia about A
//   boom  m_b·L_b²/3                                   = 3200·64/3            =  68266.67
//   arm   m_a·(L_a²/12 + |A→c_a|²), |A→c_a|² = L_b² + (L_a/2)² + 2·L_b·(L_a/2)·cos(θ2 − 180°)
//         = 64 + 10.5625 + 0 (θ2 = 90°)              = 1600·(3.520833 + 74.5625) = 124933.33
//   tip   m_tip·|AE|² = 3500·(64 + 42.25 + 0)                                     = 371875.00
//   I_A = 565075.0 kg m² → ΔτA = 565075.0·0.1308997 = 73968.14 N m.
// τ_D − τ_D,qs = α1·[m_a·(L_a²/12 + (c_a − D)·c_a) + m_tip·(E − D)·E] − k2·L_b·sin θ2·ω1²,
//   (c_a − D)·c_a = (L_a/2)² + (L_a/2)·L_b·cos(θ2 − 180°) = 10.5625, (E − D)·E = 42.25:
//   α1·(1600·(3.520833 + 10.5625) + 3500·42.25) = 0.1308997·170408.33 = 22306.40;
//   centrifugal −27950·8·0.06544985² = −957.83 → ΔτD = 21348.57 N m.
void TestMechanics::rigidBodyRamp() {
    const std::string pose = "{\"boom\": 45, \"arm\": 90}";
    const std::string task =
        "{\"task\": \"boom_lift\", \"params\": {\"time_ini\": 0, \"duration\": 3, \"value_ini\": "
        "45, \"value_fin\": 60, \"velocity_max\": 7.5, \"load\": 2000}}";
    LPG_RUN(q, planText(preset(kMH), pose, task));
    LPG_RUN(rb, planText(preset(kMH), pose, task, 0.01, "\"dynamics\": \"rigid_body\""));
    const Eigen::Index k = 50;
    LPG_NEAR("theta1", q.col("boom_angle_deg")[k], 45.9375 * kDeg, 1e-12, 0);
    LPG_NEAR("omega1", q.col("boom_rate_deg_s")[k], 3.75 * kDeg, 1e-12, 0);
    LPG_NEAR("alpha1", q.col("boom_accel_deg_s2")[k], 7.5 * kDeg, 1e-12, 0);
    LPG_NEAR("Delta tau_A = I_A·alpha1", rb.col("boom_torque_kNm")[k] - q.col("boom_torque_kNm")[k],
             73968.14453030218, 1e-9, 0);
    LPG_NEAR("Delta tau_D", rb.col("arm_torque_kNm")[k] - q.col("arm_torque_kNm")[k],
             21348.567271928197, 1e-9, 0);
    // The cylinder force follows the rigid-body torque with the same moment arm.
    LPG_NEAR("F = tau/r", rb.col("boom_cyl_force_kN")[k] / q.col("boom_cyl_force_kN")[k],
             rb.col("boom_torque_kNm")[k] / q.col("boom_torque_kNm")[k], 1e-12, 0);
}

// §4.5 traction at one instant, by hand. Drive 0→20 m, D 10 s, v 2.5 m/s, "ramp %" 0.2:
// |S| = 2.5·10·0.8 = 20 (no adjustment), Ta = 2 s, a = 1.25 m/s²; cruise 2 … 8 s.
// Material handler: m = 35000 kg (+ payload), δ 1.05, η 0.85, c_dA 6 m²; ρ = 1.2 kg/m³, so the
// drag at 2.5 m/s is ½·1.2·6·2.5² = 22.5 N and at 1.25 m/s ½·1.2·6·1.25² = 5.625 N.
void TestMechanics::drive_data() {
    QTest::addColumn<QString>("machine");
    QTest::addColumn<QString>("pose");
    QTest::addColumn<QString>("task");
    QTest::addColumn<double>("t");      // [s]
    QTest::addColumn<double>("speed");  // ẋ [m/s]
    QTest::addColumn<double>("force");  // F [N]
    QTest::addColumn<double>("power");  // P [W]
    QTest::addColumn<double>("demand"); // [W]
    QTest::addColumn<double>("recoverable");

    const QString flat = "{\"task\": \"drive\", \"params\": {\"time_ini\": 0, \"duration\": 10, "
                         "\"value_ini\": 0, \"value_fin\": 20, \"velocity_max\": 2.5, "
                         "\"ramp %\": 0.2, \"surface\": \"asphalt\"}}";
    const QString none = "{\"travel\": 0}";
    // Cruise: F = m·g·f + drag = 35000·9.81·0.015 + 22.5 = 5150.25 + 22.5 = 5172.75 N;
    // P = 5172.75·2.5 = 12931.875 W; demand = P/0.85 = 15213.971 W.
    QTest::newRow("asphalt, cruise") << QString(kMH) << none << flat << 5.0 << 2.5 << 5172.75
                                     << 12931.875 << 15213.970588235294 << 0.0;
    // Accelerating, t = 1 s: ẋ = 1.25: F = 1.05·35000·1.25 + 5150.25 + 5.625 = 51093.375 N,
    // P = 63866.719 W, demand = 75137.316 W.
    QTest::newRow("asphalt, accelerating") << QString(kMH) << none << flat << 1.0 << 1.25
                                           << 51093.375 << 63866.71875 << 75137.31617647059 << 0.0;
    // Braking, t = 9 s: ẋ = 1.25, ẍ = −1.25: F = −45937.5 + 5155.875 = −40781.625 N,
    // P = −50977.031 W → demand 0, recoverable = 50977.031·0.85 = 43330.477 W.
    QTest::newRow("asphalt, braking") << QString(kMH) << none << flat << 9.0 << 1.25 << -40781.625
                                      << -50977.03125 << 0.0 << 43330.4765625;
    // Payload 1000 kg: m = 36000: F = 36000·9.81·0.015 + 22.5 = 5319.9 N, P = 13299.75 W,
    // demand = 15646.765 W.
    QTest::newRow("asphalt, payload 1000")
        << QString(kMH) << none
        << QString("{\"task\": \"drive\", \"params\": {\"time_ini\": 0, \"duration\": 10, "
                   "\"value_ini\": 0, \"value_fin\": 20, \"velocity_max\": 2.5, \"ramp %\": 0.2, "
                   "\"surface\": \"asphalt\", \"load\": 1000}}")
        << 5.0 << 2.5 << 5319.9 << 13299.75 << 15646.764705882353 << 0.0;
    // 10 % up on gravel: γ = atan 0.1, sin γ = 0.0995037, cos γ = 0.9950372;
    // F = 343350·(0.0995037 + 0.04·0.9950372) + 22.5 = 343350·0.1393052 + 22.5 = 47852.943 N,
    // P = 119632.36 W, demand = 140743.95 W.
    QTest::newRow("gravel, 10 % grade")
        << QString(kMH) << none
        << QString("{\"task\": \"drive\", \"params\": {\"time_ini\": 0, \"duration\": 10, "
                   "\"value_ini\": 0, \"value_fin\": 20, \"velocity_max\": 2.5, \"ramp %\": 0.2, "
                   "\"surface\": \"gravel\", \"grade_percent\": 10}}")
        << 5.0 << 2.5 << 47852.94269620397 << 119632.35674050993 << 140743.94910648227 << 0.0;
    // Reversing on the flat (20 → 0 m): ẋ = −2.5, sgn = −1: F = −5172.75 N, P = +12931.875 W.
    QTest::newRow("asphalt, reversing")
        << QString(kMH) << QString("{\"travel\": 20}")
        << QString("{\"task\": \"drive\", \"params\": {\"time_ini\": 0, \"duration\": 10, "
                   "\"value_ini\": 20, \"value_fin\": 0, \"velocity_max\": 2.5, \"ramp %\": 0.2, "
                   "\"surface\": \"asphalt\"}}")
        << 5.0 << -2.5 << -5172.75 << 12931.875 << 15213.970588235294 << 0.0;
    // Reversing down a +10 % grade (moving towards −x goes downhill) on asphalt:
    // F = m·g·sin γ − (m·g·f·cos γ + drag) = 343350·(0.0995037 − 0.015·0.9950372) − 22.5
    //   = 29017.412 N; P = 29017.412·(−2.5) = −72543.529 W → recoverable = 61662.000 W.
    QTest::newRow("asphalt, reversing downhill")
        << QString(kMH) << QString("{\"travel\": 20}")
        << QString("{\"task\": \"drive\", \"params\": {\"time_ini\": 0, \"duration\": 10, "
                   "\"value_ini\": 20, \"value_fin\": 0, \"velocity_max\": 2.5, \"ramp %\": 0.2, "
                   "\"surface\": \"asphalt\", \"grade_percent\": 10}}")
        << 5.0 << -2.5 << 29017.41163698099 << -72543.52909245247 << 0.0 << 61661.999728584604;
    // rolling_resistance 0.1 overrides the surface: F = 35000·9.81·0.1 + 22.5 = 34357.5 N,
    // P = 85893.75 W, demand = 101051.47 W.
    QTest::newRow("rolling_resistance overrides surface")
        << QString(kMH) << none
        << QString("{\"task\": \"drive\", \"params\": {\"time_ini\": 0, \"duration\": 10, "
                   "\"value_ini\": 0, \"value_fin\": 20, \"velocity_max\": 2.5, \"ramp %\": 0.2, "
                   "\"surface\": \"asphalt\", \"rolling_resistance\": 0.1}}")
        << 5.0 << 2.5 << 34357.5 << 85893.75 << 101051.4705882353 << 0.0;
    // Forwarder, no surface: the machine's f = 0.15, m = 14000, c_dA 5 (drag 18.75 N):
    // F = 14000·9.81·0.15 + 18.75 = 20619.75 N, P = 51549.375 W, demand = 60646.324 W.
    QTest::newRow("forwarder, machine default f")
        << QString(kFF) << none
        << QString("{\"task\": \"drive\", \"params\": {\"time_ini\": 0, \"duration\": 10, "
                   "\"value_ini\": 0, \"value_fin\": 20, \"velocity_max\": 2.5, \"ramp %\": 0.2}}")
        << 5.0 << 2.5 << 20619.75 << 51549.375 << 60646.32352941177 << 0.0;
}

void TestMechanics::drive() {
    QFETCH(QString, machine);
    QFETCH(QString, pose);
    QFETCH(QString, task);
    QFETCH(double, t);
    QFETCH(double, speed);
    QFETCH(double, force);
    QFETCH(double, power);
    QFETCH(double, demand);
    QFETCH(double, recoverable);
    LPG_RUN(r, planText(preset(machine.toStdString()), pose.toStdString(), task.toStdString()));
    const auto k = static_cast<Eigen::Index>(std::llround(t / 0.01));
    LPG_NEAR("travel speed", r.col("travel_speed_m_s")[k], speed, 1e-12, 0);
    LPG_NEAR("traction force", r.col("drive_force_kN")[k], force, 1e-12, 0);
    LPG_NEAR("drive power", r.col("drive_power_kW")[k], power, 1e-12, 0);
    LPG_NEAR("drive demand", r.col("drive_demand_kW")[k], demand, 1e-12, 0);
    LPG_NEAR("drive recoverable", r.col("drive_recoverable_kW")[k], recoverable, 1e-12, 0);
    // The whole task: P = F·ẋ, demand = P/η or 0, recoverable = −P·η or 0.
    const Eigen::ArrayXd& F = r.col("drive_force_kN");
    const Eigen::ArrayXd& v = r.col("travel_speed_m_s");
    const Eigen::ArrayXd& P = r.col("drive_power_kW");
    const Eigen::ArrayXd& D = r.col("drive_demand_kW");
    const Eigen::ArrayXd& R = r.col("drive_recoverable_kW");
    for (Eigen::Index i = 0; i < P.size(); ++i) {
        LPG_NEAR("P = F·v", P[i], F[i] * v[i], 1e-14, 1e-9);
        LPG_NEAR("drive demand", D[i], P[i] > 0 ? P[i] / 0.85 : 0.0, 1e-14, 1e-9);
        LPG_NEAR("drive recoverable", R[i], P[i] < 0 ? -P[i] * 0.85 : 0.0, 1e-14, 1e-9);
    }
}

// Outside drive tasks the traction force is 0 (§4.5), also while the boom moves.
void TestMechanics::driveOnlyInDriveTasks() {
    const std::string tasks =
        "{\"task\": \"drive\", \"params\": {\"time_ini\": 0, \"duration\": 10, \"value_ini\": 0, "
        "\"value_fin\": 20, \"velocity_max\": 2.5, \"ramp %\": 0.2, \"grade_percent\": 20}},"
        "{\"task\": \"wait\", \"params\": {\"duration\": 2}},"
        "{\"task\": \"boom_lift\", \"params\": {\"duration\": 3, \"value_ini\": 45, \"value_fin\": "
        "60, \"velocity_max\": 7.5}}";
    LPG_RUN(r, planText(preset(kMH), "{\"boom\": 45, \"arm\": 90}", tasks));
    const Eigen::ArrayXd& F = r.col("drive_force_kN");
    const Eigen::ArrayXd& time = r.col("time_s");
    QVERIFY(F[500] > 0); // inside the drive: uphill, F > m·g·sin γ > 0
    int outside = 0;
    for (Eigen::Index k = 0; k < F.size(); ++k) {
        if (time[k] > 10 + 1e-9) {
            ++outside;
            LPG_NEAR("drive force outside drive tasks", F[k], 0.0, 0, 0);
            LPG_NEAR("drive demand outside drive tasks", r.col("drive_demand_kW")[k], 0.0, 0, 0);
        }
    }
    QCOMPARE(outside, 500); // 10.01 … 15.00 s
}

// §4.4 inertia about the slew axis, by hand, at held poses.
void TestMechanics::swingInertia_data() {
    QTest::addColumn<QString>("machine");
    QTest::addColumn<double>("boom");
    QTest::addColumn<double>("arm");
    QTest::addColumn<double>("payload");
    QTest::addColumn<double>("inertia"); // [kg m²]
    // Material handler boxes: upper frame 8500·((4.5² + 2.9²)/12 + 0.5²) = 8500·2.638333
    //   = 22425.83; counterweight 6500·((0.8² + 2.9²)/12 + 3²) = 6500·9.754167 = 63402.08;
    //   Σ = 85827.92 kg m². r_A = 0.8.
    // (45°, 90°): φ = −45°, cos θ1 = cos φ = 0.7071068.
    //   boom 3200·(0.8² + 0.8·8·0.7071068 + 8²·0.5/3) = 3200·15.832150 = 50662.88
    //   x_a = 0.8 + 5.656854 + 3.25·0.7071068 = 8.754951; arm 1600·(42.25·0.5/12 + 8.754951²)
    //     = 1600·(1.760417 + 76.649171) = 125455.34
    //   x_E = 0.8 + 5.656854 + 6.5·0.7071068 = 11.053048; tip m_tip·122.169877
    //     = 183254.82 (m_tip 1500) | 427594.57 (3500)
    //   I = 445200.95 | 689540.71 kg m².
    QTest::newRow("MH 45/90 empty") << QString(kMH) << 45.0 << 90.0 << 0.0 << 445200.95482883166;
    QTest::newRow("MH 45/90 load 2000")
        << QString(kMH) << 45.0 << 90.0 << 2000.0 << 689540.7094758875;
    // (70°, 60°): φ = −50°, cos θ1 = 0.3420201, cos φ = 0.6427876.
    //   boom 3200·(0.64 + 6.4·0.3420201 + 64·0.1169778/3) = 3200·5.324455 = 17038.26
    //   x_a = 0.8 + 2.736161 + 2.089060 = 5.625221; arm 1600·(42.25·0.4131759/12 + 31.643110)
    //     = 52956.53
    //   x_E = 0.8 + 2.736161 + 4.178119 = 7.714281; tip 3500·59.510 = 208285.44
    //   I = 85827.92 + 17038.26 + 52956.53 + 208285.44 = 364108.14 kg m².
    QTest::newRow("MH 70/60 load 2000")
        << QString(kMH) << 70.0 << 60.0 << 2000.0 << 364108.14435774623;
    // Forwarder (no boxes, r_A = 0), (65°, 120°): φ = 5°, cos θ1 = 0.4226183, cos φ = 0.9961947.
    //   boom 500·3.5²·0.4226183²/3 = 364.654
    //   x_a = 1.479164 + 1.743341 = 3.222505; arm 300·(12.25·0.9924039/12 + 10.384536) = 3419.285
    //   x_E = 1.479164 + 3.486681 = 4.965845; tip 260·24.659620 = 6411.501
    //   I = 10195.440 kg m².
    QTest::newRow("FF 65/120 empty") << QString(kFF) << 65.0 << 120.0 << 0.0 << 10195.44007913192;
    // (30°, 90°), payload 400: φ = −60°: boom 500·12.25·0.75/3 = 1531.25;
    //   x_a = 3.031089 + 0.875 = 3.906089, arm 300·(12.25·0.25/12 + 15.257532) = 4653.822;
    //   x_E = 3.031089 + 1.75 = 4.781089, tip 660·22.858811 = 15086.815; I = 21271.887 kg m².
    QTest::newRow("FF 30/90 load 400")
        << QString(kFF) << 30.0 << 90.0 << 400.0 << 21271.887069051103;
}

void TestMechanics::swingInertia() {
    QFETCH(QString, machine);
    QFETCH(double, boom);
    QFETCH(double, arm);
    QFETCH(double, payload);
    QFETCH(double, inertia);
    LPG_RUN(r, holdPlan(machine.toStdString(), boom, arm, payload));
    for (Eigen::Index k = 0; k < r.col("swing_inertia_kgm2").size(); ++k) {
        LPG_NEAR("swing inertia", r.col("swing_inertia_kgm2")[k], inertia, 1e-12, 0);
        LPG_NEAR("swing torque at rest", r.col("swing_torque_kNm")[k], 0.0, 0, 0);
        LPG_NEAR("friction at rest", r.col("swing_friction_kNm")[k], 0.0, 0, 0);
    }
}

// Rotate 0→40°, D 5, v 10°/s, "ramp %" 0.2 at a held pose: |S| = 10·5·0.8 = 40 (no
// adjustment), Ta = 1 s, ψ̈ = ±10°/s² = ±0.1745329 rad/s² (a_max 15 is not reached); İ = 0.
// M = I·ψ̈ + M_f·sign(ψ̇), M_f = μ/2·(4.4·M_k + F_a·D_L), μ = 0.006, D_L = 1.25 m,
// M_k = g·|Σ m·x|, F_a = g·Σ m.
// (45°, 90°): x of the masses from the axis: frame −0.5, counterweight −3.0, boom
//   0.8 + 4·0.7071068 = 3.628427, arm 8.754951, tip 11.053048.
//   empty: Σ m·x = −4250 − 19500 + 11610.97 + 14007.92 + 16579.57 = 18448.46 kg m,
//     M_k = 180979.41 N m; F_a = 9.81·21300 = 208953 N;
//     M_f = 0.003·(4.4·180979.41 + 208953·1.25) = 0.003·1057500.64 = 3172.502 N m.
//   payload 2000: Σ m·x = 18448.46 + 2000·11.053048 = 40554.56, M_k = 397840.21 N m,
//     F_a = 9.81·23300 = 228573 N; M_f = 0.003·(1750497.0 + 285716.25) = 6108.640 N m.
//   I·ψ̈ = 445200.95·0.1745329 = 77702.22 N m (empty), 689540.71·0.1745329 = 120347.56 N m.
void TestMechanics::swingFriction_data() {
    QTest::addColumn<double>("payload");
    QTest::addColumn<double>("mu");
    QTest::addColumn<double>("friction"); // M_f [N m]
    QTest::addColumn<double>("inertia");  // [kg m²]
    QTest::newRow("mu 0, empty") << 0.0 << 0.0 << 0.0 << 445200.95482883166;
    QTest::newRow("mu 0, load 2000") << 2000.0 << 0.0 << 0.0 << 689540.7094758875;
    QTest::newRow("preset mu, empty") << 0.0 << 0.006 << 3172.5019073094136 << 445200.95482883166;
    QTest::newRow("preset mu, load 2000")
        << 2000.0 << 0.006 << 6108.639575282258 << 689540.7094758875;
}

void TestMechanics::swingFriction() {
    QFETCH(double, payload);
    QFETCH(double, mu);
    QFETCH(double, friction);
    QFETCH(double, inertia);
    const std::string machine =
        preset(kMH, "{\"mu\": " + QByteArray::number(mu).toStdString() + "}");
    const std::string load = QByteArray::number(payload).toStdString();
    const std::string tasks =
        "{\"task\": \"rotate\", \"params\": {\"time_ini\": 0, \"duration\": 5, \"value_ini\": 0, "
        "\"value_fin\": 40, \"velocity_max\": 10, \"ramp %\": 0.2, \"load\": " +
        load +
        "}},"
        "{\"task\": \"wait\", \"params\": {\"duration\": 1}},"
        "{\"task\": \"rotate\", \"params\": {\"duration\": 5, \"value_ini\": 40, \"value_fin\": 0, "
        "\"velocity_max\": 10, \"ramp %\": 0.2}}";
    LPG_RUN(r, planText(machine, "{\"boom\": 45, \"arm\": 90, \"swing\": 0}", tasks));
    QCOMPARE(r.c.schedule.tasks[0].duration_s, 5.0);
    const Eigen::ArrayXd& M = r.col("swing_torque_kNm");
    const Eigen::ArrayXd& Mf = r.col("swing_friction_kNm");
    const Eigen::ArrayXd& I = r.col("swing_inertia_kgm2");
    const double Ia = inertia * 10 * kDeg; // I·ψ̈
    // At t = 0 the rotate has started (ψ̈ = +α) but ψ̇ = 0: no friction yet.
    LPG_NEAR("torque at t = 0", M[0], Ia, 1e-12, 0);
    LPG_NEAR("friction at t = 0", Mf[0], 0.0, 0, 0);
    LPG_NEAR("accelerating", M[50], Ia + friction, 1e-12, 0);
    LPG_NEAR("cruise torque = M_f", M[250], friction, 1e-12, 1e-9);
    LPG_NEAR("cruise friction", Mf[250], friction, 1e-12, 0);
    LPG_NEAR("braking", M[450], -Ia + friction, 1e-12, 0);
    LPG_NEAR("waiting", M[550], 0.0, 0, 0);
    LPG_NEAR("rotating back: friction opposes", Mf[850], -friction, 1e-12, 0);
    LPG_NEAR("rotating back, cruise", M[850], -friction, 1e-12, 1e-9);
    LPG_NEAR("inertia", I[250], inertia, 1e-12, 0);
    if (mu == 0) {
        // The largest torque is the accelerating one, I·ψ̈_max.
        LPG_NEAR("peak |M| = I·alpha", maxAbs(M), Ia, 1e-12, 0);
        QVERIFY(r.c.summary.findActuator("swing"));
        const auto& peak = r.c.summary.findActuator("swing")->peak_torque;
        QVERIFY(peak);
        LPG_NEAR("summary peak swing torque", peak->value, Ia, 1e-12, 0);
    }
}

// İ in a combined motion: boom lift 45→60 (D 3, v 7.5), arm lower 90→70 (D 4, v 7) and rotate
// 0→40 (D 5, v 10, ramp 0.2) all starting at t = 0 (preset μ). Where ψ̇ ≠ 0,
// (M − I·ψ̈ − friction)/ψ̇ is the İ the code used; it must equal the central difference of the
// inertia channel. Samples whose difference window contains a jump of the boom or arm
// acceleration are skipped (there the difference is off by up to |∂I/∂θ|·Δθ̈·h/4). Elsewhere
// the error is h²/6·|d³I/dt³| with |d³I/dt³| ≲ 3·|∂²I/∂θ²|·θ̇·θ̈ ≈ 3·1e6·0.13·0.13 ≈ 5e4
// kg m²/s³, i.e. ≲ 0.01 kg m²/s at h = 1 ms, against |İ| of order 1e4 kg m²/s.
void TestMechanics::swingInertiaRate() {
    const std::string tasks =
        "{\"task\": \"boom_lift\", \"params\": {\"time_ini\": 0, \"duration\": 3, \"value_ini\": "
        "45, \"value_fin\": 60, \"velocity_max\": 7.5}},"
        "{\"task\": \"arm_lower\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 4, "
        "\"value_ini\": 90, \"value_fin\": 70, \"velocity_max\": 7}},"
        "{\"task\": \"rotate\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 5, "
        "\"value_ini\": 0, \"value_fin\": 40, \"velocity_max\": 10, \"ramp %\": 0.2}}";
    const double h = 1e-3;
    LPG_RUN(r, planText(preset(kMH), "{\"boom\": 45, \"arm\": 90, \"swing\": 0}", tasks, h));
    const Eigen::ArrayXd& I = r.col("swing_inertia_kgm2");
    const Eigen::ArrayXd& M = r.col("swing_torque_kNm");
    const Eigen::ArrayXd& Mf = r.col("swing_friction_kNm");
    const Eigen::ArrayXd& w = r.col("swing_rate_deg_s");
    const Eigen::ArrayXd& a = r.col("swing_accel_deg_s2");
    const Eigen::ArrayXd& a1 = r.col("boom_accel_deg_s2");
    const Eigen::ArrayXd& a2 = r.col("arm_accel_deg_s2");
    double largest = 0;
    int checked = 0;
    for (Eigen::Index k = 1; k + 1 < I.size(); ++k) {
        if (std::fabs(w[k]) < 1 * kDeg)
            continue;
        if (a1[k - 1] != a1[k + 1] || a2[k - 1] != a2[k + 1])
            continue;
        const double fromTorque = (M[k] - I[k] * a[k] - Mf[k]) / w[k];
        const double fd = (I[k + 1] - I[k - 1]) / (2 * h);
        largest = std::max(largest, std::fabs(fd));
        LPG_NEAR("dI/dt", fromTorque, fd, 0, 0.05);
        ++checked;
    }
    QVERIFY(checked > 3000);
    QVERIFY2(largest > 1e3, "İ is not exercised"); // [kg m²/s]
}

QTEST_GUILESS_MAIN(TestMechanics)
#include "test_mechanics.moc"
