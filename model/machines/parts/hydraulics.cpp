#include "machines/parts/hydraulics.h"

namespace lpg::parts {

ParamSpec backPressureSpec() {
    return spec::number("p_back_bar", "Limits", "Back pressure while lowering", "p_back", "bar", 0,
                        1000, false, ScaleLaw::None,
                        "Pressure held in the filling chamber (or at the swing motor) while a "
                        "load drives the actuator (paper: 2.5 bar).");
}

ParamSpec reliefPressureSpec() {
    return spec::number("p_max_bar", "Limits", "Maximum pressure", "p_max", "bar", 0, 2000, false,
                        ScaleLaw::None,
                        "Relief pressure; the plan check warns above it (0 = no check).");
}

} // namespace lpg::parts
