// Mechanics of the boom–arm crane (model.md §4): joint torques (quasi-static or rigid body),
// boom and arm cylinders (direct and lever layouts), swing with upper-carriage boxes and
// slewing-ring friction, travel drive, and the three power channels of every actuator.

#include "machines/boomarmcrane.h"

#include "core/fastmath.h"
#include "core/numberformat.h"
#include "core/simd.h"
#include "core/text.h"
#include "machines/parts/drawing.h"
#include "machines/parts/events.h"
#include "plan/plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lpg {

namespace {

using parts::kG;
using parts::kMinArm;

enum Channel : std::size_t {
    BoomTorque,
    BoomLength,
    BoomSpeed,
    BoomForce,
    BoomPressure,
    BoomPower,
    BoomDemand,
    BoomRecoverable,
    ArmTorque,
    ArmLength,
    ArmSpeed,
    ArmForce,
    ArmPressure,
    ArmPower,
    ArmDemand,
    ArmRecoverable,
    SwingInertia,
    SwingTorque,
    SwingFriction,
    SwingPower,
    SwingDemand,
    SwingRecoverable,
    DriveForce,
    DrivePower,
    DriveDemand,
    DriveRecoverable,
    ChannelCount
};

//! Inputs of the per-sample kernel: trigonometry of pass 1, kinematics, outputs, constants.
struct KernelIn {
    std::size_t n;
    const double *c1, *s1, *c2, *s2;             // cos/sin θ1, cos/sin θ2
    const double *w1, *w2, *al1, *al2, *wS, *aS; // rates and accelerations [rad/s, rad/s²]
    const double* payload;                       // [kg]
    double* const* out;                          // channels
    double *rBoom, *rArm;                        // moment arms [m]
    double Lb, La, rA, mb, ma, mg, lAB, xc, yc, lBD, lDC, mu, DL, boxI, boxM, boxMass, pb;
    double bAp, bAa, aAp, aAa; // cylinder areas [m²]
};

//! A cylinder's areas and their reciprocals (one division per block, not per sample).
struct KernelAreas {
    double Ap, Aa, invAp, invAa; // [m², 1/m²]
};

//! The eight channels of a cylinder between the pin S fixed to the proximal body and the pin M
//! that turns with the joint (both relative to the joint), for joint torque τ and joint rate ω:
//! l = |M − S|, moment arm r = (M × (M − S))/l, F = τ/r = τ·l/(M × (M − S)) from one division
//! (d = 1/(l·cross)); a pin on the other (l = 0) or a vanishing cross product: no arm, no force.
[[gnu::always_inline]] inline void pinCylinder(double Mx, double My, double Sx, double Sy,
                                               double tau, double w, double pb,
                                               const KernelAreas& A, double* const* out,
                                               std::size_t first, std::size_t i, double* arm) {
    const double ex = Mx - Sx;
    const double ey = My - Sy;
    const double l = std::sqrt(ex * ex + ey * ey);
    const double cross = Mx * ey - My * ex;
    const double lc = l * cross;
    const double d = lc != 0 ? 1.0 / lc : 0.0;
    const double r = cross * cross * d;
    const bool ok = std::fabs(r) >= kMinArm;
    const double F = ok ? tau * l * l * d : 0.0;
    const double v = r * w;
    const double P = tau * w;
    arm[i] = r;
    out[first + 0][i] = tau;
    out[first + 1][i] = l;
    out[first + 2][i] = v;
    out[first + 3][i] = F;
    out[first + 4][i] = F >= 0 ? F * A.invAp : -F * A.invAa;
    out[first + 5][i] = P;
    out[first + 6][i] = P >= 0 ? P : pb * (v > 0 ? A.Ap : A.Aa) * std::fabs(v);
    out[first + 7][i] = P < 0 ? -P : 0.0;
}

template <bool rigid>
[[gnu::always_inline]] inline void kernelBody(const KernelIn& k) {
    const std::size_t n = k.n;
    const double *c1 = k.c1, *s1 = k.s1, *c2 = k.c2, *s2 = k.s2;
    const double *w1 = k.w1, *w2 = k.w2, *al1 = k.al1, *al2 = k.al2, *wS = k.wS, *aS = k.aS;
    const double* payload = k.payload;
    double* const* out = k.out;
    double* rBoom = k.rBoom;
    double* rArm = k.rArm;
    const double Lb = k.Lb, La = k.La, rA = k.rA, mb = k.mb, ma = k.ma, mg = k.mg;
    const double lAB = k.lAB, xc = k.xc, yc = k.yc, lBD = k.lBD, lDC = k.lDC, mu = k.mu, DL = k.DL;
    const double boxI = k.boxI, boxM = k.boxM, boxMass = k.boxMass, pb = k.pb;
    const KernelAreas boomAreas{k.bAp, k.bAa, 1 / k.bAp, 1 / k.bAa};
    const KernelAreas armAreas{k.aAp, k.aAa, 1 / k.aAp, 1 / k.aAa};
    // Branch-free per-sample mechanics (vectorizes; selects instead of branches). The channels
    // are distinct arrays, so iterations are independent (ivdep).
    LPG_IVDEP
    for (std::size_t i = 0; i < n; ++i) {
        const double mtip = mg + payload[i];
        const double cb = c1[i];
        const double sb = s1[i];
        // φ = θ1 + θ2 − π: cos φ = −cos(θ1 + θ2), sin φ = −sin(θ1 + θ2).
        const double cp = -(cb * c2[i] - sb * s2[i]);
        const double sp = -(sb * c2[i] + cb * s2[i]);

        // Joint torques (§4.2).
        const double k2 = ma * La / 2 + mtip * La; // first moment of arm + tip about D [kg m]
        double tauA = kG * ((mb * Lb / 2 + (ma + mtip) * Lb) * cb + k2 * cp);
        double tauD = kG * k2 * cp;
        if constexpr (rigid) {
            // Planar two-link equations, q = (θ1, θ2 − π); link 2 = arm + tip lumped.
            const double m2 = ma + mtip;
            const double lc2 = m2 > 0 ? k2 / m2 : 0.0;
            const double I1 = mb * Lb * Lb / 12;
            const double I2 = ma * La * La / 12 + ma * (La / 2 - lc2) * (La / 2 - lc2) +
                              mtip * (La - lc2) * (La - lc2);
            const double lc1 = Lb / 2;
            const double cq2 = -c2[i]; // cos(θ2 − π)
            const double sq2 = -s2[i];
            const double M11 =
                mb * lc1 * lc1 + I1 + m2 * (Lb * Lb + lc2 * lc2 + 2 * Lb * lc2 * cq2) + I2;
            const double M12 = m2 * (lc2 * lc2 + Lb * lc2 * cq2) + I2;
            const double M22 = m2 * lc2 * lc2 + I2;
            const double h = m2 * Lb * lc2 * sq2;
            tauA += M11 * al1[i] + M12 * al2[i] - h * (2 * w1[i] * w2[i] + w2[i] * w2[i]);
            tauD += M12 * al1[i] + M22 * al2[i] + h * w1[i] * w1[i];
        }

        // Boom cylinder (§4.3): from C = (x_c, y_c) to B = l_AB·u(θ1), about A.
        pinCylinder(lAB * cb, lAB * sb, xc, yc, tauA, w1[i], pb, boomAreas, out, BoomTorque, i,
                    rBoom);
        // Arm cylinder: from B' = −l_BD·u(θ1) to C' = s·l_DC·u(φ), about D.
        pinCylinder(lDC * cp, lDC * sp, -lBD * cb, -lBD * sb, tauD, w2[i], pb, armAreas, out,
                    ArmTorque, i, rArm);

        // Swing (§4.4).
        {
            const double xb = rA + Lb * cb / 2;           // boom centre of mass
            const double xa = rA + Lb * cb + La / 2 * cp; // arm centre of mass
            const double xE = rA + Lb * cb + La * cp;     // grapple + payload
            const double I = boxI + mb * (rA * rA + rA * Lb * cb + Lb * Lb * cb * cb / 3) +
                             ma * (La * La * cp * cp / 12 + xa * xa) + mtip * xE * xE;
            const double phid = w1[i] + w2[i];
            const double xad = -Lb * sb * w1[i] - La / 2 * sp * phid;
            const double xEd = -Lb * sb * w1[i] - La * sp * phid;
            const double Id = mb * (-rA * Lb * sb - 2.0 / 3.0 * Lb * Lb * cb * sb) * w1[i] +
                              ma * (-La * La / 6 * cp * sp * phid + 2 * xa * xad) +
                              mtip * 2 * xE * xEd;
            const double Mk = kG * std::fabs(boxM + mb * xb + ma * xa + mtip * xE);
            const double Fa = kG * (boxMass + mb + ma + mtip);
            const double Mf = parts::slewingRingFriction(mu, DL, Mk, Fa);
            parts::writeSwing(out, SwingInertia, i,
                              parts::swingSample(I, Id, aS[i], wS[i], Mf, 0.0));
        }
    }
}

LPG_HOT_CLONES void kernelQuasiStatic(const KernelIn& k) {
    kernelBody<false>(k);
}

LPG_HOT_CLONES void kernelRigid(const KernelIn& k) {
    kernelBody<true>(k);
}

class BoomArmEvaluator final : public MachineEvaluator {
public:
    BoomArmEvaluator(const BoomArmParams& p, const Plan& plan)
        : p_(p)
        , boom_(p.boom_cylinder)
        , arm_(p.arm_cylinder)
        , rigid_(plan.dynamics == Dynamics::RigidBody) {
        p_back_ = p.hydraulics.p_back();
        s_arm_ = p.arm_cylinder.layout == ArmLayout::Direct ? 1.0 : -1.0;
        for (const Box& b : p.boxes) {
            box_inertia_ += b.mass * ((b.length * b.length + b.width * b.width) / 12 + b.d * b.d);
            box_moment_ += b.mass * b.d;
            box_mass_ += b.mass;
        }
        drive_.reserve(plan.tasks.size());
        for (const Task& t : plan.tasks)
            drive_.push_back(parts::resolveDrive(t, p.f, "surface", parts::groundSurfaces()));
    }

