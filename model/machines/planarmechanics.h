#pragma once

// Building blocks shared by the machines of machines.md (shared rules S1–S6): planar vectors,
// hydraulic cylinders on a joint (S3, with the constant-arm variant), the three power channels
// of model.md §4.3, the drive force of S5, and the channel descriptions. Machine-type neutral.

#include "core/messages.h"
#include "machines/actuators.h"
#include "profile/channel.h"

#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace lpg {

class Machine;
struct SampleBlock;
struct Task;

//! A cylinder between two pins on a joint (machines.md S3).
struct PinCylinderParams {
    double n = 1;          //!< number of cylinders in parallel [-]
    double bore_mm = 0;    //!< piston diameter D [mm]
    double rod_mm = 0;     //!< rod diameter d [mm]
    double a = 0;          //!< pin distance on the proximal body from the joint [m]
    double b = 0;          //!< pin distance on the distal link from the joint [m]
    double gamma0_deg = 0; //!< included angle at q = 0 [deg]
    double s = 1;          //!< +1: extension increases the joint angle, −1: decreases it
    double l_min = 0;      //!< shortest length (stroke start) [m]
    double l_max = 0;      //!< longest length (stroke end) [m]
};

//! A constant-arm cylinder (machines.md S3: fixed ρ).
struct ConstantArmCylinderParams {
    double n = 1;              //!< number of cylinders in parallel [-]
    double bore_mm = 0;        //!< piston diameter D [mm]
    double rod_mm = 0;         //!< rod diameter d [mm]
    double rho = 0;            //!< signed moment arm ρ, v = ρ·q̇ [m]
    double l_min = 0;          //!< shortest length [m]
    double l_max = 0;          //!< longest length [m]
    double q_at_l_min_deg = 0; //!< joint angle at which the cylinder is shortest [deg]
};

} // namespace lpg

namespace lpg::planar {

constexpr double kG = 9.81;     //!< [m/s²] (model.md: g = 9.81)
constexpr double kRhoAir = 1.2; //!< [kg/m³] (model.md §4.5)
constexpr double kDeg = std::numbers::pi / 180;

//! The payload as a state that tasks change (S6): a plan `load` sets it, digging adds to it,
//! a dump ramps it to zero. The evaluator carries it from block to block (sequential()).
struct PayloadState {
    double mass = 0;      //!< current payload [kg]
    double plan_mass = 0; //!< the plan's payload at the previous sample [kg]
    bool started = false; //!< false until the first sample

    //! Takes the plan's payload at a sample: a change (a task with `load`) sets the state.
    void follow(double plan) {
        if (!started || plan != plan_mass)
            mass = plan;
        plan_mass = plan;
        started = true;
    }
};

//! The run of a task that changes the payload with its progress (a dig, a breakout, a dump):
//! the payload when the run started and the payload the task ends with. A new run starts when
//! the governing task changes or its progress falls back (the next copy of a repeated task).
//! A run that ends sets its final payload, also when the task's end falls between two samples.
struct TaskRun {
    int task = -1;         //!< task of the run, -1 = none
    double from = 0;       //!< payload at its start [kg]
    double progress = 0;   //!< progress at the previous sample [-]
    double final_mass = 0; //!< payload at the task's end, set by the caller every sample [kg]

