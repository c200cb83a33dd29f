#pragma once

// Parameter descriptions shared by every machine type: what the JSON key is, its unit and
// physical range, how it scales with operating mass (model.md §5), and where the machine
// editor shows it. Machine types keep their values in typed structs and bind each member to
// one ParamSpec (see MachineBase).

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace lpg {

//! How a parameter changes when a machine is scaled to k = m / m_ref (model.md §5).
enum class ScaleLaw {
    None,   //!< unchanged (speeds, efficiencies, pressures, friction coefficients, counts)
    Mass,   //!< × k
    Length, //!< × k^(1/3)
    Area,   //!< × k^(2/3)
    Bore,   //!< × k^(1/2): cylinder bores and rods, so that pressures stay unchanged
    Inertia //!< × k^(5/3): moments of inertia (mass × length²) and what must grow with them
};

double scaleFactor(ScaleLaw law, double k);

enum class ParamType {
    Number, //!< a finite real number
    Choice, //!< one of a few keywords
    Boxes   //!< a list of rigid upper-carriage blocks
};

//! A rigid block of the upper carriage (model.md §4.4).
struct Box {
    std::string name;  //!< e.g. "counterweight"
    double mass = 0;   //!< [kg]
    double length = 0; //!< extent along the boom direction [m]
    double width = 0;  //!< extent across [m]
    double d = 0;      //!< signed offset of its centre from the slew axis, negative = behind [m]
    friend bool operator==(const Box&, const Box&) = default;
};

//! Description of one machine parameter.
struct ParamSpec {
    std::string_view key; //!< JSON path, nested objects joined by '.', e.g. "boom_cylinder.bore_mm"
    std::string_view group;  //!< editor group: Geometry, Masses, Cylinders, Upper carriage, Swing,
                             //!< Drive, Limits, Pose
    std::string_view label;  //!< short English label (translated by the UI)
    std::string_view symbol; //!< symbol in model.md / the paper, e.g. "L_b", "D_L"
    std::string_view unit;   //!< display unit, "" for dimensionless
    ParamType type = ParamType::Number;
    double min = -std::numeric_limits<double>::infinity(); //!< lower bound of the valid range
    double max = std::numeric_limits<double>::infinity();  //!< upper bound
    bool min_open = false; //!< the lower bound itself is invalid (e.g. lengths > 0)
    bool max_open = false; //!< the upper bound itself is invalid
    bool integer = false;  //!< only whole numbers (cylinder count)
    ScaleLaw scale = ScaleLaw::None;
    std::vector<std::string_view> choices; //!< keywords of a Choice parameter
    std::string_view help; //!< one sentence: meaning, with the paper's symbol where it has one

    //! True when `v` is in the valid range.
    bool accepts(double v) const;
    //! "in (0, inf)", "in [0, 1]" … for messages.
    std::string rangeText() const;
};

} // namespace lpg
