#include "decimate.h"

#include <algorithm>
#include <cmath>

namespace lpg {

SampleRange sampleRange(double t0, double t1, double dt, std::size_t samples) {
    if (samples == 0 || !(dt > 0) || !(t1 >= t0) || !std::isfinite(t0) || !std::isfinite(t1))
        return {};
    const double last = static_cast<double>(samples - 1);
    // Widen by one sample: the sample at or before t0 and the one at or after t1.
    const double a = std::clamp(std::floor(t0 / dt), 0.0, last);
    const double b = std::clamp(std::ceil(t1 / dt), 0.0, last);
    return {static_cast<std::size_t>(a), static_cast<std::size_t>(b) + 1};
}

void decimateMinMax(std::span<const double> values, SampleRange range, std::size_t columns,
                    std::vector<std::size_t>& out) {
    out.clear();
    range.last = std::min(range.last, values.size());
    if (range.empty())
        return;
    const std::size_t n = range.size();
    columns = std::max<std::size_t>(columns, 1);
    if (n <= 2 * columns) {
        out.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            out[i] = range.first + i;
        return;
    }
    out.reserve(2 * columns + 2);
    out.push_back(range.first);
    const double* v = values.data();
    for (std::size_t c = 0; c < columns; ++c) {
        // Bucket c holds samples [first + ⌊c·n/columns⌋, first + ⌊(c+1)·n/columns⌋): every bucket
        // has ⌊n/columns⌋ or ⌈n/columns⌉ ≥ 2 samples.
        const std::size_t a = range.first + c * n / columns;
        const std::size_t b = range.first + (c + 1) * n / columns;
        std::size_t lo = a;
        std::size_t hi = a;
        double vlo = v[a];
        double vhi = v[a];
        for (std::size_t k = a + 1; k < b; ++k) {
            const double x = v[k];
            if (x < vlo) {
                vlo = x;
                lo = k;
            } else if (x > vhi) {
                vhi = x;
                hi = k;
            }
        }
        const std::size_t first = std::min(lo, hi);
        const std::size_t second = std::max(lo, hi);
        if (first != out.back())
            out.push_back(first);
        if (second != out.back())
            out.push_back(second);
    }
    if (out.back() != range.last - 1)
        out.push_back(range.last - 1);
}

std::vector<std::size_t> decimateMinMax(std::span<const double> values, SampleRange range,
                                        std::size_t columns) {
    std::vector<std::size_t> out;
    decimateMinMax(values, range, columns, out);
    return out;
}

double trapezoid(std::span<const double> values, std::size_t ka, std::size_t kb, double dt) {
    if (values.empty())
        return 0;
    kb = std::min(kb, values.size() - 1);
    if (ka >= kb)
        return 0;
    double sum = 0.5 * (values[ka] + values[kb]);
    for (std::size_t k = ka + 1; k < kb; ++k)
        sum += values[k];
    return sum * dt;
}

} // namespace lpg