    //! The payload at the start of the run of task `t` at progress `p` (`mass` = the current
    //! payload; a previous run is completed first).
    double start(int t, double p, double& mass) {
        if (t != task || p < progress - 1e-12) {
            end(mass);
            task = t;
            from = mass;
        }
        progress = p;
        return from;
    }
    //! No run governs this sample: a run that was active completes.
    void end(double& mass) {
        if (task >= 0)
            mass = final_mass;
        task = -1;
    }
};

struct Vec2 {
    double x = 0; //!< [m | m/s | N]
    double y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) {
    return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
    return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(double s, Vec2 a) {
    return {s * a.x, s * a.y};
}
//! z component of a × b.
inline double cross(Vec2 a, Vec2 b) {
    return a.x * b.y - a.y * b.x;
}
//! u(α) = (cos α, sin α).
inline Vec2 u(double a) {
    return {std::cos(a), std::sin(a)};
}
//! n(α) = (−sin α, cos α): the velocity direction of a point on a link at angle α.
inline Vec2 n(double a) {
    return {-std::sin(a), std::cos(a)};
}

//! S2: moment about joint J of a force F acting at the tool point T,
//! M_J = (x_T − x_J)·F_y − (y_T − y_J)·F_x.
inline double forceMoment(Vec2 T, Vec2 J, Vec2 F) {
    return cross(T - J, F);
}

//! n cylinders of bore D and rod d acting in parallel (model.md §4.3).
using CylinderAreas = HydraulicCylinder;

//! S3: a cylinder between a pin at distance a on the proximal body and one at distance b on
//! the distal link, included angle γ = γ₀ + s·q.
struct JointCylinder {
    double a = 0;      //!< [m]
    double b = 0;      //!< [m]
    double gamma0 = 0; //!< [rad]
    double s = 1;      //!< +1 when extension increases q, −1 otherwise

    //! Length l = √(a² + b² − 2ab·cos γ) and signed moment arm ρ = s·a·b·sin γ / l at q [rad].
    void evaluate(double q, double& l, double& rho) const {
        const double g = gamma0 + s * q;
        l = std::sqrt(a * a + b * b - 2 * a * b * std::cos(g));
        rho = l > 0 ? s * a * b * std::sin(g) / l : 0.0;
    }
};

//! A constant-arm cylinder: v = ρ·q̇, l = l_min + ρ·(q − q_lmin).
struct ConstantArmCylinder {
    double rho = 0;    //!< signed moment arm [m]
    double l_min = 0;  //!< shortest length [m]
    double q_lmin = 0; //!< joint angle at l_min [rad]
    double length(double q) const { return l_min + rho * (q - q_lmin); }
};

//! One sample of a cylinder actuator: joint torque, rod kinematics, force, pressure, powers.
struct CylinderSample {
    double torque = 0, length = 0, speed = 0, force = 0, pressure = 0, power = 0, demand = 0,
           recoverable = 0;
};

//! Fills a cylinder sample from the joint torque τ, the moment arm ρ, the joint rate q̇ and
//! the length: v = ρ·q̇, F = τ/ρ (0 if ρ vanishes), P = τ·q̇ (= F·v).
inline CylinderSample cylinderSample(double tau, double rho, double qd, double length,
                                     const CylinderAreas& areas, double p_back,
                                     double min_arm = 1e-5) {
    CylinderSample c;
    c.torque = tau;
    c.length = length;
    c.speed = rho * qd;
    c.force = std::fabs(rho) >= min_arm ? tau / rho : 0.0;
    c.pressure = areas.pressure(c.force);
    c.power = tau * qd;
    c.demand = areas.demand(c.power, c.speed, p_back);
    c.recoverable = c.power < 0 ? -c.power : 0.0;
    return c;
}

//! Collects the samples of a block where a cylinder's moment arm vanished and reports the
//! first of them, with the count, as an EvalEvent (error "mechanics.moment_arm").
struct VanishedArm {
    const char* actuator;  //!< "boom", "lift" …
    double min_arm = 1e-5; //!< a moment arm below this counts as vanished [m]
    std::size_t count = 0; //!< samples affected
    std::size_t first = 0; //!< first of them (index in the block)
    double value = 0;      //!< its moment arm [m]
    void check(std::size_t i, double rho) {
        if (std::fabs(rho) >= min_arm)
            return;
        if (count++ == 0) {
            first = i;
            value = rho;
        }
    }
    void report(const SampleBlock& b) const;
};

//! Warns (once, in the block at t = 0) that a plan asked for "dynamics": "rigid_body" on a
//! machine whose torques are quasi-static only.
void reportQuasiStaticOnly(const SampleBlock& b, std::string_view machineName);

//! Settings of one drive task (S5).
struct DriveSettings {
    double f = 0;     //!< rolling resistance [-]
    double sin_a = 0; //!< sin α of the grade
    double cos_a = 1; //!< cos α
};

//! S5: F = δ·m·ẍ + sgn(ẋ)·[f·m·g·cos α + ½·ρ_air·c_dA·ẋ²] + m·g·sin α + F_proc.
inline double driveForce(const DriveSettings& d, double m, double delta, double c_dA, double v,
                         double a, double F_proc) {
    const double sgn = v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
    return delta * m * a + sgn * (d.f * m * kG * d.cos_a + 0.5 * kRhoAir * c_dA * v * v) +
           m * kG * d.sin_a + F_proc;
}

//! The eight channels of a cylinder actuator `id` in model.md §8 order (torque, length, speed,
//! force, pressure, power, demand, recoverable). The pressure channel carries the p_max limit
//! and the length channel the stroke [l_min, l_max]; `prefix` is the parameter group of the
//! stroke keys ("boom_cylinder").
inline void cylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                             const std::string& label, double p_max_Pa, double l_min, double l_max,
                             const std::string& prefix) {
    CylinderChannels what;
    what.p_max_Pa = p_max_Pa;
    what.l_min = l_min;
    what.l_max = l_max;
    what.stroke_param = prefix + ".l_max";
    appendCylinderChannels(out, id, label, what);
}

//! Writes a cylinder sample into eight consecutive channels starting at `first`.
inline void writeCylinder(double* const* out, std::size_t first, std::size_t i,
                          const CylinderSample& c) {
    out[first + 0][i] = c.torque;
    out[first + 1][i] = c.length;
    out[first + 2][i] = c.speed;
    out[first + 3][i] = c.force;
    out[first + 4][i] = c.pressure;
    out[first + 5][i] = c.power;
    out[first + 6][i] = c.demand;
    out[first + 7][i] = c.recoverable;
}

//! The four drive channels (force, power, demand, recoverable).
inline void driveChannels(std::vector<ChannelSpec>& out) {
    appendDriveChannels(out);
}

//! Writes the drive channels from the traction force and speed: P = F·ẋ, demand = P/η for
//! P ≥ 0, recoverable = −P·η for P < 0 (model.md §4.5).
inline void writeDrive(double* const* out, std::size_t first, std::size_t i, double F, double v,
                       double eta) {
    const double P = F * v;
    out[first + 0][i] = F;
    out[first + 1][i] = P;
    out[first + 2][i] = P >= 0 ? P / eta : 0.0;
    out[first + 3][i] = P < 0 ? -P * eta : 0.0;
}

// --- validation helpers (messages name the machine and the parameter key) ------------------

//! Adds the error "machine NAME: TEXT" for parameter `key`.
void machineError(const Machine& m, Messages& out, const std::string& key, const std::string& text);
//! rod < bore, l_min < l_max, s = ±1.
void checkPinCylinder(const Machine& m, Messages& out, const std::string& prefix,
                      const PinCylinderParams& c);
//! rod < bore, l_min < l_max, ρ ≠ 0.
void checkConstantArmCylinder(const Machine& m, Messages& out, const std::string& prefix,
                              const ConstantArmCylinderParams& c);

//! Adds a message "task N (name): TEXT" about `field`.
void taskMessage(Messages& out, Severity s, const Task& t, int index, const std::string& field,
                 const std::string& text, const char* code);

} // namespace lpg::planar
