#include "simd.h"

#include <cmath>

namespace lpg::simd {

namespace {
constexpr std::size_t kLanes = 8;
}

LPG_HOT_CLONES double sum(const double* x, std::size_t n) {
    double acc[kLanes] = {};
    std::size_t i = 0;
    for (; i + kLanes <= n; i += kLanes)
        for (std::size_t l = 0; l < kLanes; ++l)
            acc[l] += x[i + l];
    double s = 0;
    for (; i < n; ++i)
        s += x[i];
    for (std::size_t l = 0; l < kLanes; ++l)
        s += acc[l];
    return s;
}

namespace {

//! The running maximum of x (of |x| when Abs) and the first index where it occurred, per lane
//! (as doubles so the selects vectorize), then over the lanes and the tail. `init` is below
//! every value: −∞, or −1 for |x|.
template <bool Abs>
[[gnu::always_inline]] inline double maxAndIndex(const double* x, std::size_t n, double init,
                                                 double& bestAt) {
    double m[kLanes];
    double at[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) {
        m[l] = init;
        at[l] = 0;
    }
    std::size_t i = 0;
    for (; i + kLanes <= n; i += kLanes)
        for (std::size_t l = 0; l < kLanes; ++l) {
            const double v = Abs ? std::fabs(x[i + l]) : x[i + l];
            const bool gt = v > m[l];
            m[l] = gt ? v : m[l];
            at[l] = gt ? static_cast<double>(i + l) : at[l];
        }
    double best = init;
    bestAt = 0;
    for (std::size_t l = 0; l < kLanes; ++l)
        if (m[l] > best || (m[l] == best && at[l] < bestAt)) {
            best = m[l];
            bestAt = at[l];
        }
    for (; i < n; ++i) {
        const double v = Abs ? std::fabs(x[i]) : x[i];
        if (v > best) {
            best = v;
            bestAt = static_cast<double>(i);
        }
    }
    return best;
}

} // namespace

LPG_HOT_CLONES double maxWithIndex(const double* x, std::size_t n, std::size_t& index) {
    double bestAt = 0;
    const double best = maxAndIndex<false>(x, n, -INFINITY, bestAt);
    if (!(best > -INFINITY)) { // all −inf or NaN
        index = 0;
        return x[0];
    }
    index = static_cast<std::size_t>(bestAt);
    return best;
}

LPG_HOT_CLONES double maxAbsWithIndex(const double* x, std::size_t n, std::size_t& index) {
    double bestAt = 0;
    const double best = maxAndIndex<true>(x, n, -1, bestAt);
    index = static_cast<std::size_t>(bestAt);
    return best < 0 ? 0.0 : best;
}

LPG_HOT_CLONES void minMax(const double* x, std::size_t n, double& lo, double& hi) {
    double a[kLanes];
    double b[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) {
        a[l] = INFINITY;
        b[l] = -INFINITY;
    }
    std::size_t i = 0;
    for (; i + kLanes <= n; i += kLanes)
        for (std::size_t l = 0; l < kLanes; ++l) {
            const double v = x[i + l];
            a[l] = v < a[l] ? v : a[l];
            b[l] = v > b[l] ? v : b[l];
        }
    lo = INFINITY;
    hi = -INFINITY;
    for (std::size_t l = 0; l < kLanes; ++l) {
        lo = a[l] < lo ? a[l] : lo;
        hi = b[l] > hi ? b[l] : hi;
    }
    for (; i < n; ++i) {
        lo = x[i] < lo ? x[i] : lo;
        hi = x[i] > hi ? x[i] : hi;
    }
}

LPG_HOT_CLONES std::size_t countBelowAbs(const double* x, std::size_t n, double limit) {
    std::size_t c = 0;
    for (std::size_t i = 0; i < n; ++i)
        c += static_cast<std::size_t>(!(std::fabs(x[i]) >= limit));
    return c;
}

} // namespace lpg::simd
