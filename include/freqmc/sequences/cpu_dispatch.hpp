// SPDX-License-Identifier: MIT
// freqmc/sequences/cpu_dispatch.hpp — which vector instructions the running CPU has:
// the runtime dispatch of the samplers' block draws (samplers/draws.hpp, fill()), of
// Philox blocks in SIMD lanes (philox_blocks.hpp), of Sobol' pattern fills (sobol.hpp)
// and of the fast spectrum's spreading (spectrum/fast/spread.hpp).
//
// A renderer or a distribution ships one binary, built for generic x86-64 (SSE2). The
// samplers' 32-bit hashes vectorize in SSE2 only at a high price (SSE2 has no 32-bit
// lane multiply: each is two 64-bit ones and shuffles), and a per-value query inlined
// into such a build runs at SSE2's rate on every CPU. A block draw (fill()) is a call
// of its own, so it can be compiled twice — for the build's target and for AVX2 —
// and choose at run time, by what the CPU says it has (CPUID, and the OS's
// support of the 256-bit registers, as GCC's and Clang's __builtin_cpu_supports read
// them). Both versions compute the same integers and the same exact conversions:
// the bits do not depend on which one ran.
//
// The samplers' AVX2 version has no FMA: without it a compiler cannot contract a·b + c
// into one rounding, so samplers whose values are computed in floating point (Halton,
// the lattice) give the same bits in both versions. The spreading, whose result is held
// to an error bound and not to bits, has an AVX2 + FMA version (FREQMC_TARGET_AVX2_FMA).
//
// FREQMC_CPU_DISPATCH is 1 where that second version is built: GCC or Clang, x86-64,
// host code, a build not already for AVX2 (there the one version is the AVX2 one),
// and FREQMC_NO_CPU_DISPATCH not defined. Otherwise it is 0 and fill() is one inline
// loop.
#pragma once

#include "freqmc/sequences/config.hpp"

#if !defined(FREQMC_NO_CPU_DISPATCH) && (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && \
    !defined(__AVX2__) && !defined(__CUDA_ARCH__) && !defined(__HIP_DEVICE_COMPILE__)
/// 1 where block draws are built for AVX2 besides the build's target, and chosen at
/// run time (see the file comment); 0 otherwise.
#define FREQMC_CPU_DISPATCH 1
/// The attribute that compiles a function for AVX2, without FMA (only where
/// FREQMC_CPU_DISPATCH is 1).
#define FREQMC_TARGET_AVX2 __attribute__((target("avx2")))
/// The attribute that compiles a function for AVX2 and FMA: for floating-point loops
/// whose results are held to a bound, not to bits (the fast spectrum's spreading).
#define FREQMC_TARGET_AVX2_FMA __attribute__((target("avx2,fma")))
#else
#define FREQMC_CPU_DISPATCH 0
#endif

namespace freqmc {
namespace detail {

#if FREQMC_CPU_DISPATCH
/// Whether the running CPU (and its OS) executes AVX2: asked once per process.
inline bool cpu_runs_avx2() noexcept {
  static const bool runs = [] {
    __builtin_cpu_init();  // idempotent; needed only before static constructors run
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return runs;
}
/// Whether the running CPU (and its OS) executes AVX2 and FMA: asked once per process.
inline bool cpu_runs_avx2_fma() noexcept {
  static const bool runs = cpu_runs_avx2() && __builtin_cpu_supports("fma") != 0;
  return runs;
}
#endif

}  // namespace detail
}  // namespace freqmc
