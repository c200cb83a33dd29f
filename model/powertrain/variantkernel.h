#pragma once

// Internal to the powertrain stage: the samples of one variant, evaluated block by block in
// column passes (one pass per actuator port, then the supply, then the prime mover), so that
// the loops vectorize and a variant costs a fraction of the mechanics (bench_powertrain).

#include "powertrain/variantmodel.h"

#include <cstddef>
#include <span>
#include <vector>

namespace lpg::pt::detail {

//! One variant on one run of N samples at dt: everything the passes read.
struct Variant {
    Variant(const PowertrainConfig& c, const Sizing& sz, std::span<const ActuatorPort> ports,
            std::size_t N, double dt);
    Model m;
    std::span<const ActuatorPort> ports;
    Flows flows;
    OutIndex ix;
    std::vector<ChannelSpec> specs;
    std::size_t N = 0;
    double dt = 0;
};

//! Samples k0 … k0 + n − 1: the supply and, for drives without a state, the prime mover, into
//! `acc`; `channels` (empty or every channel of specs) receives the §3.1 values; storage drives
//! leave the bus power and the recovered power in `bus` (2 values per sample) for storageBlock().
void evaluateBlock(const Variant& v, Acc& acc, std::size_t k0, std::size_t n,
                   std::span<const PortSamples> ports, const double* time,
                   std::span<double* const> channels, double* bus);

//! Battery and fuel cell: samples k0 … k0 + n − 1 from evaluateBlock()'s `bus`, in grid order.
void storageBlock(const Variant& v, Acc& acc, Storage& st, std::size_t k0, std::size_t n,
                  const double* bus, const double* time, std::span<double* const> channels);

} // namespace lpg::pt::detail
