// Excavator mechanics (machines.md §1): quasi-static joint torques with the soil-cutting force
// at the cutting edge (S2, S6), the pin-mounted boom and arm cylinders and the constant-arm
// bucket cylinder (S3), the swing of model.md §4.4 with the upper structure as one block, the
// travel drive (S5), the payload that grows while digging and is dumped with the bucket (so the
// evaluator runs sequentially), the actuator ports and the pose drawing.

#include "machines/excavator.h"

#include "core/messages.h"
#include "core/text.h"
#include "machines/parts/bucket.h"
#include "machines/parts/channels.h"
#include "machines/parts/drawing.h"
#include "machines/parts/events.h"
#include "machines/parts/geometry.h"
#include "machines/parts/payload.h"
#include "machines/parts/taskparams.h"
#include "plan/plan.h"

#include <algorithm>
#include <cmath>

namespace lpg {

using P = ExcavatorParams;
using namespace parts;

// --- mechanics -----------------------------------------------------------------------------

namespace {

enum Channel : std::size_t {
    BoomFirst = 0,
    ArmFirst = 8,
    BucketFirst = 16,
    SwingInertia = 24,
    SwingTorque,
    SwingFriction,
    SwingPower,
    SwingDemand,
    SwingRecoverable,
    DriveFirst,
    CuttingForce = DriveFirst + 4,
    CuttingPower,
    TipX,
    TipY,
    ChannelCount
};

struct TaskSetting {
    enum Kind { Other, Dig, Dump, Drive } kind = Other;
    double k_c = 0;        //!< dig: [Pa]
    double h = 0;          //!< dig: cut depth [m]
    double surface_y = 0;  //!< dig: [m]
    double q0 = 0, q1 = 0; //!< dump: bucket angle at start and end [rad]
    DriveSettings drive;
};

class ExcavatorEvaluator final : public MachineEvaluator {
public:
    ExcavatorEvaluator(const ExcavatorParams& p, const Plan& plan);
    void evaluate(const SampleBlock& b) const override;
    bool sequential() const override { return true; }

private:
    ExcavatorParams p_;
    CylinderAreas boomA_, armA_, bucketA_;
    JointCylinder boomC_, armC_;
    ConstantArmCylinder bucketC_;
    double p_back_ = 0;
    double m_max_ = 0;
    std::vector<TaskSetting> tasks_;
    bool rigidRequested_ = false; //!< the plan asked for rigid-body dynamics (not available)
    // State carried from sample to sample (sequential evaluation).
    mutable PayloadState payload_;
    mutable TaskRun dump_;
    mutable double lastRate_ = 0; //!< payload growth rate at the previous sample [kg/s]
};

ExcavatorEvaluator::ExcavatorEvaluator(const ExcavatorParams& p, const Plan& plan)
    : p_(p)
    , boomA_(p.boom_cylinder)
    , armA_(p.arm_cylinder)
    , bucketA_(p.bucket_cylinder)
    , boomC_(p.boom_cylinder)
    , armC_(p.arm_cylinder)
    , bucketC_(p.bucket_cylinder) {
    p_back_ = p.hydraulics.p_back();
    m_max_ = p.maxPayload();
    rigidRequested_ = plan.dynamics == Dynamics::RigidBody;
    tasks_ = resolveTasks<TaskSetting>(plan, [&](const Task& t, const TaskKind& k, TaskSetting& s) {
        if (k.name == "dig") {
            s.kind = TaskSetting::Dig;
            double kc = p.k_c.class4_kPa;
            if (const std::optional<double> c = taskNumber(t, "soil_class"))
                kc = *c == 3 ? p.k_c.class3_kPa : (*c == 5 ? p.k_c.class5_kPa : p.k_c.class4_kPa);
            if (const std::optional<double> c = taskNumber(t, "k_c"))
                kc = *c;
            s.k_c = kc * 1e3;
            const std::optional<double> h = taskNumber(t, "cut_depth");
            s.h = h ? *h : 0.17;
            const std::optional<double> y = taskNumber(t, "surface_y");
            s.surface_y = y ? *y : -p.pin_height;
        } else if (k.name == "bucket_dump") {
            s.kind = TaskSetting::Dump;
            s.q0 = t.value_ini.value_or(0) * kDeg;
            s.q1 = t.value_fin.value_or(0) * kDeg;
        } else if (k.name == "drive") {
            s.kind = TaskSetting::Drive;
            const Surface undercarriage[] = {{"crawler", p.f_crawler}, {"wheeled", p.f_wheeled}};
            s.drive = resolveDrive(
                t, p.undercarriage == ExcavatorUndercarriage::Crawler ? p.f_crawler : p.f_wheeled,
                "undercarriage", undercarriage);
        }
    });
}

void ExcavatorEvaluator::evaluate(const SampleBlock& b) const {
    using D = Excavator::Dof;
    if (b.first == 0) {
        if (rigidRequested_)
            reportQuasiStaticOnly(b, "excavator");
        payload_ = PayloadState{};
        dump_ = TaskRun{};
        lastRate_ = 0;
    }
    const ExcavatorParams& p = p_;
    const double Lb = p.L_boom, La = p.L_arm, Lk = p.L_bucket;
    const double mb = p.m_boom, ma = p.m_arm, mk = p.m_bucket;
    const double rA = p.r_A;
    const double bw = p.bucket.width;
    double* const* out = b.out.data();
    VanishedArm boomArm{"boom"}, armArm{"arm"};
    const auto taskAt = [&](int dof, std::size_t i) { return governingTask(b, dof, i); };
    for (std::size_t i = 0; i < b.size; ++i) {
        // Kinematics (machines.md §1): absolute angles, points, tool-tip velocity.
        const double th1 = b.q[D::Boom][i], th2 = b.q[D::Arm][i], th3 = b.q[D::Bucket][i];
        const double w1 = b.qd[D::Boom][i], w2 = b.qd[D::Arm][i], w3 = b.qd[D::Bucket][i];
        const double phi = th1 + th2 - std::numbers::pi;
        const double psi = phi + th3 - std::numbers::pi;
        const double phid = w1 + w2;
        const double psid = phid + w3;
        const Vec2 Dp = Lb * u(th1);
        const Vec2 Ep = Dp + La * u(phi);
        const Vec2 Tp = Ep + Lk * u(psi);
        const Vec2 vT = Lb * w1 * n(th1) + La * phid * n(phi) + Lk * psid * n(psi);
        const double speed = std::hypot(vT.x, vT.y);

        // Soil cutting (S6) while a dig task governs the arm and the edge is below the surface.
        const int armTask = taskAt(D::Arm, i);
        const TaskSetting* dig =
            armTask >= 0 && tasks_[static_cast<std::size_t>(armTask)].kind == TaskSetting::Dig
                ? &tasks_[static_cast<std::size_t>(armTask)]
                : nullptr;
        const bool cutting = dig && Tp.y < dig->surface_y;
        const double Ft = cutting && speed > 0 ? dig->k_c * bw * dig->h : 0.0;
        const Vec2 F = resistance(Ft, vT, speed);

        // Payload: the plan's loads, growth while cutting (trapezoid in time, capped at m_max),
        // the dump's linear ramp to zero with the bucket's progress.
        payload_.follow(b.payload[i]);
        const double rate = cutting ? p.bucket.rho_bank * bw * dig->h * speed : 0.0;
        if ((rate > 0 || lastRate_ > 0) && payload_.mass < m_max_ && (b.first + i) > 0)
            payload_.mass = std::min(m_max_, payload_.mass + 0.5 * b.dt * (rate + lastRate_));
        lastRate_ = rate;
        const int bucketTask = taskAt(D::Bucket, i);
        if (bucketTask >= 0 &&
            tasks_[static_cast<std::size_t>(bucketTask)].kind == TaskSetting::Dump) {
            const TaskSetting& s = tasks_[static_cast<std::size_t>(bucketTask)];
            dump_.dump(bucketTask, progressOf(th3, s.q0, s.q1), payload_.mass);
        } else {
            dump_.end(payload_.mass);
        }
        const double mp = payload_.mass;
        b.payload[i] = mp;
        const double mkt = mk + mp;

        // Joint torques (S2): gravity of the distal masses minus the moment of the soil force.
        const double c1 = std::cos(th1), cp = std::cos(phi), cs = std::cos(psi);
        const double tauA = kG * ((mb * Lb / 2 + (ma + mkt) * Lb) * c1 +
                                  (ma * La / 2 + mkt * La) * cp + mkt * (Lk / 2) * cs) -
                            forceMoment(Tp, {0, 0}, F);
        const double tauD =
            kG * ((ma * La / 2 + mkt * La) * cp + mkt * (Lk / 2) * cs) - forceMoment(Tp, Dp, F);
        const double tauE = kG * mkt * (Lk / 2) * cs - forceMoment(Tp, Ep, F);

        // Cylinders (S3).
        double lb = 0, rb = 0, la = 0, ra = 0;
        boomC_.evaluate(th1, lb, rb);
        armC_.evaluate(th2, la, ra);
        boomArm.check(i, rb);
        armArm.check(i, ra);
        writeCylinder(out, BoomFirst, i,
                      cylinderSample(tauA, rb, w1, lb, boomA_, p_back_, kMinArm));
        writeCylinder(out, ArmFirst, i, cylinderSample(tauD, ra, w2, la, armA_, p_back_, kMinArm));
        writeCylinder(out, BucketFirst, i,
                      cylinderSample(tauE, bucketC_.rho, w3, bucketC_.length(th3), bucketA_,
                                     p_back_, kMinArm));

        // Swing (model.md §4.4): the upper structure as one block, links m·(r² + (L·cos α)²/12),
        // bucket + soil a point mass at (E + T)/2; positions from the slew axis (+ r_A).
        {
            const double s1 = std::sin(th1), sp = std::sin(phi), ss = std::sin(psi);
            const double xb = rA + Lb / 2 * c1;
            const double xa = rA + Dp.x + La / 2 * cp;
            const double xk = rA + (Ep.x + Tp.x) / 2;
            const double I = p.upper_structure.I + mb * (xb * xb + Lb * Lb * c1 * c1 / 12) +
                             ma * (xa * xa + La * La * cp * cp / 12) + mkt * xk * xk;
            const double xbd = -Lb / 2 * s1 * w1;
            const double xEd = -Lb * s1 * w1 - La * sp * phid;
            const double xad = -Lb * s1 * w1 - La / 2 * sp * phid;
            const double xkd = xEd - Lk / 2 * ss * psid;
            const double Id = mb * (2 * xb * xbd - Lb * Lb / 6 * c1 * s1 * w1) +
                              ma * (2 * xa * xad - La * La / 6 * cp * sp * phid) +
                              mkt * 2 * xk * xkd;
            const double Mk = kG * std::fabs(p.upper_structure.mass * p.upper_structure.x +
                                             mb * xb + ma * xa + mkt * xk);
            const double Fa = kG * (p.upper_structure.mass + mb + ma + mkt);
            const double Mf = slewingRingFriction(p.slewing.mu, p.slewing.D_L, Mk, Fa);
            writeSwing(out, SwingInertia, i,
                       swingSample(I, Id, b.qdd[D::Swing][i], b.qd[D::Swing][i], Mf,
                                   p_back_ * p.swing_motor.D));
        }

        // Travel (S5): force only while a drive task governs x.
        const int driveTask = taskAt(D::Travel, i);
        double Fd = 0;
        const double v = b.qd[D::Travel][i];
        if (driveTask >= 0)
            Fd = driveForce(tasks_[static_cast<std::size_t>(driveTask)].drive, p.drive,
                            p.operating_mass + mp, v, b.qdd[D::Travel][i]);
        writeDrive(out, DriveFirst, i, Fd, v, p.drive.eta_drive);

        writeCuttingEdge(out, CuttingForce, i, Ft, speed, Tp);
    }
    boomArm.report(b);
    armArm.report(b);
}

} // namespace

std::vector<ChannelSpec> Excavator::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    const double pmax = params.hydraulics.p_max();
    appendCylinderChannels(c, "boom", "Boom", pmax, params.boom_cylinder.l_min,
                           params.boom_cylinder.l_max, "boom_cylinder");
    appendCylinderChannels(c, "arm", "Arm", pmax, params.arm_cylinder.l_min,
                           params.arm_cylinder.l_max, "arm_cylinder");
    appendCylinderChannels(c, "bucket", "Bucket", pmax, params.bucket_cylinder.l_min,
                           params.bucket_cylinder.l_max, "bucket_cylinder");
    appendSwingChannels(c, params.swing_motor.torque_max_kNm * 1e3, "swing_motor.torque_max_kNm");
    appendDriveChannels(c);
    appendCuttingEdgeChannels(c, "Soil cutting force", "Soil cutting power");
    return c;
}

