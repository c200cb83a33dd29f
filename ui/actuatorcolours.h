#pragma once

// One colour per actuator, the same in every chart and in the pose view. Keys are the core's
// actuator ids (ChannelSpec::actuator, PoseShape::actuator); a DOF is drawn in the colour of
// the actuator that moves it. Nothing here names a machine type: the keys come from the
// machine's channel layout.

#include "profile/profile.h"

#include <QColor>
#include <QPalette>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lpg::ui {

class ActuatorColours {
public:
    ActuatorColours() = default;
    //! Keys in the order of the machine's actuator ports (ChannelLayout::actuators), then the
    //! DOFs (Position channels) that no actuator moves.
    explicit ActuatorColours(const ChannelLayout& layout);

    //! Colour of an actuator id (or of a DOF via actuatorOfDof()); the palette's text colour
    //! for "" or an unknown key.
    QColor colour(std::string_view key, const QPalette& palette) const;
    //! Colour of the plan totals (the palette's text colour: black on light, white on dark).
    static QColor totalColour(const QPalette& palette);

    //! The colour key of a DOF: the actuator whose port says it moves the DOF (the drive moves
    //! travel); otherwise the DOF id itself.
    std::string actuatorOfDof(std::string_view dof) const;

    const std::vector<std::string>& keys() const { return keys_; }

    //! The fixed series colours, chosen to read on light and on dark backgrounds.
    static const std::vector<QColor>& seriesColours();

private:
    std::vector<std::string> keys_;
    std::vector<std::pair<std::string, std::string>> dofToActuator_;
};

} // namespace lpg::ui
