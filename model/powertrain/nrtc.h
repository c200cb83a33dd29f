#pragma once

// The NRTC-like normalised cycle (powertrain.md §3.4): the engine's 1-s means of speed and power
// expressed as %speed between warm idle and the maximum test speed and %torque of the lug
// curve's torque at that speed, as a test bed would denormalise them (40 CFR 1065.515); the time
// share of each ISO 8178 C1 mode.

#include "powertrain/powertrain.h"

#include <array>
#include <string>
#include <vector>

namespace lpg::pt {

struct NrtcRow {
    double time_s = 0;     //!< start of the second [k, k + 1)
    double speed_pct = 0;  //!< 100·(n − n_idle)/(MTS − n_idle)
    double torque_pct = 0; //!< 100·T/T_max(n); meaningless when motoring
    bool motoring = false; //!< P_e ≤ 0 ("M")
};

struct C1Mode {
    double speed_pct = 0; //!< in the normalised speed of the export
    double torque_pct = 0;
    double weight = 0; //!< ISO 8178-4 C1 weighting factor
    double share = 0;  //!< share of the seconds nearest to this mode
};

struct NrtcExport {
    EngineParams engine;
    double mts_rpm = 0; //!< maximum test speed: the lug-curve speed maximising n̂² + P̂²
    std::vector<NrtcRow> rows;
    std::array<C1Mode, 8> modes{};
};

//! The lug-curve speed that maximises n̂² + P̂² (1065.610), searched in 0.1 rpm steps.
double maximumTestSpeed(const EngineParams& e);
NrtcExport nrtcExport(const EngineParams& e, const EngineSeconds& seconds);
//! The CSV text: `#` header lines, then time_s, speed_pct, torque_pct ("M" when motoring).
std::string nrtcCsv(const NrtcExport& x);

} // namespace lpg::pt
