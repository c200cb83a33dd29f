#pragma once

// Display decimation of a uniformly sampled signal (min/max per pixel column) and the sample
// window behind a time range. Pure functions, no Qt: the chart panel draws what these choose
// from the full-resolution profile, so a 1-hour plan shows a few thousand points per series
// and every peak stays visible at any zoom.

#include <cstddef>
#include <span>
#include <vector>

namespace lpg {

//! Samples first … last−1 of a grid t_k = k·dt.
struct SampleRange {
    std::size_t first = 0; //!< first sample
    std::size_t last = 0;  //!< one past the last sample
    std::size_t size() const { return last > first ? last - first : 0; }
    bool empty() const { return last <= first; }
};

//! The samples of a grid with `samples` points and spacing `dt` [s] that cover the time window
//! [t0, t1] [s], widened by one sample on each side (clamped to the grid) so a line drawn
//! through them reaches both edges of the window. Empty for an empty grid or t1 < t0.
SampleRange sampleRange(double t0, double t1, double dt, std::size_t samples);

//! Min/max decimation for `columns` pixel columns: the samples of `range` are split into
//! `columns` consecutive buckets of (nearly) equal size, and of every bucket the sample with
//! the smallest and the one with the largest value are kept, in time order (once if they are
//! the same sample). The first and the last sample of the range are always kept. If the range
//! holds no more than 2·columns samples, every sample is kept.
//!
//! Writes indices into `values` (strictly increasing) to `out`, replacing its contents;
//! at most 2·columns + 2 of them. `range` is clamped to `values`.
void decimateMinMax(std::span<const double> values, SampleRange range, std::size_t columns,
                    std::vector<std::size_t>& out);

//! As above, returning the indices.
std::vector<std::size_t> decimateMinMax(std::span<const double> values, SampleRange range,
                                        std::size_t columns);

//! ∫ v dt over samples ka … kb (inclusive, ka ≤ kb) of a grid with spacing dt [s], by the
//! trapezoid rule — the rule the core uses for every energy (the cumulative energy column,
//! the summary, the task ledger). Indices are clamped to `values`; 0 for ka ≥ kb.
double trapezoid(std::span<const double> values, std::size_t ka, std::size_t kb, double dt);

} // namespace lpg
