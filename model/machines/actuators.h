#pragma once

// Small building blocks machine types share: channel descriptions, a hydraulic cylinder's areas
// and power channels (model.md §4.3), typed access to a task's extra params, and recording a
// plan-check event at the first sample where a condition holds.

#include "machines/machine.h"

#include <optional>
#include <string>
#include <string_view>

namespace lpg {

struct Task;

//! A channel description (values SI, display = value × scale).
ChannelSpec makeChannel(std::string name, std::string label, std::string unit, double scale,
                        ChannelRole role, std::string actuator);

//! Hydraulic cylinder(s) acting in parallel (model.md §4.3). A plunger (single-acting ram) has
//! rod 0, so its "annulus" is its one chamber.
struct HydraulicCylinder {
    double A_piston = 0;  //!< n·π·D²/4 [m²]
    double A_annulus = 0; //!< n·π·(D² − d²)/4 [m²]

    HydraulicCylinder() = default;
    HydraulicCylinder(double n, double bore_mm, double rod_mm);
    //! F/A_piston when pushing, |F|/A_annulus when pulling [Pa].
    double pressure(double F) const { return F >= 0 ? F / A_piston : -F / A_annulus; }
    //! P when P ≥ 0, else the lowering case p_back·A_fill·|v| (A_fill by the rod's direction).
    double demand(double P, double v, double p_back) const {
        if (P >= 0)
            return P;
        return p_back * (v > 0 ? A_piston : A_annulus) * (v < 0 ? -v : v);
    }
};

//! Which channels a cylinder actuator writes, and their plan-check limits.
struct CylinderChannels {
    bool torque = true;       //!< joint torque (a plunger on a chain has none)
    bool length = true;       //!< cylinder length
    double p_max_Pa = 0;      //!< pressure limit, 0 = none
    double l_min = 0;         //!< stroke [m]; l_min = l_max = 0: no stroke check
    double l_max = 0;         //!< [m]
    std::string stroke_param; //!< parameter key of the stroke, e.g. "boom_cylinder.l_max"
};

//! Appends the channels of a cylinder actuator `id` in model.md §8 order: torque, length, rod
//! speed, force, pressure, power, demand, recoverable (as `what` selects).
void appendCylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                            const std::string& label, const CylinderChannels& what);

//! Shorthand: [torque,] rod speed, force, pressure, power, demand, recoverable — no length.
inline void appendCylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                                   const std::string& label, bool withTorque, double p_max_Pa) {
    CylinderChannels what;
    what.torque = withTorque;
    what.length = false;
    what.p_max_Pa = p_max_Pa;
    appendCylinderChannels(out, id, label, what);
}

//! The four channels of a travel drive (model.md §4.5): force, power, demand, recoverable.
void appendDriveChannels(std::vector<ChannelSpec>& out);

//! Rolling resistance of a named surface (model.md §4.5), or −1 for an unknown name.
double surfaceRollingResistance(const std::string& surface);

//! The drive tasks' "grade_percent" parameter: slope along +x, −100 … 100 %.
TaskParamSpec gradeParam();
//! The drive tasks' "rolling_resistance" parameter (f, 0 … 1) with its help text (which names
//! what it overrides on that machine).
TaskParamSpec rollingResistanceParam(std::string_view help);

//! The plan-check error for samples where a cylinder's moment arm vanished.
EvalEvent vanishedArmEvent(const char* actuator, double time_s, double arm_m, std::size_t count);

//! A number / string of a task's extra params, if present with that type.
std::optional<double> taskNumber(const Task& task, std::string_view key);
std::optional<std::string> taskString(const Task& task, std::string_view key);
std::optional<bool> taskBool(const Task& task, std::string_view key);

//! Records one event for the samples of a block where `hit(i)` is true: the first such
//! sample's time and value(i), the count of such samples. Does nothing without hits.
template <class Hit, class Value, class Text>
void recordFirst(const SampleBlock& b, Severity severity, const char* code, const char* actuator,
                 Hit hit, Value value, Text text) {
    if (!b.events)
        return;
    std::size_t count = 0;
    std::size_t first = 0;
    for (std::size_t i = 0; i < b.size; ++i)
        if (hit(i)) {
            if (count == 0)
                first = i;
            ++count;
        }
    if (count == 0)
        return;
    EvalEvent e;
    e.severity = severity;
    e.code = code;
    e.actuator = actuator;
    e.time_s = b.time[first];
    e.value = value(first);
    e.count = count;
    e.text = text(first);
    b.events->push_back(std::move(e));
}

//! sgn(x) with sgn(0) = 0.
inline double signum(double x) {
    return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0);
}

} // namespace lpg
