#pragma once

// The digging bucket as a machine part (machines.md S6): its length, mass and cutting width, the
// resistance at its cutting edge against the edge's velocity, and the cutting-edge channels.

#include "machines/parts/binding.h"
#include "machines/parts/geometry.h"
#include "profile/channel.h"

#include <cstddef>
#include <vector>

namespace lpg::parts {

ParamSpec bucketLengthSpec();
ParamSpec bucketMassSpec();
ParamSpec bucketWidthSpec();
//! The whole machine's mass (the reference for scaling and the mass the drive moves).
ParamSpec operatingMassSpec(std::string_view symbol);
//! The rated engine power, for comparison with the demand.
ParamSpec enginePowerSpec();

//! The cutting edge of a bucket: cutting force and power with the labels given, the edge
//! position tip_x_m, tip_y_m.
void appendCuttingEdgeChannels(std::vector<ChannelSpec>& out, const char* forceLabel,
                               const char* powerLabel);

//! The resistance F_t [N] acting against the edge's velocity vT [m/s] of magnitude `speed`.
inline Vec2 resistance(double Ft, Vec2 vT, double speed) {
    return Ft > 0 ? (-Ft / speed) * vT : Vec2{};
}

//! Writes force F_t, power F_t·|v_T| and the edge position T into the four channels at `first`.
inline void writeCuttingEdge(double* const* out, std::size_t first, std::size_t i, double Ft,
                             double speed, Vec2 T) {
    out[first + 0][i] = Ft;
    out[first + 1][i] = Ft * speed;
    out[first + 2][i] = T.x;
    out[first + 3][i] = T.y;
}

} // namespace lpg::parts
