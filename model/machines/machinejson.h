#pragma once

// Machine parameter sets <-> JSON (model.md §6 keys), presets, overrides and scaling.

#include "machines/machine.h"
#include "json/jsonvalue.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lpg {

class Messages;

//! The machine as a JSON object: "type", "id", "name", then every parameter, nested by key path.
json::Value machineToJson(const Machine& machine);

//! Reads a complete machine object. Every parameter must be present; unknown keys, wrong types
//! and out-of-range values are errors naming the key (prefixed by `context`, e.g. "machine").
//! Returns nullptr when there were errors.
std::unique_ptr<Machine> machineFromJson(const json::Value& value, Messages& messages,
                                         const std::string& context = "machine");

//! Scales a machine to a new operating mass (model.md §5): k = mass / m_ref.
std::unique_ptr<Machine> scaleMachine(const Machine& reference, double operatingMass);

//! The machine presets available to plans, keyed by their "id".
class PresetCatalog {
public:
    //! Adds a preset (a complete machine object). Returns false (and adds messages) if invalid.
    bool add(const json::Value& preset, Messages& messages, const std::string& source = {});
    const json::Value* findJson(std::string_view id) const;
    std::shared_ptr<const Machine> find(std::string_view id) const;
    std::vector<std::string> ids() const;
    //! Ids of the presets of one machine type.
    std::vector<std::string> idsOfType(std::string_view typeId) const;
    bool empty() const { return entries_.empty(); }

private:
    struct Entry {
        std::string id;
        json::Value json;
        std::shared_ptr<const Machine> machine;
    };
    std::vector<Entry> entries_;
};

//! A plan's machine: a preset (optionally scaled), with overrides, or an inline machine.
struct MachineRef {
    std::string preset;                  //!< preset id; empty for an inline machine
    std::optional<double> scale_to_mass; //!< operating mass to scale the preset to [kg]
    std::shared_ptr<const Machine>
        base; //!< preset after scaling, before overrides (null if inline)
    std::shared_ptr<const Machine> machine; //!< the machine the plan runs on
};

//! Resolves a plan's "machine" value: {"preset", "scale_to_mass", "overrides"} or a complete
//! inline machine. On errors `machine` stays null and messages name the offending key.
MachineRef resolveMachine(const json::Value& value, const PresetCatalog& presets,
                          Messages& messages);

//! The "machine" value to write for a plan: preset + scale + the overrides that turn the base
//! into the current machine, or the whole machine if it has no preset.
json::Value machineRefToJson(const MachineRef& ref);

} // namespace lpg
