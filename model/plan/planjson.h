#pragma once

// Plan <-> JSON (model.md §1): the "lpg-plan" format, version 1.

#include "plan/plan.h"
#include "json/jsonvalue.h"

#include <string_view>

namespace lpg {

class Messages;

inline constexpr std::string_view kPlanFormat = "lpg-plan";
inline constexpr int kPlanVersion = 1;

//! Reads a plan document. Structural problems (wrong types, unknown keys, an unknown preset)
//! are errors in `messages`; the returned plan holds whatever could be read.
Plan planFromJson(const json::Value& doc, const PresetCatalog& presets, Messages& messages);

//! The plan in canonical form (keys in a fixed order, params in the paper's order).
json::Value planToJson(const Plan& plan);

//! JSON value of one task (as in task_list).
json::Value taskToJson(const Task& task);

//! Reads one task object (used by the plan reader, clipboard paste and listing import).
//! `index` is the 0-based position used in messages.
Task taskFromJson(const json::Value& value, int index, Messages& messages);

} // namespace lpg
