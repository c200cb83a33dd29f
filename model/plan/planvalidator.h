#pragma once

#include "plan/plan.h"

#include <cstddef>

namespace lpg {

class Messages;

//! The most tasks a plan may have (each may still repeat).
inline constexpr std::size_t kMaxTasks = 200'000;

//! Checks a plan against its machine and returns every problem at once. Each message names the
//! task (1-based index and name) and the field, with the offending value.
Messages validatePlan(const Plan& plan);

} // namespace lpg
