#include "machines/parts/hitch.h"

namespace lpg::parts {

ParamSpec hitchRatioSpec() {
    return spec::number("hitch.i_h", "Hitch", "Hitch ratio", "i_h", "", 0, 100, true,
                        ScaleLaw::None,
                        "Lift-cylinder force per unit of the implement's weight; the rod moves at "
                        "ż/i_h.");
}

CylinderText hitchText() {
    CylinderText t;
    t.prefix = "hitch";
    t.label = "Lift";
    t.group = "Hitch";
    t.plunger = true;
    return t;
}

} // namespace lpg::parts
