#include "actuatorcolours.h"

#include <algorithm>

namespace lpg::ui {

namespace {
bool contains(const std::vector<std::string>& v, std::string_view s) {
    return std::find(v.begin(), v.end(), s) != v.end();
}
} // namespace

const std::vector<QColor>& ActuatorColours::seriesColours() {
    // Mid-luminance hues (relative luminance about 0.15–0.35): dark enough for thin lines on
    // white, light enough on a dark window colour; distinguishable with the common colour
    // vision deficiencies as far as eight hues allow (Okabe–Ito inspired).
    static const std::vector<QColor> colours = {
        QColor(0x2f, 0x80, 0xed), // blue
        QColor(0xe6, 0x7e, 0x00), // orange
        QColor(0x1f, 0xa8, 0x5a), // green
        QColor(0xd6, 0x33, 0x84), // magenta
        QColor(0x8e, 0x5c, 0xf6), // violet
        QColor(0x0b, 0xa5, 0xb5), // teal
        QColor(0xb5, 0x8b, 0x00), // ochre
        QColor(0xe0, 0x3e, 0x2d), // red
    };
    return colours;
}

ActuatorColours::ActuatorColours(const ChannelLayout& layout) {
    // The actuators in the machine's order (their colour index), each paired with the DOF it
    // moves; then the DOFs that no actuator moves.
    for (const ActuatorPort& a : layout.actuators) {
        keys_.push_back(a.id);
        if (!a.dof.empty() && a.dof != a.id)
            dofToActuator_.emplace_back(a.dof, a.id);
    }
    for (const ChannelSpec& s : layout.specs)
        if (s.role == ChannelRole::Position && !s.dof.empty() && !contains(keys_, s.dof) &&
            actuatorOfDof(s.dof) == s.dof)
            keys_.push_back(s.dof);
}

std::string ActuatorColours::actuatorOfDof(std::string_view dof) const {
    for (const auto& [d, a] : dofToActuator_)
        if (d == dof)
            return a;
    return std::string(dof);
}

QColor ActuatorColours::colour(std::string_view key, const QPalette& palette) const {
    const auto it = std::find(keys_.begin(), keys_.end(), key);
    if (key.empty() || it == keys_.end())
        return totalColour(palette);
    const auto& colours = seriesColours();
    return colours[static_cast<std::size_t>(it - keys_.begin()) % colours.size()];
}

QColor ActuatorColours::totalColour(const QPalette& palette) {
    return palette.color(QPalette::WindowText);
}

} // namespace lpg::ui
