#pragma once

// LPG's data directory (machine presets, example plans) and plan files on disk.

#include "core/messages.h"
#include "machines/machinejson.h"
#include "plan/plan.h"
#include "powertrain/powertrainjson.h"

#include <string>
#include <vector>

namespace lpg::io {

//! Directory holding machines/ and examples/: $LPG_DATA_DIR if set, else <exe>/../share/lpg
//! (true in the build tree and after cmake --install), else the configured install location.
std::string dataDirectory();

//! Paths of the bundled example plans (examples/*.lpg.json), sorted by name.
std::vector<std::string> examplePlanPaths();
//! Path of an example by id ("material_handler_cycle"), or "" if there is none.
std::string examplePlanPath(const std::string& id);
//! Id of the example the desktop application opens when it is started without a plan (and the
//! one the command-line help names).
std::string defaultExampleId();

//! Loads every preset in machines/*.json. Problems with a preset file are errors in `messages`.
PresetCatalog loadPresets(Messages& messages);

//! Loads the powertrain defaults in powertrains/*.json (powertrain.md §2.5), keyed by their "id"
//! ("material_handler_default"). Problems with a file are errors in `messages`.
pt::PowertrainDefaults loadPowertrainDefaults(Messages& messages);

struct LoadedPlan {
    Plan plan;
    Messages messages; //!< read and structural messages (validation is separate: validatePlan)
    bool ok() const { return !messages.hasErrors(); }
};

//! Reads and parses a plan file (*.lpg.json). Syntax errors carry the file name, line and column.
//! `machineOverlay` (a fleet class's "machine") is deep-merged into the plan's "machine" first.
LoadedPlan loadPlanFile(const std::string& path, const PresetCatalog& presets,
                        const json::Value* machineOverlay = nullptr);
//! Parses plan text (same messages as loadPlanFile, prefixed with `sourceName`).
LoadedPlan parsePlanText(const std::string& text, const std::string& sourceName,
                         const PresetCatalog& presets, const json::Value* machineOverlay = nullptr);

//! Imports a paper listing file onto a preset machine.
LoadedPlan importListingFile(const std::string& path, const std::string& presetId,
                             const PresetCatalog& presets);

//! Writes the plan in canonical JSON, atomically.
bool savePlanFile(const std::string& path, const Plan& plan, std::string& error);
//! The canonical JSON text of a plan.
std::string planText(const Plan& plan);

//! Reads a machine file (a complete machine object, e.g. from `lpg-cli scale`).
std::shared_ptr<const Machine> loadMachineFile(const std::string& path, Messages& messages);

} // namespace lpg::io
