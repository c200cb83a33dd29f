// Forest forwarder: its loader crane with a lever-type arm cylinder (paper Eq. 33–37), no
// upper-carriage boxes and no bearing friction (as in the paper), plus the travel drive.
// Mechanics: boomarmcrane.cpp; preset: resources/machines/forest_forwarder_crane.json.

#include "machines/boomarmcrane.h"
#include "machines/machinetypes.h"

namespace lpg {

const MachineType& forestForwarderType() {
    static const MachineType type{"forest_forwarder",
                                  "Forest forwarder",
                                  Category::Forestry,
                                  {},
                                  "forest_forwarder_crane",
                                  []() -> std::unique_ptr<Machine> {
                                      return std::make_unique<BoomArmCrane>(forestForwarderType());
                                  }};
    return type;
}

} // namespace lpg
