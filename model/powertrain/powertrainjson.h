#pragma once

// Powertrain variants <-> JSON (powertrain.md §6.1): the plan keys "powertrain" and "compare",
// deep-merged over the machine type's defaults (resources/powertrains/<type>_default.json, the
// §2.5 table as data), with every error naming its key.

#include "core/messages.h"
#include "powertrain/powertrainconfig.h"
#include "profile/channel.h"
#include "json/jsonvalue.h"

#include <map>
#include <span>
#include <string>
#include <vector>

namespace lpg::pt {

//! Default variants by preset id ("material_handler_default"), each a complete JSON object.
using PowertrainDefaults = std::map<std::string, json::Value, std::less<>>;

//! Reads the keys of `value` (an object, nested as in §6.1) onto `c`. Unknown keys, wrong types
//! and values outside their ranges are errors naming `context` and the key. Returns false on
//! errors. "preset" and "note" are accepted and ignored here.
bool readPowertrain(const json::Value& value, PowertrainConfig& c, Messages& out,
                    const std::string& context);

//! Every key of a variant, nested as in §6.1 ("auto" for automatic sizes).
json::Value powertrainToJson(const PowertrainConfig& c);

//! The preset id of a machine type's defaults: "<type>_default".
std::string defaultPresetId(std::string_view machineType);

//! The variants of a plan: the defaults (the machine type's or the "preset" named), overlaid by
//! "powertrain", each "compare" entry overlaid by that. Without "compare" one variant with id
//! "default". Errors (an unknown preset, bad keys, a variant id used twice, a combination that
//! cannot work) name the key; the result is empty when there were errors.
std::vector<PowertrainConfig> planVariants(const json::Value* powertrain,
                                           const json::Value* compare, std::string_view machineType,
                                           const PowertrainDefaults& defaults, Messages& out);

//! The "SUPPLY:DRIVE" variant of a command line (ids "SUPPLY:DRIVE") over the machine type's
//! defaults; false with a message when the words are unknown.
bool variantFromWords(std::string_view words, std::string_view machineType,
                      const PowertrainDefaults& defaults, PowertrainConfig& out, Messages& msgs);

//! Checks a variant against the machine it runs on: EH needs a DC bus, a hydraulic motor needs
//! its displacement, a battery its energy or "auto" (messages name `context` and the key).
void checkPowertrain(const PowertrainConfig& c, std::span<const ActuatorPort> ports, Messages& out,
                     const std::string& context);

} // namespace lpg::pt
