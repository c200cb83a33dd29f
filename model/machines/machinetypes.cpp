#include "machines/machinetypes.h"

#include <array>

#include <span>

namespace lpg {

std::span<const MachineType* const> machineTypes() {
    // The one list of machine types. A new type adds its descriptor here and nowhere else.
    static const std::array types = {
        &materialHandlerType(), &forestForwarderType(), &excavatorType(),
        &wheelLoaderType(),     &tractorType(),         &forkliftType(),
    };
    return types;
}

const MachineType* findMachineType(std::string_view id) {
    for (const MachineType* t : machineTypes())
        if (t->id == id)
            return t;
    return nullptr;
}

} // namespace lpg
