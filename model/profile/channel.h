#pragma once

#include <limits>
#include <string>

namespace lpg {

//! What a channel means; generic code (totals, summary, charts) dispatches on it.
enum class ChannelRole {
    Time,             //!< sample time [s]
    Position,         //!< DOF value [rad | m | rad/s]
    Velocity,         //!< DOF rate
    Acceleration,     //!< DOF acceleration
    Payload,          //!< payload at the tool [kg]
    Torque,           //!< joint or motor torque [N m]
    Length,           //!< cylinder length [m]
    RodSpeed,         //!< cylinder rod speed [m/s]
    Force,            //!< actuator force [N]
    Pressure,         //!< cylinder pressure [Pa]
    Inertia,          //!< moment of inertia [kg m²]
    Friction,         //!< friction torque [N m]
    Power,            //!< signed mechanical power [W]
    Demand,           //!< power the supply must deliver [W]
    Recoverable,      //!< power an energy-recovery system could take back [W]
    TotalDemand,      //!< sum of all demands [W]
    TotalRecoverable, //!< sum of all recoverable powers [W]
    Energy,           //!< cumulative energy [J]
    Other
};

//! A range a channel should stay in (the plan check warns outside it).
struct ChannelLimit {
    double lower = -std::numeric_limits<double>::infinity(); //!< SI
    double upper = std::numeric_limits<double>::infinity();  //!< SI
    bool absolute = false; //!< compare |value| with upper (a torque limit in both directions)
    std::string name;      //!< for messages, e.g. "p_max", "the stroke", "the swing torque limit"
    std::string param;     //!< machine parameter key behind it, e.g. "p_max_bar"
    bool active() const {
        return lower > -std::numeric_limits<double>::infinity() ||
               upper < std::numeric_limits<double>::infinity();
    }
    bool violated(double v) const {
        return absolute ? (v > upper || v < -upper) : (v > upper || v < lower);
    }
};

//! Description of one column of a profile. Values are stored in SI units; `scale` converts
//! them to the CSV/display unit (CSV value = stored value × scale).
struct ChannelSpec {
    std::string name;   //!< CSV column name with unit, e.g. "boom_cyl_force_kN" (model.md §8)
    std::string label;  //!< English label for charts, e.g. "Boom cylinder force"
    std::string unit;   //!< display unit, e.g. "kN"
    double scale = 1.0; //!< display value = SI value × scale
    ChannelRole role = ChannelRole::Other;
    std::string actuator; //!< actuator id ("boom", "arm", "swing", "drive"), empty if none
    std::string dof;      //!< DOF id for kinematic channels, empty otherwise
    //! The plan check warns when the value leaves this range (SI).
    ChannelLimit limit;
};

//! What an actuator is, for the consumers of its port (powertrain, charts).
enum class ActuatorKind {
    Cylinder, //!< hydraulic cylinder(s): rod speed, force, pressure, chamber areas
    Rotary,   //!< hydraulic motor on a joint (swing): joint speed and torque
    Traction, //!< travel drive: travel speed and traction force
    Pto       //!< power take-off shaft: shaft speed and torque
};

//! One actuator of a machine in the form every consumer reads the same way (the seam the
//! powertrain of powertrain.md §1.1 uses; the GUI pairs actuators and joints by it). The
//! per-sample state lives in the profile's channels, named here.
struct ActuatorPort {
    std::string id;    //!< actuator id, as ChannelSpec::actuator ("boom", "swing", "drive")
    std::string label; //!< English label ("Boom")
    ActuatorKind kind = ActuatorKind::Cylinder;
    std::string dof;            //!< id of the DOF it moves ("travel" for the drive), "" = none
    int colour = 0;             //!< colour index: its position among the machine's actuators
    double A_p = 0;             //!< cylinder: piston-side area of all cylinders [m²]
    double A_a = 0;             //!< cylinder: annulus area [m²]; 0 for a single-acting plunger
    bool single_acting = false; //!< cylinder: a plunger (rod 0), one chamber of area A_p
    double D_eff = 0;  //!< rotary: displacement per radian of the joint [m³/rad], 0 = none
    double p_back = 0; //!< hydraulic: pressure held in the filling chamber [Pa]
    // Channels of the profile with the per-sample state ("" = the machine has none).
    std::string speed;       //!< rod speed [m/s] | joint or shaft speed [rad/s] | travel [m/s]
    std::string effort;      //!< force [N] | torque [N m]
    std::string pressure;    //!< cylinder pressure at the loaded chamber [Pa]
    std::string power;       //!< signed mechanical power [W]
    std::string demand;      //!< demand [W]
    std::string recoverable; //!< recoverable power [W]
};

} // namespace lpg
