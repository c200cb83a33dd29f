// Wheel-loader mechanics (machines.md §2): quasi-static torques with the breakout force at the
// cutting edge (S2, S6), the pin-mounted lift cylinders and the constant-arm tilt cylinder
// (S3), travel after S5 with the penetration resistance of the pile, the payload that follows
// the dig, breakout and dump tasks (so the evaluator runs sequentially), the actuator ports and
// the pose drawing.

#include "machines/wheelloader.h"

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

using P = WheelLoaderParams;
using namespace parts;

// --- mechanics -----------------------------------------------------------------------------

namespace {

enum Channel : std::size_t {
    LiftFirst = 0,
    TiltFirst = 8,
    DriveFirst = 16,
    PenetrationForce = DriveFirst + 4,
    CuttingForce,
    CuttingPower,
    TipX,
    TipY,
    ChannelCount
};

struct TaskSetting {
    enum Kind { Other, Drive, Dig, Breakout, Dump } kind = Other;
    DriveSettings drive;   //!< drive and dig
    double x0 = 0, x1 = 0; //!< dig: travel start and end [m]
    double x_pile = 0;     //!< dig: pile face [m]
    double s_p = 1;        //!< dig: penetration [m]
    double K_p = 0;        //!< dig: [N/m²]
    double f_pen = 0;      //!< dig: [-]
    double q0 = 0, q1 = 0; //!< breakout, dump: bucket attitude at start and end [rad]
    double k_c = 0;        //!< breakout: [Pa]
    double h_bo = 0;       //!< breakout: [m]
};

class WheelLoaderEvaluator final : public MachineEvaluator {
public:
    WheelLoaderEvaluator(const WheelLoaderParams& p, const Plan& plan);
    void evaluate(const SampleBlock& b) const override;
    bool sequential() const override { return true; }

private:
    WheelLoaderParams p_;
    CylinderAreas liftA_, tiltA_;
    JointCylinder liftC_;
    ConstantArmCylinder tiltC_;
    double p_back_ = 0;
    double m_max_ = 0;
    std::vector<TaskSetting> tasks_;
    bool rigidRequested_ = false; //!< the plan asked for rigid-body dynamics (not available)
    // State carried from sample to sample (sequential evaluation).
    mutable PayloadState payload_;
    mutable TaskRun travelRun_, bucketRun_;
};

WheelLoaderEvaluator::WheelLoaderEvaluator(const WheelLoaderParams& p, const Plan& plan)
    : p_(p)
    , liftA_(p.lift_cylinder)
    , tiltA_(p.tilt_cylinder)
    , liftC_(p.lift_cylinder)
    , tiltC_(p.tilt_cylinder) {
    p_back_ = p.hydraulics.p_back();
    m_max_ = p.maxPayload();
    rigidRequested_ = plan.dynamics == Dynamics::RigidBody;
    tasks_ = resolveTasks<TaskSetting>(plan, [&](const Task& t, const TaskKind& k, TaskSetting& s) {
        if (k.name == "drive" || k.name == "dig") {
            s.kind = k.name == "dig" ? TaskSetting::Dig : TaskSetting::Drive;
            s.drive = resolveDrive(t, p.f, "surface", groundSurfaces());
        }
        if (k.name == "dig") {
            s.x0 = t.value_ini.value_or(0);
            s.x1 = t.value_fin.value_or(0);
            const std::optional<double> sp = taskNumber(t, "s_p");
            s.s_p = sp ? *sp : 1.0;
            s.x_pile = s.x1 - s.s_p;
            const std::optional<std::string> mat = taskString(t, "material");
            s.K_p = (mat && *mat == "blasted_rock" ? p.K_p_rock_kN_m2 : p.K_p_gravel_kN_m2) * 1e3;
            if (const std::optional<double> kp = taskNumber(t, "K_p"))
                s.K_p = *kp * 1e3;
            const std::optional<double> fp = taskNumber(t, "f_pen");
            s.f_pen = fp ? *fp : p.f_pen;
        } else if (k.name == "bucket_curl" || k.name == "bucket_dump") {
            const std::optional<bool> inPile = taskBool(t, "in_pile");
            if (k.name == "bucket_dump")
                s.kind = TaskSetting::Dump;
            else if (inPile && *inPile)
                s.kind = TaskSetting::Breakout;
            s.q0 = t.value_ini.value_or(0) * kDeg;
            s.q1 = t.value_fin.value_or(0) * kDeg;
            const std::optional<double> kc = taskNumber(t, "k_c");
            s.k_c = (kc ? *kc : p.k_c_pile_kPa) * 1e3;
            const std::optional<double> h = taskNumber(t, "h_bo");
            s.h_bo = h ? *h : p.h_bo;
        }
    });
}

void WheelLoaderEvaluator::evaluate(const SampleBlock& b) const {
    using D = WheelLoader::Dof;
    if (b.first == 0) {
        if (rigidRequested_)
            reportQuasiStaticOnly(b, "wheel loader");
        payload_ = PayloadState{};
        travelRun_ = TaskRun{};
        bucketRun_ = TaskRun{};
    }
    const WheelLoaderParams& p = p_;
    const double L = p.L_arm, Lk = p.L_bucket, bw = p.bucket.width;
    double* const* out = b.out.data();
    const auto taskAt = [&](int dof, std::size_t i) { return governingTask(b, dof, i); };
    VanishedArm liftArm{"lift"};
    for (std::size_t i = 0; i < b.size; ++i) {
        const double x = b.q[D::Travel][i], xd = b.qd[D::Travel][i], xdd = b.qdd[D::Travel][i];
        const double th1 = b.q[D::Lift][i], w1 = b.qd[D::Lift][i];
        const double psi = b.q[D::Bucket][i], wpsi = b.qd[D::Bucket][i];
        const int travelTask = taskAt(D::Travel, i);
        const int bucketTask = taskAt(D::Bucket, i);
        const TaskSetting* ts =
            travelTask >= 0 ? &tasks_[static_cast<std::size_t>(travelTask)] : nullptr;
        const TaskSetting* bs =
            bucketTask >= 0 ? &tasks_[static_cast<std::size_t>(bucketTask)] : nullptr;

        // Payload: the plan's loads; penetration fills f_pen·m_max over s_p, breakout fills
        // on to m_max with the curl's progress, the dump empties it with its progress.
        payload_.follow(b.payload[i]);
        double Fpen = 0;
        if (ts && ts->kind == TaskSetting::Dig) {
            const double m0 =
                travelRun_.start(travelTask, progressOf(x, ts->x0, ts->x1), payload_.mass);
            auto filled = [&](double depth) {
                const double fill = ts->f_pen * m_max_ * std::clamp(depth / ts->s_p, 0.0, 1.0);
                return std::max(m0, std::min(m_max_, m0 + fill));
            };
            const double depth = x - ts->x_pile;
            if (depth > 0 && xd > 0)
                Fpen = ts->K_p * bw * depth;
            payload_.mass = filled(depth);
            travelRun_.final_mass = filled(ts->x1 - ts->x_pile);
        } else {
            travelRun_.end(payload_.mass);
        }
        double Ft = 0;
        if (bs && (bs->kind == TaskSetting::Breakout || bs->kind == TaskSetting::Dump)) {
            const double prog = progressOf(psi, bs->q0, bs->q1);
            if (bs->kind == TaskSetting::Dump) {
                bucketRun_.dump(bucketTask, prog, payload_.mass);
            } else {
                const double m0 = bucketRun_.start(bucketTask, prog, payload_.mass);
                const double full = std::max(m0, m_max_);
                payload_.mass = m0 + (full - m0) * prog;
                bucketRun_.final_mass = full;
                Ft = bs->k_c * bw * bs->h_bo;
            }
        } else {
            bucketRun_.end(payload_.mass);
        }
        const double mp = payload_.mass;
        b.payload[i] = mp;
        const double mkt = p.m_bucket + mp;

        // Kinematics and the breakout force at the cutting edge (S6), opposite to its velocity.
        const Vec2 E = L * u(th1);
        const Vec2 T = E + Lk * u(psi);
        const Vec2 vT = L * w1 * n(th1) + Lk * wpsi * n(psi);
        const double speed = std::hypot(vT.x, vT.y);
        if (speed <= 0)
            Ft = 0;
        const Vec2 F = resistance(Ft, vT, speed);

        // Torques (machines.md §2) and the cylinders.
        const double c1 = std::cos(th1), cs = std::cos(psi);
        const double tauA = kG * (p.m_arm * (L / 2) * c1 + mkt * (L * c1 + (Lk / 2) * cs)) -
                            forceMoment(T, {0, 0}, F);
        const double tauE = kG * mkt * (Lk / 2) * cs - forceMoment(T, E, F);
        double l = 0, rho = 0;
        liftC_.evaluate(th1, l, rho);
        liftArm.check(i, rho);
        writeCylinder(out, LiftFirst, i,
                      cylinderSample(tauA, rho, w1, l, liftA_, p_back_, liftArm.min_arm));
        const double rel = psi - th1;
        writeCylinder(out, TiltFirst, i,
                      cylinderSample(tauE, tiltC_.rho, wpsi - w1, tiltC_.length(rel), tiltA_,
                                     p_back_, liftArm.min_arm));

        // Travel (S5) with the penetration force; the adhesion check.
        double Fd = 0;
        const double m = p.operating_mass + mp;
        if (ts)
            Fd = driveForce(ts->drive, p.drive, m, xd, xdd, Fpen);
        writeDrive(out, DriveFirst, i, Fd, xd, p.drive.eta_drive);

        out[PenetrationForce][i] = Fpen;
        writeCuttingEdge(out, CuttingForce, i, Ft, speed, T);
    }
    liftArm.report(b);
    checkAdhesion(b, out[DriveFirst], p.adhesion, p.operating_mass);
}

} // namespace

