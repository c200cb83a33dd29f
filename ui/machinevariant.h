#pragma once

// Machine-type variants of the working-task selector (machines.md §5: "<type> (crawler |
// wheeled)") mapped onto the machine's parameters: each variant of a MachineType names the
// choice parameter and the value it sets. No machine type is named here.

#include "machines/machinejson.h"

#include <string>
#include <string_view>

namespace lpg::ui {

//! The choice parameter and value a variant stands for; param −1 if the machine has none.
struct VariantChoice {
    int param = -1;    //!< index into Machine::parameterSpecs()
    std::string value; //!< the keyword to set
};

VariantChoice variantChoice(const Machine& machine, std::string_view variant);

//! True when `machine` is of type `type` and (for a non-empty variant) has that variant set.
bool isMachineVariant(const Machine& machine, const MachineType& type, std::string_view variant);

//! The machine to use when the user picks `type` (and `variant`) in the selector: the current
//! machine with the variant's choice set if it is already of that type, else the type's default
//! preset from the catalog with the variant set. machine is null if the preset is missing.
MachineRef machineRefForSelection(const MachineRef& current, const PresetCatalog& presets,
                                  const MachineType& type, std::string_view variant);

} // namespace lpg::ui
