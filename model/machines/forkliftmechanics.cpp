// Counterbalance-forklift mechanics (machines.md §4): the two-stage mast lift with a 2:1 chain,
// the tilt about the mast pivot with constant-arm cylinders, the S5 drive with the adhesion
// check, the actuator ports and the pose drawing.

#include "machines/forklift.h"

#include "machines/parts/drawing.h"
#include "machines/parts/geometry.h"
#include "plan/plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lpg {

using parts::kG;

double Forklift::liftLoad(const ForkliftParams& p, double load_kg) {
    return (load_kg + p.m_carriage) * kG + p.m_inner_mast * kG / 2;
}

double Forklift::tiltTorque(const ForkliftParams& p, double h, double beta, double load_kg) {
    const double c = std::cos(beta);
    const double s = std::sin(beta);
    auto moment = [&](double m, double u, double w) { return m * (u * c - w * s); };
    return kG * (moment(load_kg, p.u_f + p.load_centre, h + p.h_L / 2 - p.z_p) +
                 moment(p.m_carriage, p.u_f + p.mast.carriage_du, h + p.mast.carriage_dw - p.z_p) +
                 moment(p.m_inner_mast, p.mast.mast_u, h / 2 + p.mast.inner_mast_dw) +
                 moment(p.m_outer_mast, p.mast.mast_u, p.mast.outer_mast_w));
}

// --- mechanics ----------------------------------------------------------------------------

namespace {

enum Channel : std::size_t {
    LiftSpeed,
    LiftForce,
    LiftPressure,
    LiftPower,
    LiftDemand,
    LiftRecoverable,
    TiltTorque,
    TiltSpeed,
    TiltForce,
    TiltPressure,
    TiltPower,
    TiltDemand,
    TiltRecoverable,
    DriveForce,
    DrivePower,
    DriveDemand,
    DriveRecoverable,
    ChannelCount
};

class ForkliftEvaluator final : public MachineEvaluator {
public:
    ForkliftEvaluator(const Forklift& machine, const Plan& plan)
        : p_(machine.params)
        , lift_(p_.lift_cylinder)
        , tilt_(p_.tilt_cylinder) {
        drive_.reserve(plan.tasks.size());
        for (const Task& t : plan.tasks)
            drive_.push_back(parts::resolveDrive(t, p_.f));
    }

    void evaluate(const SampleBlock& b) const override;

private:
    ForkliftParams p_;
    parts::CylinderAreas lift_;
    parts::CylinderAreas tilt_;
    std::vector<parts::DriveSettings> drive_;
};

void ForkliftEvaluator::evaluate(const SampleBlock& b) const {
    using D = Forklift::Dof;
    const std::size_t n = b.size;
    const double* payload = b.payload;
    const double* xd = b.qd[D::Travel];
    const double* xdd = b.qdd[D::Travel];
    const double* h = b.q[D::Lift];
    const double* hd = b.qd[D::Lift];
    const double* beta = b.q[D::Tilt];
    const double* betad = b.qd[D::Tilt];
    const std::int32_t* xTask = b.dof_task.empty() ? nullptr : b.dof_task[D::Travel];
    double* const* out = b.out.data();
    const double pBack = p_.hydraulics.p_back();
    const double etaM = p_.eta_mast;
    const double rho = p_.tilt_cylinder.rho;
    for (std::size_t i = 0; i < n; ++i) {
        const double mL = payload[i];

        // Lift: two-stage mast, 2:1 chain; the cylinders move at ḣ/2.
        const double Q = Forklift::liftLoad(p_, mL);
        const double v = hd[i] / 2;
        const double F = hd[i] > 0 ? 2 * Q / etaM : (hd[i] < 0 ? 2 * Q * etaM : 2 * Q);
        parts::writeCylinder<false, false>(out, LiftSpeed, i,
                                           parts::cylinderSampleOfForce(F, v, F * v, lift_, pBack));

        // Tilt about the mast pivot, constant-arm cylinders.
        const double tau = Forklift::tiltTorque(p_, h[i], beta[i], mL);
        parts::writeCylinder<true, false>(
            out, TiltTorque, i, parts::cylinderSample(tau, rho, betad[i], 0, tilt_, pBack));

        // Drive (S5 with m = m_truck + m_L); F = 0 outside drive tasks.
        const std::int32_t t = xTask ? xTask[i] : -1;
        const double Fd = t >= 0 && static_cast<std::size_t>(t) < drive_.size()
                              ? parts::driveForce(drive_[static_cast<std::size_t>(t)], p_.drive,
                                                  p_.operating_mass + mL, xd[i], xdd[i])
                              : 0.0;
        parts::writeDrive(out, DriveForce, i, Fd, xd[i], p_.drive.eta_drive);
    }
    parts::checkAdhesion(b, out[DriveForce], p_.adhesion, p_.operating_mass);
}

} // namespace

std::vector<ChannelSpec> Forklift::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    parts::CylinderChannels lift;
    lift.torque = false;
    lift.length = false;
    lift.p_max_Pa = params.hydraulics.p_max();
    parts::CylinderChannels tilt = lift;
    tilt.torque = true;
    parts::appendCylinderChannels(c, "lift", "Lift", lift);
    parts::appendCylinderChannels(c, "tilt", "Tilt", tilt);
    parts::appendDriveChannels(c);
    return c;
}

std::vector<ActuatorPort> Forklift::actuatorPorts() const {
    const auto d = dofs();
    return {parts::cylinderPort("lift", "Lift", d[Lift].id, params.lift_cylinder,
                                params.hydraulics.p_back()),
            parts::cylinderPort("tilt", "Tilt", d[Tilt].id, params.tilt_cylinder,
                                params.hydraulics.p_back()),
            parts::drivePort(d[Travel])};
}

