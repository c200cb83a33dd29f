#pragma once

// Shared set-up of the fuzz targets: the presets (loaded once) and a bounded computation.

#include "io/library.h"
#include "plan/planvalidator.h"
#include "profile/compute.h"

#include <cstdio>
#include <cstdlib>

namespace lpg::fuzz {

inline const PresetCatalog& presets() {
    static const PresetCatalog catalog = [] {
        Messages m;
        PresetCatalog c = io::loadPresets(m);
        if (c.empty()) {
            std::fprintf(stderr, "fuzz: no presets found; set LPG_DATA_DIR to <build>/share/lpg\n");
            std::abort();
        }
        return c;
    }();
    return catalog;
}

//! Validates, and computes when the plan is valid and small enough to stay fast (the fuzzer
//! explores inputs, not run time): every invariant the product relies on is checked.
inline void checkPlan(const Plan& plan) {
    const Messages m = validatePlan(plan);
    if (m.hasErrors())
        return;
    const Schedule s = schedulePlan(plan);
    if (!s.ok() || s.samples > 50'000)
        return;
    ComputeOptions opt;
    opt.threads = 1;
    opt.keep_profile = true;
    const Computation c = compute(plan, opt);
    for (const Message& msg : c.messages.items())
        if (msg.text.empty())
            std::abort();
    if (!c.ok())
        return;
    // No NaN or infinity may reach a CSV or a chart.
    for (std::size_t ch = 0; ch < c.profile.columns.size(); ++ch)
        if (!c.profile.columns[ch].allFinite()) {
            std::fprintf(stderr, "non-finite value in channel %s\n",
                         c.profile.layout.specs[ch].name.c_str());
            std::abort();
        }
    if (!std::isfinite(c.summary.energy_demand_J) ||
        !std::isfinite(c.summary.peak_total_demand.value))
        std::abort();
}

} // namespace lpg::fuzz
