// SPDX-License-Identifier: MIT
// freqmc/sequences/hash.hpp — the integer hashes every seed and key goes through.
#pragma once

#include <cstdint>

#include "freqmc/sequences/config.hpp"

namespace freqmc {
namespace detail {

/// A 64-bit finalizer (D. Stafford's "Mix13" variant of the MurmurHash3 finalizer,
/// the one SplitMix64 uses; constants from Stafford, "Better bit mixing", 2011).
/// A bijection of 64-bit words; counter-hashed, it passes BigCrush.
FREQMC_HOST_DEVICE constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// A 32-bit finalizer: C. Wellons' "lowbias32" (hash-prospector, 2018; constants
/// from there), a bijection of 32-bit words with low bias. The hash of the samplers'
/// hot path: its 32-bit multiplies vectorize on every SIMD ISA (SSE4.1, AVX2, NEON,
/// GPUs), where 64-bit ones need AVX-512DQ.
FREQMC_HOST_DEVICE constexpr std::uint32_t mix32(std::uint32_t x) noexcept {
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  return x ^ (x >> 16);
}

/// A hash of two words: not symmetric, and mix64 of each step so that nearby
/// inputs give unrelated outputs.
FREQMC_HOST_DEVICE constexpr std::uint64_t hash_combine(std::uint64_t a, std::uint64_t b) noexcept {
  return mix64(a ^ mix64(b + 0x9E3779B97F4A7C15ull));
}

}  // namespace detail
}  // namespace freqmc
