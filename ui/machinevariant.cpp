#include "machinevariant.h"

#include <algorithm>
#include <array>
#include <utility>

namespace lpg::ui {

namespace {
//! Words a variant may use for a parameter keyword (both directions are tried).
constexpr std::array<std::pair<std::string_view, std::string_view>, 3> kSynonyms = {{
    {"crawler", "tracks"},
    {"tracked", "tracks"},
    {"wheeled", "wheels"},
}};

bool offers(const ParamSpec& spec, std::string_view word) {
    return std::find(spec.choices.begin(), spec.choices.end(), word) != spec.choices.end();
}
} // namespace

VariantChoice variantChoice(const Machine& machine, std::string_view variant) {
    if (variant.empty())
        return {};
    const auto specs = machine.parameterSpecs();
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t i = 0; i < specs.size(); ++i) {
            const ParamSpec& s = specs[i];
            if (s.type != ParamType::Choice)
                continue;
            if (pass == 0 && offers(s, variant))
                return {static_cast<int>(i), std::string(variant)};
            if (pass == 1)
                for (const auto& [a, b] : kSynonyms) {
                    if (a == variant && offers(s, b))
                        return {static_cast<int>(i), std::string(b)};
                    if (b == variant && offers(s, a))
                        return {static_cast<int>(i), std::string(a)};
                }
        }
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
