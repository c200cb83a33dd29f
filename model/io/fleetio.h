#pragma once

// Fleet scenarios on disk (fleet.md): reading a *.lpg-fleet.json, computing its plans with their
// powertrains (in parallel), the local-time calendar of its year (QTimeZone), and the result
// files. The fleet arithmetic itself is Qt-free (fleet/fleet.h).

#include "core/messages.h"
#include "fleet/fleet.h"
#include "fleet/scenario.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace lpg::io {

//! Reads a scenario file; syntax errors carry the file name, line and column.
fleet::Scenario loadScenarioFile(const std::string& path, Messages& messages);

//! The calendar of the scenario's year in its time zone; an unknown zone is an error naming
//! "timezone" (the calendar is then empty).
fleet::Calendar scenarioCalendar(const fleet::Scenario& s, Messages& messages);

//! Called after each computed plan with (done, total); may run on a worker thread.
using FleetProgress = std::function<void(std::size_t done, std::size_t total)>;

//! Computes every (class, plan) once with all of the class's powertrains, as `lpg-cli run PLAN
//! --powertrain VARIANT` with the class's "machine" deep-merged into the plan's. Identical
//! (plan, machine, powertrains) jobs are computed once. Plans are example ids or paths relative
//! to `baseDir`. Messages are prefixed with the class (and plan); on errors the result is empty.
//! `cancel` (optional) stops between plans.
std::vector<fleet::ClassInput> evaluateScenario(const fleet::Scenario& s,
                                                const std::string& baseDir, Messages& messages,
                                                unsigned threads = 0,
                                                const FleetProgress& progress = {},
                                                const std::atomic<bool>* cancel = nullptr);

//! A scenario file read, its plans computed and the fleet result.
struct FleetRun {
    fleet::Scenario scenario;
    fleet::Calendar calendar;
    std::vector<fleet::ClassInput> inputs;
    fleet::FleetResult result;
    Messages messages;
    bool ok() const { return !messages.hasErrors(); }
};

//! Everything for one scenario file (the command line and the desktop's worker).
FleetRun runFleetFile(const std::string& path, unsigned threads = 0,
                      const FleetProgress& progress = {},
                      const std::atomic<bool>* cancel = nullptr);

//! Saves an (edited) scenario atomically.
bool saveScenarioFile(const std::string& path, const fleet::Scenario& s, std::string& error);

} // namespace lpg::io
