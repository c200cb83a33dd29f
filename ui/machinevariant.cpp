#include "machinevariant.h"

namespace lpg::ui {

VariantChoice variantChoice(const Machine& machine, std::string_view variant) {
    if (variant.empty())
        return {};
    // The machine type says which choice parameter and value each of its variants sets.
    for (const MachineVariant& v : machine.type().variants)
        if (v.name == variant && !v.param.empty()) {
            const int param = machine.findParameter(v.param);
            if (param >= 0)
                return {param, std::string(v.value)};
        }
    return {};
}

bool isMachineVariant(const Machine& machine, const MachineType& type, std::string_view variant) {
    if (machine.type().id != type.id)
        return false;
    const VariantChoice c = variantChoice(machine, variant);
    return c.param < 0 || machine.choice(static_cast<std::size_t>(c.param)) == c.value;
}

MachineRef machineRefForSelection(const MachineRef& current, const PresetCatalog& presets,
                                  const MachineType& type, std::string_view variant) {
    MachineRef ref;
    if (current.machine && current.machine->type().id == type.id) {
        ref = current;
    } else {
        ref.preset = std::string(type.default_preset);
        ref.base = presets.find(type.default_preset);
        ref.machine = ref.base;
        if (!ref.machine)
            return ref;
    }
    const VariantChoice c = variantChoice(*ref.machine, variant);
    if (c.param >= 0 && ref.machine->choice(static_cast<std::size_t>(c.param)) != c.value) {
        std::unique_ptr<Machine> edited = ref.machine->clone();
        edited->setChoice(static_cast<std::size_t>(c.param), c.value);
        ref.machine = std::shared_ptr<const Machine>(std::move(edited));
    }
    return ref;
}

} // namespace lpg::ui