std::vector<ChannelSpec> WheelLoader::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    const double pmax = params.hydraulics.p_max();
    appendCylinderChannels(c, "lift", "Lift", pmax, params.lift_cylinder.l_min,
                           params.lift_cylinder.l_max, "lift_cylinder");
    appendCylinderChannels(c, "tilt", "Tilt", pmax, params.tilt_cylinder.l_min,
                           params.tilt_cylinder.l_max, "tilt_cylinder");
    appendDriveChannels(c);
    c.push_back(channel("penetration_force_kN", "Penetration force", "kN", 1e-3));
    appendCuttingEdgeChannels(c, "Breakout force", "Breakout power");
    return c;
}

std::vector<ActuatorPort> WheelLoader::actuatorPorts() const {
    const auto d = dofs();
    // The tilt cylinder follows θ_rel = ψ − θ1; it is the actuator of the bucket attitude ψ.
    return {
        cylinderPort("lift", "Lift", d[Lift].id, params.lift_cylinder, params.hydraulics.p_back()),
        cylinderPort("tilt", "Tilt", d[Bucket].id, params.tilt_cylinder,
                     params.hydraulics.p_back()),
        drivePort(d[Travel])};
}

std::unique_ptr<MachineEvaluator> WheelLoader::prepare(const Plan& plan) const {
    return std::make_unique<WheelLoaderEvaluator>(params, plan);
}

