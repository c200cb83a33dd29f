#include "fastmath.h"

#include "core/simd.h"

#include <array>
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

//! (−1)^k / n! with k = ⌊n/2⌋, the Taylor coefficient of x^n in sin (odd n) or cos (even n).
//! n! up to 22! is exact in a double, so the quotient is the correctly rounded one.
constexpr double taylorCoefficient(int n) {
    double factorial = 1;
    for (int i = 2; i <= n; ++i)
        factorial *= i;
    return (n / 2 % 2 ? -1.0 : 1.0) / factorial;
}

//! The coefficients of x^(2k + parity), k = 1 … count.
template <std::size_t count>
constexpr std::array<double, count> taylorSeries(int parity) {
    std::array<double, count> c{};
    for (std::size_t k = 1; k <= count; ++k)
        c[k - 1] = taylorCoefficient(static_cast<int>(2 * k) + parity);
    return c;
}

constexpr std::array<double, 10> S = taylorSeries<10>(1); //!< S[k − 1]: x^(2k+1) of sin
constexpr std::array<double, 11> C = taylorSeries<11>(0); //!< C[k − 1]: x^(2k) of cos

//! c[first] + z·(c[first + 1] + z·(… + z·c[N − 1])), evaluated from the inside out.
template <std::size_t first, std::size_t N>
inline double horner(const std::array<double, N>& c, double z) {
    double p = c[N - 1];
    for (std::size_t j = N - 1; j-- > first;)
        p = c[j] + z * p;
    return p;
}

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
        const double ps = horner<0>(S, z);
        const double pc = horner<1>(C, z);
        s[i] = r + r * z * ps;
        c[i] = sign * (1.0 + z * (C[0] + z * pc));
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
