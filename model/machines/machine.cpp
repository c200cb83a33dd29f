#include "machine.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/text.h"

#include <cmath>
#include <numbers>

namespace lpg {

double dofToSI(DofKind kind) {
    switch (kind) {
    case DofKind::Angle:
        return std::numbers::pi / 180.0;
    case DofKind::Length:
        return 1.0;
    case DofKind::Speed:
        return std::numbers::pi / 30.0;
    }
    return 1.0;
}

namespace {

//! Unit of a DOF's value, rate and acceleration: as shown, and as spelled in CSV names.
std::string_view dofUnitText(DofKind kind, int derivative, bool csv) {
    static constexpr std::string_view units[3][2][3] = {
        {{"deg", "deg/s", "deg/s²"}, {"deg", "deg_s", "deg_s2"}},
        {{"m", "m/s", "m/s²"}, {"m", "m_s", "m_s2"}},
        {{"rpm", "rpm/s", "rpm/s²"}, {"rpm", "rpm_s", "rpm_s2"}},
    };
    const int d = derivative < 0 ? 0 : (derivative > 2 ? 2 : derivative);
    return units[static_cast<int>(kind)][csv ? 1 : 0][d];
}

} // namespace

std::string_view dofUnit(DofKind kind, int derivative) {
    return dofUnitText(kind, derivative, false);
}

std::string_view dofCsvUnit(DofKind kind, int derivative) {
    return dofUnitText(kind, derivative, true);
}

std::string_view categoryName(Category c) {
    switch (c) {
    case Category::Construction:
        return "Construction";
    case Category::Industry:
        return "Industry";
    case Category::Forestry:
        return "Forestry";
    case Category::Agriculture:
        return "Agriculture";
    }
    return {};
}

const TaskKind* Machine::findTaskKind(std::string_view name) const {
    for (const TaskKind& k : taskKinds()) {
        if (k.name == name)
            return &k;
        for (const auto& a : k.aliases)
            if (a == name)
                return &k;
    }
    return nullptr;
}

int Machine::findDof(std::string_view id) const {
    const auto d = dofs();
    for (std::size_t i = 0; i < d.size(); ++i)
        if (d[i].id == id)
            return static_cast<int>(i);
    return -1;
}

int Machine::findParameter(std::string_view key) const {
    const auto specs = parameterSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i)
        if (specs[i].key == key)
            return static_cast<int>(i);
    return -1;
}

std::vector<ActuatorPort> Machine::actuators() const {
    std::vector<ActuatorPort> ports = actuatorPorts();
    for (std::size_t i = 0; i < ports.size(); ++i)
        ports[i].colour = static_cast<int>(i);
    return ports;
}

void Machine::validate(Messages& out) const {
    const auto specs = parameterSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const ParamSpec& s = specs[i];
        const std::string field = "machine." + std::string(s.key);
        if (s.type == ParamType::Number) {
            const double v = number(i);
            if (!s.accepts(v)) {
                out.add(
                    {Severity::Error,
                     substitute(translate("Machine", "machine %1: \"%2\" must be %3 %4, got %5"),
                                {id.empty() ? name : id, s.key,
                                 s.integer ? translate("Machine", "a whole number in")
                                           : translate("Machine", "in"),
                                 s.rangeText(), formatNumber(v)}),
                     -1, field, std::nullopt, "machine.range"});
            }
        } else if (s.type == ParamType::Choice) {
            const std::string c = choice(i);
            bool ok = false;
            std::string list;
            for (const auto& ch : s.choices) {
                ok = ok || ch == c;
                list += (list.empty() ? "" : ", ") + std::string(ch);
            }
            if (!ok)
                out.add({Severity::Error,
                         substitute(translate("Machine",
                                              "machine %1: \"%2\" must be one of %3, got \"%4\""),
                                    {id.empty() ? name : id, s.key, list, c}),
                         -1, field, std::nullopt, "machine.choice"});
        } else {
            const auto list = boxes(i);
            for (std::size_t b = 0; b < list.size(); ++b) {
                const Box& box = list[b];
                auto bad = [&](std::string_view member, double v, bool positive) {
                    out.add(
                        {Severity::Error,
                         substitute(
                             translate("Machine",
                                       "machine %1: %2 %3 (\"%4\"): \"%5\" must be %6, got %7"),
                             {id.empty() ? name : id, s.key, std::to_string(b + 1), box.name,
                              member,
                              positive ? translate("Machine", "> 0") : translate("Machine", ">= 0"),
                              formatNumber(v)}),
                         -1, field, std::nullopt, "machine.range"});
                };
                if (!(std::isfinite(box.mass) && box.mass >= 0))
                    bad("mass", box.mass, false);
                if (!(std::isfinite(box.length) && box.length > 0))
                    bad("length", box.length, true);
                if (!(std::isfinite(box.width) && box.width > 0))
                    bad("width", box.width, true);
                if (!std::isfinite(box.d))
                    out.add(
                        {Severity::Error,
                         substitute(
                             translate("Machine",
                                       "machine %1: %2 %3 (\"%4\"): \"d\" must be finite, got %5"),
                             {id.empty() ? name : id, s.key, std::to_string(b + 1), box.name,
                              formatNumber(box.d)}),
                         -1, field, std::nullopt, "machine.range"});
            }
        }
    }
    validateExtra(out);
}

void Machine::validateExtra(Messages&) const {}

} // namespace lpg
