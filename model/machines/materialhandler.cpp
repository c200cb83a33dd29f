// Material handler (Atlas 350 MH class): boom–arm crane with a direct arm cylinder, upper
// carriage with counterweight, slewing-ring friction, wheeled or crawler undercarriage.
// Mechanics: boomarmcrane.cpp; preset: resources/machines/material_handler_35t.json.

#include "machines/boomarmcrane.h"
#include "machines/machinetypes.h"

namespace lpg {

const MachineType& materialHandlerType() {
    static const MachineType type{
        "material_handler",
        "Material handler",
        Category::Construction,
        {{"crawler", "undercarriage", "tracks"}, {"wheeled", "undercarriage", "wheels"}},
        "material_handler_35t",
        []() -> std::unique_ptr<Machine> {
            return std::make_unique<BoomArmCrane>(materialHandlerType());
        }};
    return type;
}

} // namespace lpg