// --- drawing -------------------------------------------------------------------------------

PoseDrawing WheelLoader::poseDrawing(std::span<const double> q, double payload_kg) const {
    // The geometry of the mechanics (machines.md §2), origin at the lift-arm pin A; frames,
    // cab, wheels and the tilt linkage are drawn in proportion to the lift arm length.
    const WheelLoaderParams& p = params;
    const auto at = [&](int dof, double fallback) { return stateOf(q, dof, fallback); };
    const double th1 = at(Lift, 0.0);
    const double psi = at(Bucket, 0.0);
    const Vec2 A{0, 0};
    const Vec2 E = p.L_arm * u(th1);
    const Vec2 T = E + p.L_bucket * u(psi);
    const double g = p.lift_cylinder.gamma0_deg * kDeg + p.lift_cylinder.s * th1;
    const Vec2 Bl = p.lift_cylinder.b * u(th1);
    const Vec2 Cl = p.lift_cylinder.a * u(th1 - g);

    const double s = std::max(0.5, p.L_arm) / 3.1; // drawing scale (1 for the preset)
    const double ground = -p.pin_height;
    const double r = 0.8 * s;           // tyre radius
    const double frontAxle = -0.15 * s; // below and slightly behind A
    const double rearAxle = frontAxle - 3.35 * s;

    PoseDrawing d;
    d.tip = {T.x, T.y};
    d.has_top = false;
    const Shapes add{d.side};
    add(ShapeKind::Ground, "", {{rearAxle - 1.8 * s, ground}, {T.x + 1.5 * s, ground}});
    const double axleY = ground + r;
    // Rear frame (engine, counterweight) and front frame, joined at the articulation.
    add(ShapeKind::Body, "drive",
        {{rearAxle - 1.5 * s, axleY - 0.3 * s},
         {frontAxle - 1.4 * s, axleY - 0.3 * s},
         {frontAxle - 1.4 * s, axleY + 0.9 * s},
         {rearAxle - 1.4 * s, axleY + 0.9 * s}});
    add(ShapeKind::Body, "drive",
        {{frontAxle - 1.4 * s, axleY - 0.2 * s},
         {0.45 * s, axleY - 0.2 * s},
         {0.45 * s, 0.25 * s},
         {-0.5 * s, 0.35 * s},
         {frontAxle - 1.4 * s, axleY + 0.9 * s}});
    // Cab.
    add(ShapeKind::Body, "",
        {{frontAxle - 2.3 * s, axleY + 0.9 * s},
         {frontAxle - 1.2 * s, axleY + 0.9 * s},
         {frontAxle - 1.3 * s, axleY + 2.4 * s},
         {frontAxle - 2.3 * s, axleY + 2.4 * s}});
    add(ShapeKind::Wheel, "drive", {{frontAxle, axleY}}, r);
    add(ShapeKind::Wheel, "drive", {{rearAxle, axleY}}, r);
    // Lift arm, bucket (floor E–T, back wall up from the hinge), payload.
    add(ShapeKind::Link, "lift", {A, E}, 0.12 * s);
    const Vec2 top = E + 0.85 * p.L_bucket * n(psi);
    const Vec2 lip = top + 0.35 * p.L_bucket * u(psi);
    if (payload_kg > 0) {
        const double f = std::clamp(payload_kg / std::max(1.0, p.maxPayload()), 0.1, 1.0);
        add(ShapeKind::Payload, "",
            {E + 0.05 * (T - E), T, E + 0.05 * (T - E) + 0.95 * f * (top - E) + 0.3 * f * (T - E)});
    }
    add(ShapeKind::Body, "tilt", {E, T, lip, top});
    // Cylinders: lift between its pins (S3); the tilt cylinder from the front frame to a lever
    // on the arm, a link from there to the top of the bucket (the linkage ρ_t stands in for).
    add(ShapeKind::Cylinder, "lift", {Cl, Bl}, 0.08 * s);
    const Vec2 frameTilt{0.1 * s, 0.75 * s};
    const Vec2 lever = 0.55 * E + 0.45 * s * n(th1);
    add(ShapeKind::Cylinder, "tilt", {frameTilt, lever}, 0.09 * s);
    add(ShapeKind::Link, "tilt", {lever, top}, 0.05 * s);
    add(ShapeKind::Pin, "", {A}, 0, "A");
    add(ShapeKind::Pin, "", {E}, 0, "E");
    add(ShapeKind::Pin, "", {T}, 0, "T");
    return d;
}

} // namespace lpg