std::vector<ActuatorPort> Excavator::actuatorPorts() const {
    const auto d = dofs();
    return {
        cylinderPort("boom", "Boom", d[Boom].id, params.boom_cylinder, params.hydraulics.p_back()),
        cylinderPort("arm", "Arm", d[Arm].id, params.arm_cylinder, params.hydraulics.p_back()),
        cylinderPort("bucket", "Bucket", d[Bucket].id, params.bucket_cylinder,
                     params.hydraulics.p_back()),
        swingPort(d[Swing], params.swing_motor.D, params.hydraulics.p_back()),
        drivePort(d[Travel])};
}

std::unique_ptr<MachineEvaluator> Excavator::prepare(const Plan& plan) const {
    return std::make_unique<ExcavatorEvaluator>(params, plan);
}

// --- drawing -------------------------------------------------------------------------------

PoseDrawing Excavator::poseDrawing(std::span<const double> q, double payload_kg) const {
    // The geometry of the mechanics (machines.md §1), origin at the boom foot pin A; the parts
    // the parameters do not describe (tracks, cab, linkage) are drawn in proportion to L_boom.
    const ExcavatorParams& p = params;
    const auto at = [&](int dof, double fallback) { return stateOf(q, dof, fallback); };
    const double th1 = at(Boom, 0.0);
    const double th2 = at(Arm, std::numbers::pi / 2);
    const double th3 = at(Bucket, std::numbers::pi);
    const double psiS = at(Swing, 0.0);
    const double phi = th1 + th2 - std::numbers::pi;
    const double psi = phi + th3 - std::numbers::pi;
    const Vec2 A{0, 0};
    const Vec2 D = p.L_boom * u(th1);
    const Vec2 E = D + p.L_arm * u(phi);
    const Vec2 T = E + p.L_bucket * u(psi);
    // Cylinder pins at the included angle γ = γ₀ + s·q (S3): on the boom at b·u(θ1), on the
    // upper structure at a·u(θ1 − γ).
    const double gb = p.boom_cylinder.gamma0_deg * kDeg + p.boom_cylinder.s * th1;
    const Vec2 Bb = p.boom_cylinder.b * u(th1);
    const Vec2 Cb = p.boom_cylinder.a * u(th1 - gb);
    // Arm cylinder: the boom pin slightly above the boom line (8°), the arm-lever pin at the
    // included angle γ = γ₀ + s·θ2 from it.
    const double ga = p.arm_cylinder.gamma0_deg * kDeg + p.arm_cylinder.s * th2;
    const double boomPinDir = th1 + std::numbers::pi - 8 * kDeg;
    const Vec2 Ba = D + p.arm_cylinder.a * u(boomPinDir);
    const Vec2 Ca = D + p.arm_cylinder.b * u(boomPinDir - ga);
    // Bucket cylinder (stands in for the linkage): from the arm near D to a lever on the bucket.
    const double lever = std::max(0.15, std::fabs(p.bucket_cylinder.rho));
    const Vec2 Bk = D + 0.3 * p.L_arm * u(phi) + 0.35 * lever * n(phi);
    const Vec2 Ck = E + lever * n(psi) - 0.3 * lever * u(psi);

    const double scale = std::max(1.0, p.L_boom);
    const double ground = -p.pin_height;
    const double axisX = -p.r_A;
    const double trackH = 0.16 * scale;
    const double trackL = 0.75 * scale;

    PoseDrawing d;
    d.tip = {T.x, T.y};
    d.has_top = true;
    const Shapes add{d.side};
    add(ShapeKind::Ground, "", {{axisX - 0.9 * scale, ground}, {axisX + 2.0 * scale, ground}});
    // Undercarriage: tracks with rollers, or a chassis on wheels.
    const bool wheeled = p.undercarriage == ExcavatorUndercarriage::Wheeled;
    if (wheeled) {
        const double r = 0.09 * scale;
        add(ShapeKind::Body, "drive",
            {{axisX - 0.3 * scale, ground + r},
             {axisX + 0.3 * scale, ground + r},
             {axisX + 0.3 * scale, ground + trackH + 0.05 * scale},
             {axisX - 0.3 * scale, ground + trackH + 0.05 * scale}});
        for (double wx : {-0.22, 0.22})
            add(ShapeKind::Wheel, "drive", {{axisX + wx * scale, ground + r}}, r);
    } else {
        add(ShapeKind::Body, "drive",
            {{axisX - trackL / 2, ground},
             {axisX + trackL / 2, ground},
             {axisX + trackL / 2 + 0.06 * scale, ground + trackH},
             {axisX - trackL / 2 - 0.06 * scale, ground + trackH}});
        for (double wx = -0.32; wx <= 0.33; wx += 0.16)
            add(ShapeKind::Wheel, "drive", {{axisX + wx * scale, ground + 0.03 * scale}},
                0.03 * scale);
    }
    // Upper structure: frame with counterweight behind the slew axis, and the cab.
    const double frameBottom = ground + trackH + 0.08 * scale;
    const double frameTop = std::max(frameBottom + 0.12 * scale, Cb.y + 0.02 * scale);
    const double back = axisX + std::min(-0.45 * scale, 1.6 * p.upper_structure.x);
    const double front = std::max(0.05 * scale, Cb.x + 0.05 * scale);
    add(ShapeKind::Body, "swing",
        {{back, frameBottom}, {front, frameBottom}, {front, frameTop}, {back, frameTop}});
    add(ShapeKind::Body, "swing",
        {{0.02 * scale, frameTop},
         {0.17 * scale, frameTop},
         {0.17 * scale, frameTop + 0.2 * scale},
         {0.02 * scale, frameTop + 0.2 * scale}});
    add(ShapeKind::Axis, "swing",
        {{axisX, ground - 0.05 * scale}, {axisX, frameTop + 0.3 * scale}});
    // Front: boom, arm with its lever, bucket, cylinders.
    add(ShapeKind::Link, "boom", {A, D}, 0.04 * scale);
    add(ShapeKind::Link, "arm", {D, E}, 0.03 * scale);
    add(ShapeKind::Link, "arm", {D, Ca}, 0.02 * scale);
    const Vec2 back1 = E + 0.55 * p.L_bucket * u(psi) + 0.45 * p.L_bucket * n(psi);
    const Vec2 heel = E + 0.15 * p.L_bucket * n(psi);
    if (payload_kg > 0) {
        const double f = std::clamp(payload_kg / std::max(1.0, p.maxPayload()), 0.1, 1.0);
        add(ShapeKind::Payload, "",
            {E + 0.2 * (T - E), E + (0.2 + 0.7 * f) * (T - E),
             E + (0.2 + 0.5 * f) * (T - E) + 0.35 * f * p.L_bucket * n(psi)});
    }
    add(ShapeKind::Body, "bucket", {E, heel, back1, T});
    add(ShapeKind::Cylinder, "boom", {Cb, Bb}, 0.025 * scale);
    add(ShapeKind::Cylinder, "arm", {Ba, Ca}, 0.022 * scale);
    add(ShapeKind::Cylinder, "bucket", {Bk, Ck}, 0.018 * scale);
    add(ShapeKind::Pin, "", {A}, 0, "A");
    add(ShapeKind::Pin, "", {D}, 0, "D");
    add(ShapeKind::Pin, "", {E}, 0, "E");
    add(ShapeKind::Pin, "", {T}, 0, "T");

    // Top view: the undercarriage fixed, the upper structure and the front rotated by ψ_s.
    const Rotation rot(psiS);
    const Shapes top{d.top};
    const double halfW = 0.24 * scale;
    for (double side : {-1.0, 1.0})
        top(ShapeKind::Body, "drive",
            {{-trackL / 2, side * halfW},
             {trackL / 2, side * halfW},
             {trackL / 2, side * (halfW - 0.1 * scale)},
             {-trackL / 2, side * (halfW - 0.1 * scale)}});
    const double topBack = std::min(-0.45 * scale, 1.6 * p.upper_structure.x);
    top(ShapeKind::Body, "swing",
        {rot(topBack, -0.2 * scale), rot(p.r_A + 0.05 * scale, -0.2 * scale),
         rot(p.r_A + 0.05 * scale, 0.2 * scale), rot(topBack, 0.2 * scale)});
    const double reachD = p.r_A + D.x, reachE = p.r_A + E.x, reachT = p.r_A + T.x;
    top(ShapeKind::Link, "boom", {rot(p.r_A, 0), rot(reachD, 0)}, 0.04 * scale);
    top(ShapeKind::Link, "arm", {rot(reachD, 0), rot(reachE, 0)}, 0.03 * scale);
    const double hb = p.bucket.width / 2;
    top(ShapeKind::Body, "bucket",
        {rot(reachE, -hb), rot(reachT, -hb), rot(reachT, hb), rot(reachE, hb)});
    top(ShapeKind::Pin, "", {rot(0, 0)});
    return d;
}

} // namespace lpg
