#pragma once
// exp over an array, several lanes at a time, giving exactly the bits of std::exp: the Gaussian
// kernel's pair loops evaluate it once per pair and spent ~37 % of the 3D dam break in glibc's
// scalar exp and its wrapper (docs/performance.md "The pair loop's exp").
//
// The lanes run glibc's own algorithm (glibc >= 2.28, from ARM's optimized-routines: a 128-entry
// table of 2^(k/128) and a degree-5 polynomial) with the fused multiply-adds where glibc's FMA
// build of it has them, which is the exp glibc picks on every CPU with AVX2 and FMA. So the
// path is chosen at build time: AVX-512 (8 lanes) or AVX2 + FMA (4 lanes) where the compiler
// targets them (-march=native, UWX_NATIVE), otherwise std::exp a value at a time; whichever it
// is, the results are std::exp's (tests/unit/kernel/vector_exp_test.cpp checks them).
#include <cstddef>

namespace uwx {

/// y[k] = std::exp(x[k]) for k < n, bitwise; x and y may be the same array.
void exp_n(const double* x, double* y, std::size_t n);

/// The path exp_n was built with: "avx512", "avx2" or "scalar".
const char* exp_n_path();

}  // namespace uwx
