#pragma once

// Plans for the benchmarks: the bundled material-handler cycle repeated to fill a shift.

#include "io/library.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace lpg::bench {

//! material_handler_cycle with cycle_repeats filling `hours`.
inline Plan shiftPlan(double hours) {
    Messages m;
    static const PresetCatalog presets = io::loadPresets(m);
    io::LoadedPlan l = io::loadPlanFile(io::examplePlanPath("material_handler_cycle"), presets);
    if (!l.ok()) {
        std::fprintf(stderr, "cannot load material_handler_cycle (set LPG_DATA_DIR)\n");
        std::exit(1);
    }
    // One cycle is 31.101 s (model.md §7 cycle with the two Eq. 2 rotates).
    const double cycle = 31.101010101010101;
    l.plan.cycle_repeats = static_cast<int>(std::ceil(hours * 3600 / cycle));
    l.plan.sample_interval_s = 0.01;
    return l.plan;
}

} // namespace lpg::bench
