#pragma once

// Summary report (model.md §8) as CSV sections and as JSON for scripts. Layout documented in
// docs/model.md ("Summary report").

#include "core/messages.h"
#include "io/csvwriter.h"
#include "plan/plan.h"
#include "powertrain/powertrain.h"
#include "profile/summary.h"
#include "json/jsonvalue.h"

#include <string>

namespace lpg::io {

//! The summary as CSV: four sections (plan, actuator, task, message), each with its own header
//! row whose first field names the section, separated by empty lines.
std::string summaryCsv(const Plan& plan, const Summary& summary, const Messages& messages,
                       CsvFormat format = {}, std::span<const pt::VariantResult> powertrain = {});

//! The summary as a JSON document {"format": "lpg-summary", "version": 1, …}.
json::Value summaryJson(const Plan& plan, const Summary& summary, const Messages& messages,
                        std::span<const pt::VariantResult> powertrain = {});

//! The "powertrain" block of the summary JSON (powertrain.md §6.2).
json::Value powertrainJson(std::span<const pt::VariantResult> variants);
//! The Sankey document (§6.3): {"format": "lpg-sankey", "version": 1, "variants": […]}.
json::Value sankeyJson(std::span<const pt::VariantResult> variants);
//! The variant table for the terminal.
std::string powertrainText(std::span<const pt::VariantResult> variants);

//! Writes the summary to `path` (JSON when it ends in ".json", else CSV), atomically.
bool writeSummary(const std::string& path, const Plan& plan, const Summary& summary,
                  const Messages& messages, CsvFormat format, std::string& error,
                  std::span<const pt::VariantResult> powertrain = {});

//! A short human-readable summary for the terminal.
std::string summaryText(const Plan& plan, const Summary& summary);

} // namespace lpg::io