std::unique_ptr<MachineEvaluator> Forklift::prepare(const Plan& plan) const {
    return std::make_unique<ForkliftEvaluator>(*this, plan);
}

// --- pose drawing -------------------------------------------------------------------------

PoseDrawing Forklift::poseDrawing(std::span<const double> q, double payload_kg) const {
    const ForkliftParams& p = params;
    const double h = q.size() > Lift ? q[Lift] : defaultPose(Lift);
    const double beta = q.size() > Tilt ? q[Tilt] : defaultPose(Tilt) * std::numbers::pi / 180;
    // Origin at the tilt pivot; the ground at y = −z_p. Mast coordinates (u, w) turn by β.
    const double cb = std::cos(beta);
    const double sb = std::sin(beta);
    auto mast = [&](double u, double w) { return Point2{u * cb - w * sb, u * sb + w * cb}; };
    // Proportions of a 2.5 t truck (drawing only), scaled with the truck like lengths.
    const double s = std::cbrt(std::max(1.0, p.operating_mass) / 4300.0);
    const double ground = -p.z_p;
    const double rFront = 0.33 * s;
    const double rRear = 0.27 * s;
    const double wheelbase = 1.65 * s;
    const double frontX = -0.30 * s; // drive axle, just behind the mast
    PoseDrawing d;
    d.has_top = false;
    const parts::Shapes add{d.side};
    add(ShapeKind::Ground, "", {{frontX - wheelbase - 1.2 * s, ground}, {3.0 * s, ground}});
    // Truck body, counterweight at the back, overhead guard.
    const double bodyTop = ground + 1.15 * s;
    add(ShapeKind::Body, "",
        {{frontX - wheelbase + 0.1 * s, ground + 0.15 * s},
         {-0.05 * s, ground + 0.15 * s},
         {-0.05 * s, bodyTop},
         {frontX - wheelbase + 0.1 * s, bodyTop}});
    add(ShapeKind::Body, "",
        {{frontX - wheelbase - 0.55 * s, ground + 0.20 * s},
         {frontX - wheelbase + 0.15 * s, ground + 0.20 * s},
         {frontX - wheelbase + 0.15 * s, bodyTop + 0.05 * s},
         {frontX - wheelbase - 0.45 * s, bodyTop + 0.05 * s},
         {frontX - wheelbase - 0.60 * s, ground + 0.60 * s}},
        0, "counterweight");
    add(ShapeKind::Link, "",
        {{-0.15 * s, bodyTop},
         {-0.15 * s, ground + 2.15 * s},
         {frontX - wheelbase + 0.25 * s, ground + 2.15 * s},
         {frontX - wheelbase + 0.15 * s, bodyTop}},
        0.04 * s);
    add(ShapeKind::Wheel, "drive", {{frontX, ground + rFront}}, rFront);
    add(ShapeKind::Wheel, "drive", {{frontX - wheelbase, ground + rRear}}, rRear);
    // Outer mast (tilts with β), inner mast at h/2, carriage and forks at h.
    const double u = p.mast.mast_u;
    const double outerLow = ground + 0.08 * s;
    const double outerLen = 2 * (p.mast.outer_mast_w - outerLow);
    add(ShapeKind::Link, "tilt", {mast(u, outerLow), mast(u, outerLow + outerLen)}, 0.10 * s);
    const double innerLen = 2 * p.mast.inner_mast_dw;
    const double innerLow = h / 2 + p.mast.inner_mast_dw - innerLen / 2;
    add(ShapeKind::Link, "lift",
        {mast(u + 0.06 * s, innerLow), mast(u + 0.06 * s, innerLow + innerLen)}, 0.07 * s);
    add(ShapeKind::Cylinder, "lift",
        {mast(u - 0.06 * s, outerLow), mast(u - 0.06 * s, innerLow + innerLen - 0.05 * s)},
        0.05 * s);
    const double forkW = h - p.z_p; // fork top in mast coordinates
    const double carriageU = p.u_f + p.mast.carriage_du;
    add(ShapeKind::Body, "lift",
        {mast(carriageU - 0.05 * s, forkW), mast(p.u_f, forkW),
         mast(p.u_f, forkW + 2 * p.mast.carriage_dw),
         mast(carriageU - 0.05 * s, forkW + 2 * p.mast.carriage_dw)});
    const double forkLen = std::max(2 * p.load_centre, 0.8 * s) + 0.15 * s;
    add(ShapeKind::Link, "lift",
        {mast(p.u_f, forkW + 0.6 * s), mast(p.u_f, forkW), mast(p.u_f + forkLen, forkW)}, 0.04 * s);
    if (payload_kg > 0)
        add(ShapeKind::Payload, "",
            {mast(p.u_f + 0.02 * s, forkW + 0.03 * s),
             mast(p.u_f + 2 * p.load_centre, forkW + 0.03 * s),
             mast(p.u_f + 2 * p.load_centre, forkW + p.h_L),
             mast(p.u_f + 0.02 * s, forkW + p.h_L)});
    // Tilt cylinders from the frame to the mast (about |ρ| above the pivot).
    const double arm = std::fabs(p.tilt_cylinder.rho);
    add(ShapeKind::Cylinder, "tilt", {{-0.75 * s, arm}, mast(0, arm)}, 0.05 * s);
    add(ShapeKind::Pin, "", {{0, 0}}, 0, "pivot");
    d.tip = mast(p.u_f, forkW);
    return d;
}

} // namespace lpg
