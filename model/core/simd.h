#pragma once

// Runtime ISA dispatch for the hot per-sample loops: GCC compiles an x86-64-v4 clone (AVX-512),
// an x86-64-v3 clone (AVX2 with FMA) and a baseline clone and picks one when the program starts
// (ifunc). Safe on any x86-64 CPU. (A bare "avx2" clone would have no FMA: 1.5× slower.)

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(LPG_NO_CLONES)
#define LPG_HOT_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define LPG_HOT_CLONES
#endif

//! Tells the vectorizer that a loop's iterations are independent (distinct output arrays).
#if defined(__GNUC__) && !defined(__clang__)
#define LPG_IVDEP _Pragma("GCC ivdep")
#else
#define LPG_IVDEP
#endif

#include <cstddef>

namespace lpg::simd {

//! Σ x[i] (several accumulators; the order differs from a plain loop).
double sum(const double* x, std::size_t n);

//! Largest x[i] and the first index where it occurs (n > 0).
double maxWithIndex(const double* x, std::size_t n, std::size_t& index);

//! Largest |x[i]| and the first index where it occurs (n > 0).
double maxAbsWithIndex(const double* x, std::size_t n, std::size_t& index);

//! Smallest and largest x[i] (n > 0).
void minMax(const double* x, std::size_t n, double& lo, double& hi);

//! Number of i with !(|x[i]| >= limit) (NaN counts).
std::size_t countBelowAbs(const double* x, std::size_t n, double limit);

} // namespace lpg::simd
