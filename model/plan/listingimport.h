#pragma once

// Import of the paper's Python-literal task listings (`task_list = [ {...}, ... ]`).

#include "plan/plan.h"

#include <string>
#include <string_view>

namespace lpg {

class Messages;

//! Converts a listing to a plan on the given machine. Messages locate syntax errors by line and
//! column and name the task and field for everything else.
Plan importListing(std::string_view text, const MachineRef& machine, const std::string& name,
                   Messages& messages);

} // namespace lpg
