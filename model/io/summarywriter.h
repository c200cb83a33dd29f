#pragma once

// Summary report (model.md §8) as CSV sections and as JSON for scripts. Layout documented in
// docs/model.md ("Summary report").

#include "core/messages.h"
#include "io/csvwriter.h"
#include "plan/plan.h"
#include "profile/summary.h"
#include "json/jsonvalue.h"

#include <string>

namespace lpg::io {

//! The summary as CSV: four sections (plan, actuator, task, message), each with its own header
//! row whose first field names the section, separated by empty lines.
std::string summaryCsv(const Plan& plan, const Summary& summary, const Messages& messages,
                       CsvFormat format = {});

//! The summary as a JSON document {"format": "lpg-summary", "version": 1, …}.
json::Value summaryJson(const Plan& plan, const Summary& summary, const Messages& messages);

//! Writes the summary to `path` (JSON when it ends in ".json", else CSV), atomically.
bool writeSummary(const std::string& path, const Plan& plan, const Summary& summary,
                  const Messages& messages, CsvFormat format, std::string& error);

//! A short human-readable summary for the terminal.
std::string summaryText(const Plan& plan, const Summary& summary);

} // namespace lpg::io
