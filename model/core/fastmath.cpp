#include "fastmath.h"

#include "core/simd.h"

#include <cmath>

namespace lpg::fastmath {

namespace {

// 2π = kTwoPiHi + kTwoPiLo; kTwoPiHi has 27 significant bits, so k·kTwoPiHi is exact for
// |k| < 2^26.
constexpr double kTwoPiHi = 6.283185303211212;
constexpr double kTwoPiLo = 3.968374318722162e-09;
constexpr double kPiHi = kTwoPiHi / 2;
constexpr double kPiLo = kTwoPiLo / 2;
constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kInvTwoPi = 0.159154943091895335769;
constexpr double kRound =
    6755399441055744.0; // 1.5·2^52: adding and subtracting rounds to an integer

// Taylor coefficients (−1)^k / (2k+1)! and (−1)^k / (2k)!.
constexpr double S1 = -1.0 / 6;
constexpr double S2 = 1.0 / 120;
constexpr double S3 = -1.0 / 5040;
constexpr double S4 = 1.0 / 362880;
constexpr double S5 = -1.0 / 39916800;
constexpr double S6 = 1.0 / 6227020800;
constexpr double S7 = -1.0 / 1307674368000;
constexpr double S8 = 1.0 / 355687428096000;
constexpr double S9 = -1.0 / 121645100408832000;
constexpr double S10 = 1.0 / 51090942171709440000.0;
constexpr double C1 = -1.0 / 2;
constexpr double C2 = 1.0 / 24;
constexpr double C3 = -1.0 / 720;
constexpr double C4 = 1.0 / 40320;
constexpr double C5 = -1.0 / 3628800;
constexpr double C6 = 1.0 / 479001600;
constexpr double C7 = -1.0 / 87178291200;
constexpr double C8 = 1.0 / 20922789888000;
constexpr double C9 = -1.0 / 6402373705728000;
constexpr double C10 = 1.0 / 2432902008176640000.0;
constexpr double C11 = -1.0 / 1124000727777607680000.0;

} // namespace

LPG_HOT_CLONES void sinCos(const double* x, double* s, double* c, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double xi = x[i];
        // y = x − k·2π in [−π, π]
        const double k = (xi * kInvTwoPi + kRound) - kRound;
        const double y = (xi - k * kTwoPiHi) - k * kTwoPiLo;
        // Reflect into [−π/2, π/2]: sin(π − y) = sin y, cos(π − y) = −cos y.
        const double up = (kPiHi - y) + kPiLo;
        const double down = (-kPiHi - y) - kPiLo;
        const bool above = y > kHalfPi;
        const bool below = y < -kHalfPi;
        double r = y;
        r = above ? up : r;
        r = below ? down : r;
        const double sign = (above | below) ? -1.0 : 1.0;
        const double z = r * r;
        const double ps =
            S1 +
            z * (S2 +
                 z * (S3 +
                      z * (S4 + z * (S5 + z * (S6 + z * (S7 + z * (S8 + z * (S9 + z * S10))))))));
        const double pc =
            C2 +
            z * (C3 +
                 z * (C4 +
                      z * (C5 + z * (C6 + z * (C7 + z * (C8 + z * (C9 + z * (C10 + z * C11))))))));
        s[i] = r + r * z * ps;
        c[i] = sign * (1.0 + z * (C1 + z * pc));
    }
    // Arguments beyond the reduction's accuracy (and NaN) take the library route.
    for (std::size_t i = 0; i < n; ++i) {
        if (!(std::fabs(x[i]) <= 1e4)) {
            s[i] = std::sin(x[i]);
            c[i] = std::cos(x[i]);
        }
    }
}

} // namespace lpg::fastmath