    void evaluate(const SampleBlock& b) const override;

private:
    BoomArmParams p_;
    parts::CylinderAreas boom_;
    parts::CylinderAreas arm_;
    bool rigid_;
    double p_back_ = 0;
    double s_arm_ = 1;
    double box_inertia_ = 0; //!< Σ m·((l² + w²)/12 + d²) [kg m²]
    double box_moment_ = 0;  //!< Σ m·d [kg m]
    double box_mass_ = 0;    //!< Σ m [kg]
    std::vector<parts::DriveSettings> drive_;
};

namespace {

//! sin and cos of x[0 … n) with one evaluation per run of equal values (joints often hold).
void sinCosRuns(const double* x, double* s, double* c, std::size_t n) {
    std::size_t i = 0;
    while (i < n) {
        // A moving stretch: up to the first sample equal to its predecessor.
        std::size_t j = i + 1;
        while (j < n && x[j] != x[j - 1])
            ++j;
        fastmath::sinCos(x + i, s + i, c + i, j - i);
        // A holding stretch: copy the last value.
        std::size_t k = j;
        while (k < n && x[k] == x[j - 1])
            ++k;
        std::fill(s + j, s + k, s[j - 1]);
        std::fill(c + j, c + k, c[j - 1]);
        i = k;
    }
}

} // namespace

void BoomArmEvaluator::evaluate(const SampleBlock& b) const {
    using D = BoomArmCrane::Dof;
    const std::size_t n = b.size;
    const double* th1 = b.q[D::Boom];
    const double* th2 = b.q[D::Arm];
    const double* w1 = b.qd[D::Boom];
    const double* w2 = b.qd[D::Arm];
    const double* al1 = b.qdd[D::Boom];
    const double* al2 = b.qdd[D::Arm];
    const double* wS = b.qd[D::Swing];
    const double* aS = b.qdd[D::Swing];
    const double* payload = b.payload;
    double* const* out = b.out.data();

    // Pass 1: trigonometry into per-thread scratch (sincos only where a joint moves).
    thread_local std::vector<double> scratch;
    scratch.resize(6 * n);
    double* c1 = scratch.data();
    double* s1 = c1 + n;
    double* c2 = s1 + n;
    double* s2 = c2 + n;
    double* rBoom = s2 + n;
    double* rArm = rBoom + n;
    sinCosRuns(th1, s1, c1, n);
    sinCosRuns(th2, s2, c2, n);

    KernelIn k{n,
               c1,
               s1,
               c2,
               s2,
               w1,
               w2,
               al1,
               al2,
               wS,
               aS,
               payload,
               out,
               rBoom,
               rArm,
               p_.L_boom,
               p_.L_arm,
               p_.r_A,
               p_.m_boom,
               p_.m_arm,
               p_.m_grapple,
               p_.boom_cylinder.l_AB,
               p_.boom_cylinder.x_c,
               p_.boom_cylinder.y_c,
               p_.arm_cylinder.l_BD,
               p_.arm_cylinder.l_DC * s_arm_,
               p_.slewing.mu,
               p_.slewing.D_L,
               box_inertia_,
               box_moment_,
               box_mass_,
               p_back_,
               boom_.A_piston,
               boom_.A_annulus,
               arm_.A_piston,
               arm_.A_annulus};
    if (rigid_)
        kernelRigid(k);
    else
        kernelQuasiStatic(k);
    parts::reportVanishedArms(b, rBoom, "boom");
    parts::reportVanishedArms(b, rArm, "arm");

    // Drive (§4.5): F = 0 outside drive tasks; runs of one task share its settings.
    const double* xd = b.qd[D::Travel];
    const double* xdd = b.qdd[D::Travel];
    const std::int32_t* task = b.dof_task.empty() ? nullptr : b.dof_task[D::Travel];
    std::size_t i = 0;
    while (i < n) {
        const std::int32_t t = task ? task[i] : -1;
        std::size_t j = i + 1;
        while (j < n && task && task[j] == t)
            ++j;
        if (t < 0) {
            std::fill(out[DriveForce] + i, out[DriveForce] + j, 0.0);
            std::fill(out[DrivePower] + i, out[DrivePower] + j, 0.0);
            std::fill(out[DriveDemand] + i, out[DriveDemand] + j, 0.0);
            std::fill(out[DriveRecoverable] + i, out[DriveRecoverable] + j, 0.0);
        } else {
            const parts::DriveSettings& d = drive_[static_cast<std::size_t>(t)];
            for (std::size_t k = i; k < j; ++k)
                parts::writeDrive(
                    out, DriveForce, k,
                    parts::driveForce(d, p_.drive, p_.operating_mass + payload[k], xd[k], xdd[k]),
                    xd[k], p_.drive.eta_drive);
        }
        i = j;
    }
}

} // namespace

