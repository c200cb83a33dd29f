// Mechanics of the boom–arm crane (model.md §4): joint torques (quasi-static or rigid body),
// boom and arm cylinders (direct and lever layouts), swing with upper-carriage boxes and
// slewing-ring friction, travel drive, and the three power channels of every actuator.

#include "machines/boomarmcrane.h"

#include "core/numberformat.h"
#include "core/text.h"
#include "plan/plan.h"

#include <cmath>
#include <numbers>

namespace lpg {

namespace {

constexpr double kG = 9.81;      // [m/s²] (model.md: g = 9.81)
constexpr double kRhoAir = 1.2;  // [kg/m³]
constexpr double kMinArm = 1e-5; // a moment arm below this [m] counts as vanished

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

double surfaceRollingResistance(const std::string& s) {
    if (s == "asphalt")
        return 0.015;
    if (s == "gravel")
        return 0.04;
    if (s == "soil")
        return 0.08;
    if (s == "forest" || s == "sand")
        return 0.15;
    return -1;
}

//! Hydraulic cylinder areas and the three power channels (model.md §4.3).
struct Cylinder {
    double A_piston = 0;  //!< n·π·D²/4 [m²]
    double A_annulus = 0; //!< n·π·(D² − d²)/4 [m²]

    Cylinder(double n, double bore_mm, double rod_mm) {
        const double D = bore_mm * 1e-3;
        const double d = rod_mm * 1e-3;
        A_piston = n * std::numbers::pi * D * D / 4;
        A_annulus = n * std::numbers::pi * (D * D - d * d) / 4;
    }
    double pressure(double F) const { return F >= 0 ? F / A_piston : -F / A_annulus; }
    //! demand: P when P ≥ 0, else the lowering case p_back·A_fill·|v|.
    double demand(double P, double v, double p_back) const {
        if (P >= 0)
            return P;
        return p_back * (v > 0 ? A_piston : A_annulus) * std::fabs(v);
    }
};

struct DriveTask {
    double f = 0;     //!< rolling resistance [-]
    double sin_g = 0; //!< sin γ
    double cos_g = 1; //!< cos γ
};

class BoomArmEvaluator final : public MachineEvaluator {
public:
    BoomArmEvaluator(const BoomArmParams& p, const Plan& plan)
        : p_(p)
        , boom_(p.boom_cylinder.n, p.boom_cylinder.bore_mm, p.boom_cylinder.rod_mm)
        , arm_(p.arm_cylinder.n, p.arm_cylinder.bore_mm, p.arm_cylinder.rod_mm)
        , rigid_(plan.dynamics == Dynamics::RigidBody) {
        p_back_ = p.p_back_bar * 1e5;
        s_arm_ = p.arm_cylinder.layout == ArmLayout::Direct ? 1.0 : -1.0;
        for (const Box& b : p.boxes) {
            box_inertia_ += b.mass * ((b.length * b.length + b.width * b.width) / 12 + b.d * b.d);
            box_moment_ += b.mass * b.d;
            box_mass_ += b.mass;
        }
        drive_.resize(plan.tasks.size());
        for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
            const Task& t = plan.tasks[i];
            DriveTask& d = drive_[i];
            d.f = p.f;
            if (const TaskValue* s = t.findExtra("surface");
                s && std::holds_alternative<std::string>(*s)) {
                const double f = surfaceRollingResistance(std::get<std::string>(*s));
                if (f >= 0)
                    d.f = f;
            }
            if (const TaskValue* f = t.findExtra("rolling_resistance");
                f && std::holds_alternative<double>(*f))
                d.f = std::get<double>(*f);
            if (const TaskValue* g = t.findExtra("grade_percent");
                g && std::holds_alternative<double>(*g)) {
                const double gamma = std::atan(std::get<double>(*g) / 100);
                d.sin_g = std::sin(gamma);
                d.cos_g = std::cos(gamma);
            }
        }
    }

    void evaluate(const SampleBlock& b) const override;

private:
    void vanished(const SampleBlock& b, std::size_t i, const char* actuator, double arm,
                  bool& reported) const;

