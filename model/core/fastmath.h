#pragma once

// Vectorizable sine and cosine for the per-sample mechanics loops.
//
// glibc's sincos is accurate but costs ~100 instructions per call and blocks vectorization.
// Here: reduction by 2π (two-part constant), reflection into [−π/2, π/2], and Taylor
// polynomials of degree 21/22, whose truncation error is below 2e-17 on that interval. The
// result agrees with std::sin/std::cos to a few ulp for |x| ≤ 1e4 rad; larger arguments fall
// back to the library.

#include <cstddef>

namespace lpg::fastmath {

//! s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n.
void sinCos(const double* x, double* s, double* c, std::size_t n);

} // namespace lpg::fastmath
