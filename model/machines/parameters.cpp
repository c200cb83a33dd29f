#include "parameters.h"

#include "core/numberformat.h"

#include <cmath>
#include <limits>

namespace lpg {

double scaleFactor(ScaleLaw law, double k) {
    switch (law) {
    case ScaleLaw::None:
        return 1.0;
    case ScaleLaw::Mass:
        return k;
    case ScaleLaw::Length:
        return std::cbrt(k);
    case ScaleLaw::Area:
        return std::pow(k, 2.0 / 3.0);
    case ScaleLaw::Bore:
        return std::sqrt(k);
    case ScaleLaw::Inertia:
        return std::pow(k, 5.0 / 3.0);
    }
    return 1.0;
}

bool ParamSpec::accepts(double v) const {
    if (!std::isfinite(v))
        return false;
    if (min_open ? !(v > min) : !(v >= min))
        return false;
    if (max_open ? !(v < max) : !(v <= max))
        return false;
    if (integer && v != std::floor(v))
        return false;
    return true;
}

std::string ParamSpec::rangeText() const {
    std::string s = min_open || !std::isfinite(min) ? "(" : "[";
    s += std::isfinite(min) ? formatNumber(min) : "-inf";
    s += messageDecimalMark() == ',' ? "; " : ", "; // [0,5; 1] where the comma is decimal
    s += std::isfinite(max) ? formatNumber(max) : "inf";
    s += max_open || !std::isfinite(max) ? ")" : "]";
    return s;
}

} // namespace lpg

#include "machines/machinebase.h"
#include "machines/parts/binding.h"

namespace lpg::spec {

ParamSpec number(std::string_view key, std::string_view group, std::string_view label,
                 std::string_view symbol, std::string_view unit, double min, double max,
                 bool minOpen, ScaleLaw law, std::string_view help) {
    return {.key = key,
            .group = group,
            .label = label,
            .symbol = symbol,
            .unit = unit,
            .min = min,
            .max = max,
            .min_open = minOpen,
            .scale = law,
            .choices = {},
            .help = help};
}

ParamSpec length(std::string_view key, std::string_view group, std::string_view label,
                 std::string_view symbol, std::string_view help) {
    return number(key, group, label, symbol, "m", 0, 1000, true, ScaleLaw::Length, help);
}

ParamSpec coordinate(std::string_view key, std::string_view group, std::string_view label,
                     std::string_view symbol, std::string_view help) {
    return number(key, group, label, symbol, "m", -1000, 1000, false, ScaleLaw::Length, help);
}

ParamSpec mass(std::string_view key, std::string_view group, std::string_view label,
               std::string_view symbol, std::string_view help) {
    return number(key, group, label, symbol, "kg", 0, 1e7, false, ScaleLaw::Mass, help);
}

ParamSpec count(std::string_view key, std::string_view group, std::string_view label,
                std::string_view help) {
    ParamSpec s = number(key, group, label, "n", "", 1, 16, false, ScaleLaw::None, help);
    s.integer = true;
    return s;
}

ParamSpec diameter(std::string_view key, std::string_view group, std::string_view label,
                   std::string_view symbol, std::string_view help) {
    return number(key, group, label, symbol, "mm", 0, 2000, true, ScaleLaw::Bore, help);
}

namespace {

//! A Choice or Boxes parameter: no range, no unit.
ParamSpec typed(ParamType type, std::string_view key, std::string_view group,
                std::string_view label, ScaleLaw law, std::string_view help) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    ParamSpec s = number(key, group, label, "", "", -inf, inf, false, law, help);
    s.type = type;
    return s;
}

} // namespace

ParamSpec choice(std::string_view key, std::string_view group, std::string_view label,
                 std::vector<std::string_view> choices, std::string_view help) {
    ParamSpec s = typed(ParamType::Choice, key, group, label, ScaleLaw::None, help);
    s.choices = std::move(choices);
    return s;
}

ParamSpec boxes(std::string_view key, std::string_view group, std::string_view label,
                std::string_view help) {
    // masses × k, sizes and offsets × k^(1/3)
    return typed(ParamType::Boxes, key, group, label, ScaleLaw::Mass, help);
}

} // namespace lpg::spec

namespace lpg {

std::vector<ParamSpec> dofParameterSpecs(std::span<const DofInfo> dofs) {
    auto text = [](std::string t) { return parts::intern(std::move(t)); };
    std::vector<ParamSpec> s;
    for (const DofInfo& d : dofs)
        s.push_back(spec::number(text("a_max." + std::string(d.id)), "Limits",
                                 text(std::string(d.label) + " acceleration limit"), "a_max",
                                 dofUnit(d.kind, 2), 0, 1e5, false, ScaleLaw::None,
                                 "Acceleration limit of the joint for the motion profile (0 = no "
                                 "limit)."));
    for (const DofInfo& d : dofs) {
        // Angles within a turn each way; positions and speeds wide (a long drive, a PTO).
        const double range =
            d.kind == DofKind::Angle ? 360 : (d.kind == DofKind::Length ? 1e6 : 1e5);
        s.push_back(spec::number(text("default_pose." + std::string(d.id)), "Default pose", d.label,
                                 d.symbol, dofUnit(d.kind, 0), -range, range, false,
                                 d.kind == DofKind::Length ? ScaleLaw::Length : ScaleLaw::None,
                                 "Value of the joint when neither initial_pose nor a task sets "
                                 "it."));
    }
    return s;
}

} // namespace lpg