    BoomArmParams p_;
    Cylinder boom_;
    Cylinder arm_;
    bool rigid_;
    double p_back_ = 0;
    double s_arm_ = 1;
    double box_inertia_ = 0; //!< Σ m·((l² + w²)/12 + d²) [kg m²]
    double box_moment_ = 0;  //!< Σ m·d [kg m]
    double box_mass_ = 0;    //!< Σ m [kg]
    std::vector<DriveTask> drive_;
};

void BoomArmEvaluator::vanished(const SampleBlock& b, std::size_t i, const char* actuator,
                                double arm, bool& reported) const {
    if (!reported && b.events) {
        EvalEvent e;
        e.code = "mechanics.moment_arm";
        e.actuator = actuator;
        e.time_s = b.time[i];
        e.value = arm;
        e.text = substitute(
            translate("Mechanics", "the %1 cylinder's moment arm vanishes (%2 m): the cylinder "
                                   "line passes through its joint and the force would be infinite"),
            {actuator, formatRounded(arm, 3)});
        b.events->push_back(std::move(e));
        reported = true;
    } else if (b.events) {
        for (EvalEvent& e : *b.events)
            if (e.code == "mechanics.moment_arm" && e.actuator == actuator)
                ++e.count;
    }
}

void BoomArmEvaluator::evaluate(const SampleBlock& b) const {
    using D = BoomArmCrane::Dof;
    const double* th1 = b.q[D::Boom];
    const double* th2 = b.q[D::Arm];
    const double* w1 = b.qd[D::Boom];
    const double* w2 = b.qd[D::Arm];
    const double* al1 = b.qdd[D::Boom];
    const double* al2 = b.qdd[D::Arm];
    const double* wS = b.qd[D::Swing];
    const double* aS = b.qdd[D::Swing];
    const double* xd = b.qd[D::Travel];
    const double* xdd = b.qdd[D::Travel];
    const std::int32_t* driveTask = b.dof_task.empty() ? nullptr : b.dof_task[D::Travel];
    double* const* out = b.out.data();

    const double Lb = p_.L_boom;
    const double La = p_.L_arm;
    const double rA = p_.r_A;
    const double mb = p_.m_boom;
    const double ma = p_.m_arm;
    const double lAB = p_.boom_cylinder.l_AB;
    const double xc = p_.boom_cylinder.x_c;
    const double yc = p_.boom_cylinder.y_c;
    const double lBD = p_.arm_cylinder.l_BD;
    const double lDC = p_.arm_cylinder.l_DC * s_arm_;
    const double mu = p_.mu;
    const double DL = p_.D_L;
    bool boomReported = false;
    bool armReported = false;

    for (std::size_t i = 0; i < b.size; ++i) {
        const double mtip = p_.m_grapple + b.payload[i];
        const double c1 = std::cos(th1[i]);
        const double s1 = std::sin(th1[i]);
        // φ = θ1 + θ2 − 180°: cos φ = −cos(θ1 + θ2), sin φ = −sin(θ1 + θ2).
        const double phi = th1[i] + th2[i] - std::numbers::pi;
        const double cp = std::cos(phi);
        const double sp = std::sin(phi);

        // --- joint torques (§4.2) ------------------------------------------------------
        const double k2 = ma * La / 2 + mtip * La; // first moment of arm + tip about D [kg m]
        double tauA = kG * ((mb * Lb / 2 + (ma + mtip) * Lb) * c1 + k2 * cp);
        double tauD = kG * k2 * cp;
        if (rigid_) {
            // Planar two-link equations, q = (θ1, θ2 − π); link 2 = arm + tip lumped.
            const double m2 = ma + mtip;
            const double lc2 = m2 > 0 ? k2 / m2 : 0;
            const double I1 = mb * Lb * Lb / 12;
            const double I2 = ma * La * La / 12 + ma * (La / 2 - lc2) * (La / 2 - lc2) +
                              mtip * (La - lc2) * (La - lc2);
            const double lc1 = Lb / 2;
            const double cq2 = -std::cos(th2[i]); // cos(θ2 − π)
            const double sq2 = -std::sin(th2[i]);
            const double M11 =
                mb * lc1 * lc1 + I1 + m2 * (Lb * Lb + lc2 * lc2 + 2 * Lb * lc2 * cq2) + I2;
            const double M12 = m2 * (lc2 * lc2 + Lb * lc2 * cq2) + I2;
            const double M22 = m2 * lc2 * lc2 + I2;
            const double h = m2 * Lb * lc2 * sq2;
            tauA += M11 * al1[i] + M12 * al2[i] - h * (2 * w1[i] * w2[i] + w2[i] * w2[i]);
            tauD += M12 * al1[i] + M22 * al2[i] + h * w1[i] * w1[i];
        }

        // --- boom cylinder (§4.3): C = (x_c, y_c), B = l_AB·u(θ1) ----------------------
        {
            const double Bx = lAB * c1;
            const double By = lAB * s1;
            const double dx = Bx - xc;
            const double dy = By - yc;
            const double l = std::sqrt(dx * dx + dy * dy);
            // l = 0 (B on C) has no cylinder line: no moment arm, and no NaN rod speed.
            const double r = l > 0 ? (Bx * dy - By * dx) / l : 0.0;
            double F = 0;
            if (std::fabs(r) < kMinArm || !(l > 0))
                vanished(b, i, "boom", r, boomReported);
            else
                F = tauA / r;
            const double v = r * w1[i];
            const double P = tauA * w1[i];
            out[BoomTorque][i] = tauA;
            out[BoomLength][i] = l;
            out[BoomSpeed][i] = v;
            out[BoomForce][i] = F;
            out[BoomPressure][i] = boom_.pressure(F);
            out[BoomPower][i] = P;
            out[BoomDemand][i] = boom_.demand(P, v, p_back_);
            out[BoomRecoverable][i] = P < 0 ? -P : 0.0;
        }

        // --- arm cylinder: B' = −l_BD·u(θ1), C' = s·l_DC·u(φ), relative to D -----------
        {
            const double Bx = -lBD * c1;
            const double By = -lBD * s1;
            const double Cx = lDC * cp;
            const double Cy = lDC * sp;
            const double ex = Cx - Bx;
            const double ey = Cy - By;
            const double l = std::sqrt(ex * ex + ey * ey);
            const double r = l > 0 ? (Cx * ey - Cy * ex) / l : 0.0;
            double F = 0;
            if (std::fabs(r) < kMinArm || !(l > 0))
                vanished(b, i, "arm", r, armReported);
            else
                F = tauD / r;
            const double v = r * w2[i];
            const double P = tauD * w2[i];
            out[ArmTorque][i] = tauD;
            out[ArmLength][i] = l;
            out[ArmSpeed][i] = v;
            out[ArmForce][i] = F;
            out[ArmPressure][i] = arm_.pressure(F);
            out[ArmPower][i] = P;
            out[ArmDemand][i] = arm_.demand(P, v, p_back_);
            out[ArmRecoverable][i] = P < 0 ? -P : 0.0;
        }

        // --- swing (§4.4) ----------------------------------------------------------------
        {
            const double xb = rA + Lb * c1 / 2;           // boom centre of mass
            const double xa = rA + Lb * c1 + La / 2 * cp; // arm centre of mass
            const double xE = rA + Lb * c1 + La * cp;     // grapple + payload
            const double I = box_inertia_ + mb * (rA * rA + rA * Lb * c1 + Lb * Lb * c1 * c1 / 3) +
                             ma * (La * La * cp * cp / 12 + xa * xa) + mtip * xE * xE;
            const double phid = w1[i] + w2[i];
            const double xad = -Lb * s1 * w1[i] - La / 2 * sp * phid;
            const double xEd = -Lb * s1 * w1[i] - La * sp * phid;
            const double Id = mb * (-rA * Lb * s1 - 2.0 / 3.0 * Lb * Lb * c1 * s1) * w1[i] +
                              ma * (-La * La / 6 * cp * sp * phid + 2 * xa * xad) +
                              mtip * 2 * xE * xEd;
            double Mf = 0;
            if (mu > 0) {
                const double Mk = kG * std::fabs(box_moment_ + mb * xb + ma * xa + mtip * xE);
                const double Fa = kG * (box_mass_ + mb + ma + mtip);
                Mf = mu / 2 * (4.4 * Mk + Fa * DL);
            }
            const double sgn = wS[i] > 0 ? 1.0 : (wS[i] < 0 ? -1.0 : 0.0);
            const double friction = Mf * sgn;
            const double M = I * aS[i] + Id * wS[i] + friction;
            const double P = M * wS[i];
            out[SwingInertia][i] = I;
            out[SwingTorque][i] = M;
            out[SwingFriction][i] = friction;
            out[SwingPower][i] = P;
            out[SwingDemand][i] = P > 0 ? P : 0.0;
            out[SwingRecoverable][i] = P < 0 ? -P : 0.0;
        }

        // --- drive (§4.5): F = 0 outside drive tasks ---------------------------------------
        {
            double F = 0;
            const std::int32_t task = driveTask ? driveTask[i] : -1;
            if (task >= 0) {
                const DriveTask& d = drive_[static_cast<std::size_t>(task)];
                const double m = p_.operating_mass + b.payload[i];
                const double v = xd[i];
                const double sgn = v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
                F = p_.delta * m * xdd[i] + m * kG * d.sin_g +
                    sgn * (m * kG * d.f * d.cos_g + 0.5 * kRhoAir * p_.c_dA * v * v);
            }
            const double P = F * xd[i];
            out[DriveForce][i] = F;
            out[DrivePower][i] = P;
            out[DriveDemand][i] = P >= 0 ? P / p_.eta_drive : 0.0;
            out[DriveRecoverable][i] = P < 0 ? -P * p_.eta_drive : 0.0;
        }
    }
}

ChannelSpec channel(std::string name, std::string label, std::string unit, double scale,
                    ChannelRole role, std::string actuator) {
    ChannelSpec c;
    c.name = std::move(name);
    c.label = std::move(label);
    c.unit = std::move(unit);
    c.scale = scale;
    c.role = role;
    c.actuator = std::move(actuator);
    return c;
}

void cylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                      const std::string& label, double p_max_Pa) {
    out.push_back(
        channel(id + "_torque_kNm", label + " joint torque", "kNm", 1e-3, ChannelRole::Torque, id));
    out.push_back(
        channel(id + "_cyl_length_m", label + " cylinder length", "m", 1, ChannelRole::Length, id));
    out.push_back(channel(id + "_cyl_speed_m_s", label + " cylinder speed", "m/s", 1,
                          ChannelRole::RodSpeed, id));
    out.push_back(channel(id + "_cyl_force_kN", label + " cylinder force", "kN", 1e-3,
                          ChannelRole::Force, id));
    ChannelSpec p = channel(id + "_cyl_pressure_bar", label + " cylinder pressure", "bar", 1e-5,
                            ChannelRole::Pressure, id);
    p.upper_limit = p_max_Pa;
    p.limit_name = "p_max";
    p.limit_param = "p_max_bar";
    out.push_back(p);
    out.push_back(channel(id + "_power_kW", label + " power", "kW", 1e-3, ChannelRole::Power, id));
    out.push_back(
        channel(id + "_demand_kW", label + " demand", "kW", 1e-3, ChannelRole::Demand, id));
    out.push_back(channel(id + "_recoverable_kW", label + " recoverable", "kW", 1e-3,
                          ChannelRole::Recoverable, id));
}

} // namespace

