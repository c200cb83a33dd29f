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

} // namespace lpg
