// Fuzz target: plan JSON reader + validator + scheduler + mechanics.

#include "fuzzcommon.h"

#include "io/library.h"
#include "plan/planjson.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const lpg::io::LoadedPlan l = lpg::io::parsePlanText(text, "fuzz", lpg::fuzz::presets());
    if (!l.ok() || !l.plan.machine.machine)
        return 0;
    lpg::fuzz::checkPlan(l.plan);
    // Writing and reading back must give the same plan text.
    const std::string once = lpg::io::planText(l.plan);
    const lpg::io::LoadedPlan again = lpg::io::parsePlanText(once, "fuzz", lpg::fuzz::presets());
    if (!again.ok() || lpg::io::planText(again.plan) != once)
        __builtin_trap();
    return 0;
}