std::vector<ChannelSpec> BoomArmCrane::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    cylinderChannels(c, "boom", "Boom", params.p_max_bar * 1e5);
    cylinderChannels(c, "arm", "Arm", params.p_max_bar * 1e5);
    c.push_back(
        channel("swing_inertia_kgm2", "Swing inertia", "kg m²", 1, ChannelRole::Inertia, "swing"));
    c.push_back(
        channel("swing_torque_kNm", "Swing torque", "kNm", 1e-3, ChannelRole::Torque, "swing"));
    c.push_back(channel("swing_friction_kNm", "Slewing-ring friction", "kNm", 1e-3,
                        ChannelRole::Friction, "swing"));
    c.push_back(channel("swing_power_kW", "Swing power", "kW", 1e-3, ChannelRole::Power, "swing"));
    c.push_back(
        channel("swing_demand_kW", "Swing demand", "kW", 1e-3, ChannelRole::Demand, "swing"));
    c.push_back(channel("swing_recoverable_kW", "Swing recoverable", "kW", 1e-3,
                        ChannelRole::Recoverable, "swing"));
    c.push_back(
        channel("drive_force_kN", "Traction force", "kN", 1e-3, ChannelRole::Force, "drive"));
    c.push_back(channel("drive_power_kW", "Drive power", "kW", 1e-3, ChannelRole::Power, "drive"));
    c.push_back(
        channel("drive_demand_kW", "Drive demand", "kW", 1e-3, ChannelRole::Demand, "drive"));
    c.push_back(channel("drive_recoverable_kW", "Drive recoverable", "kW", 1e-3,
                        ChannelRole::Recoverable, "drive"));
    return c;
}

std::unique_ptr<MachineEvaluator> BoomArmCrane::prepare(const Plan& plan) const {
    return std::make_unique<BoomArmEvaluator>(params, plan);
}

} // namespace lpg