std::vector<ChannelSpec> BoomArmCrane::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    parts::CylinderChannels cyl;
    cyl.p_max_Pa = params.hydraulics.p_max();
    parts::appendCylinderChannels(c, "boom", "Boom", cyl);
    parts::appendCylinderChannels(c, "arm", "Arm", cyl);
    parts::appendSwingChannels(c);
    parts::appendDriveChannels(c);
    return c;
}

std::unique_ptr<MachineEvaluator> BoomArmCrane::prepare(const Plan& plan) const {
    return std::make_unique<BoomArmEvaluator>(params, plan);
}

} // namespace lpg

namespace lpg {

PoseDrawing BoomArmCrane::poseDrawing(std::span<const double> q, double payload_kg) const {
    // The same geometry as the mechanics (model.md §4.1, §4.3), origin at the boom foot pin A.
    const BoomArmParams& p = params;
    const double th1 = q.size() > Boom ? q[Boom] : 0.0;
    const double th2 = q.size() > Arm ? q[Arm] : std::numbers::pi;
    const double psi = q.size() > Swing ? q[Swing] : 0.0;
    const double phi = th1 + th2 - std::numbers::pi;
    const Point2 A{0, 0};
    const Point2 D{p.L_boom * std::cos(th1), p.L_boom * std::sin(th1)};
    const Point2 E{D.x + p.L_arm * std::cos(phi), D.y + p.L_arm * std::sin(phi)};
    const Point2 B{p.boom_cylinder.l_AB * std::cos(th1), p.boom_cylinder.l_AB * std::sin(th1)};
    const Point2 C{p.boom_cylinder.x_c, p.boom_cylinder.y_c};
    const double s = p.arm_cylinder.layout == ArmLayout::Direct ? 1.0 : -1.0;
    const Point2 Bp{D.x - p.arm_cylinder.l_BD * std::cos(th1),
                    D.y - p.arm_cylinder.l_BD * std::sin(th1)};
    const Point2 Cp{D.x + s * p.arm_cylinder.l_DC * std::cos(phi),
                    D.y + s * p.arm_cylinder.l_DC * std::sin(phi)};

    // Proportions for the parts the parameters do not describe (drawing only).
    const double scale = std::max(1.0, p.L_boom);
    const double pinHeight = 0.28 * scale; // A above ground
    const double ground = -pinHeight;
    const double axisX = -p.r_A;
    const double carriageL = 0.55 * scale;
    const double carriageH = 0.16 * scale;
    const double wheelR = 0.07 * scale;

    PoseDrawing d;
    d.tip = E;
    d.has_top = true;
    const parts::Shapes add{d.side};
    add(ShapeKind::Ground, "", {{axisX - 0.9 * scale, ground}, {axisX + 1.6 * scale, ground}});
    // Undercarriage with wheels (or track rollers), then the slewing upper carriage.
    const double chassisTop = ground + 2 * wheelR + 0.06 * scale;
    add(ShapeKind::Body, "drive",
        {{axisX - 0.35 * scale, ground + wheelR},
         {axisX + 0.35 * scale, ground + wheelR},
         {axisX + 0.35 * scale, chassisTop},
         {axisX - 0.35 * scale, chassisTop}});
    for (double wx : {-0.25, 0.25})
        add(ShapeKind::Wheel, "drive", {{axisX + wx * scale, ground + wheelR}}, wheelR);
    const double carriageBottom = chassisTop + 0.02 * scale;
    const double back = axisX - 0.6 * carriageL;
    add(ShapeKind::Body, "swing",
        {{back, carriageBottom},
         {std::max(0.05 * scale, C.x + 0.05 * scale), carriageBottom},
         {std::max(0.05 * scale, C.x + 0.05 * scale), std::min(-0.02 * scale, C.y) + carriageH},
         {back, carriageBottom + carriageH}});
    add(ShapeKind::Axis, "swing",
        {{axisX, ground - 0.05 * scale}, {axisX, carriageBottom + 2 * carriageH}});
    // Boom, arm, grapple and payload.
    add(ShapeKind::Link, "boom", {A, D}, 0.035 * scale);
    add(ShapeKind::Link, "arm", {D, E}, 0.028 * scale);
    if (s < 0) // the lever of the lever layout
        add(ShapeKind::Link, "arm", {D, Cp}, 0.02 * scale);
    add(ShapeKind::Cylinder, "boom", {C, B}, 0.022 * scale);
    add(ShapeKind::Cylinder, "arm", {Bp, Cp}, 0.018 * scale);
    const double g = 0.06 * scale;
    if (payload_kg > 0) {
        const double side = g * std::cbrt(std::max(1.0, payload_kg / 500.0));
        add(ShapeKind::Payload, "",
            {{E.x - side, E.y - 2 * g - side},
             {E.x + side, E.y - 2 * g - side},
             {E.x + side, E.y - 2 * g},
             {E.x - side, E.y - 2 * g}});
    }
    add(ShapeKind::Link, "", {E, {E.x - g, E.y - 2 * g}}, 0.012 * scale); // grapple tines
    add(ShapeKind::Link, "", {E, {E.x + g, E.y - 2 * g}}, 0.012 * scale);
    add(ShapeKind::Pin, "", {A}, 0, "A");
    add(ShapeKind::Pin, "", {B}, 0, "B");
    add(ShapeKind::Pin, "", {C}, 0, "C");
    add(ShapeKind::Pin, "", {D}, 0, "D");
    add(ShapeKind::Pin, "", {E}, 0, "E");

    // Top view, rotated by the swing angle ψ about the slew axis.
    const parts::Rotation rot(psi);
    const parts::Shapes topAdd{d.top};
    const double width = 0.3 * scale;
    topAdd(ShapeKind::Body, "drive",
           {{-0.4 * scale, -width},
            {0.4 * scale, -width},
            {0.4 * scale, width},
            {-0.4 * scale, width}});
    topAdd(ShapeKind::Body, "swing",
           {rot(-0.6 * carriageL, -0.8 * width), rot(0.4 * carriageL, -0.8 * width),
            rot(0.4 * carriageL, 0.8 * width), rot(-0.6 * carriageL, 0.8 * width)});
    const double reachD = p.r_A + D.x;
    const double reachE = p.r_A + E.x;
    topAdd(ShapeKind::Link, "boom", {rot(p.r_A, 0), rot(reachD, 0)}, 0.035 * scale);
    topAdd(ShapeKind::Link, "arm", {rot(reachD, 0), rot(reachE, 0)}, 0.028 * scale);
    topAdd(ShapeKind::Pin, "", {rot(0, 0)});
    return d;
}

} // namespace lpg
