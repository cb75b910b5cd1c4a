// SPDX-License-Identifier: MIT
// freqmc/sequences/seeding.hpp — the one seeding function: (seed, pixel, dimension
// pair) → the keys of every randomization.
//
// Both routes to a sequence key their randomizations here: a per-pixel sampler
// (samplers/) for pixel p, and a pattern generator (patterns/) for realization r,
// which is pixel key r of the same seed under Decorrelation::scramble. So
// patterns::Sobol<2>{seed}(N, r) is the first N samples of pixel key r of
// SobolSampler(seed), bit for bit, and likewise for Halton, the lattice sequence and
// independent samples.
//   sampler key  k = mix64(seed ⊕ c), once per sampler;
//   pixel key    base = mix64(k + pixel·γ) under scramble (SplitMix64's step: the
//                pixel as the counter; γ the golden ratio's 64-bit Weyl increment);
//                pixel 0's key for all pixels under shared and shift, with a
//                per-pixel 32-bit shift seed besides, mix32(x ⊕ mix32(y + k_hi)) | 1
//                for the pixel's halves x and y;
//   pair keys    from the 32-bit halves of base, in 32-bit arithmetic (what vectorizes
//                on every CPU): pair p's seed s_p = mix32(lo + (p + 1)·γ32) shuffles
//                the index (Burley's shuffle), axis 0's key mix32(s_p ⊕ hi) scrambles
//                coordinate 2p, and that key times an odd c32 coordinate 2p + 1 (one
//                multiply: a pair draw hashes twice, not three times);
//   shifts       dimension d's Cranley–Patterson shift, mix32(shift seed ⊕ (d + 1)·c32)
//                as a 32-bit fraction, and none when the shift seed is 0.
#pragma once

#include <cstdint>

#include "freqmc/sequences/config.hpp"
#include "freqmc/sequences/hash.hpp"

namespace freqmc {
namespace samplers {

/// How the samples of different pixels relate (see samplers/pixel.hpp).
enum class Decorrelation {
  shared,   ///< the same sequence for every pixel (structured error)
  scramble, ///< an independent randomization per pixel
  shift,    ///< one randomization, then a per-pixel Cranley–Patterson shift
};

}  // namespace samplers

namespace detail {

/// A sampler's key: its seed hashed once (samplers keep it, so that a query hashes the
/// pixel only).
FREQMC_HOST_DEVICE constexpr std::uint64_t sampler_key(std::uint64_t seed) noexcept {
  return mix64(seed ^ 0x94D049BB133111EBull);
}

/// The key of pixel `pixel` of the sampler whose key is `key` (the whole 64-bit pixel
/// key is hashed).
FREQMC_HOST_DEVICE constexpr std::uint64_t keyed_pixel_seed(std::uint64_t key, std::uint64_t pixel) noexcept {
  return mix64(key + pixel * 0x9E3779B97F4A7C15ull);
}

/// The key of pixel (or realization) `pixel` under sampler seed `seed`.
FREQMC_HOST_DEVICE constexpr std::uint64_t pixel_seed(std::uint64_t seed, std::uint64_t pixel) noexcept {
  return keyed_pixel_seed(sampler_key(seed), pixel);
}

/// The seed of a pixel's values under a decorrelation: its own (scramble), or the
/// sampler's (shared, shift); and, for shift, the seed of its shifts (odd, so never 0;
/// 0 otherwise). Branch-free.
struct PixelSeeds {
  std::uint64_t base;
  std::uint32_t shift;
};
FREQMC_HOST_DEVICE constexpr PixelSeeds keyed_pixel_seeds(std::uint64_t key, samplers::Decorrelation decorrelation,
                                                          std::uint64_t pixel) noexcept {
  // Masks, not selects: the shared key is pixel 0's hash under a zero mask, and the
  // shift seed a 32-bit hash of the pixel's halves. Compilers keep a 64-bit select a
  // select, which has no vector form with a 32-bit condition (and none at all before
  // SSE4.1), and so would keep a renderer's loop that inlines this scalar.
  const std::uint64_t mine = 0 - std::uint64_t{decorrelation == samplers::Decorrelation::scramble};
  const std::uint32_t shifted = 0u - std::uint32_t{decorrelation == samplers::Decorrelation::shift};
  const auto x = static_cast<std::uint32_t>(pixel), y = static_cast<std::uint32_t>(pixel >> 32);
  return {keyed_pixel_seed(key, pixel & mine),
          (mix32(x ^ mix32(y + static_cast<std::uint32_t>(key >> 32))) | 1u) & shifted};
}
FREQMC_HOST_DEVICE constexpr PixelSeeds pixel_seeds(std::uint64_t seed, samplers::Decorrelation decorrelation,
                                                    std::uint64_t pixel) noexcept {
  return keyed_pixel_seeds(sampler_key(seed), decorrelation, pixel);
}

/// The seed of dimension pair `pair` of a pixel whose key is `base`: what shuffles the
/// index, and what the axes' keys derive from.
FREQMC_HOST_DEVICE constexpr std::uint32_t pair_seed(std::uint64_t base, std::uint32_t pair) noexcept {
  return mix32(static_cast<std::uint32_t>(base) + (pair + 1u) * 0x9E3779B9u);
}

/// The key of axis `axis` (0 or 1) of the pair whose seed is `pair_seed`: a hash for
/// axis 0, its product with an odd constant (a bijection) for axis 1, written with one
/// multiply per lane so that a loop over dimensions stays one vector expression.
FREQMC_HOST_DEVICE constexpr std::uint32_t axis_key(std::uint64_t base, std::uint32_t pair_seed, std::uint32_t axis) noexcept {
  return mix32(pair_seed ^ static_cast<std::uint32_t>(base >> 32)) * (1u + axis * (0x85EBCA6Bu - 1u));
}
FREQMC_HOST_DEVICE constexpr std::uint32_t second_axis_key(std::uint32_t first_axis_key) noexcept {
  return first_axis_key * 0x85EBCA6Bu;
}

/// The three keys of a pair at once (what a pair draw computes).
struct PairKeys {
  std::uint32_t shuffle;
  std::uint32_t axis[2];
  /// The three as one 64-bit seed, for permutations that take one (stratified).
  FREQMC_HOST_DEVICE constexpr std::uint64_t wide() const noexcept {
    return (std::uint64_t{axis[0]} << 32 | axis[1]) ^ shuffle;
  }
};
FREQMC_HOST_DEVICE constexpr PairKeys pair_keys(std::uint64_t base, std::uint32_t pair) noexcept {
  const std::uint32_t s = pair_seed(base, pair);
  const std::uint32_t first = axis_key(base, s, 0);
  return {s, {first, second_axis_key(first)}};
}

/// The Cranley–Patterson shift of dimension `dimension` of a pixel whose shift seed is
/// `shift_seed`, as a 32-bit fraction; 0 for seed 0 (no shift), without a branch.
FREQMC_HOST_DEVICE constexpr std::uint32_t dimension_shift(std::uint32_t shift_seed, std::uint32_t dimension) noexcept {
  return mix32(shift_seed ^ (dimension + 1u) * 0xC2B2AE35u) & (0u - std::uint32_t{shift_seed != 0});
}

/// x + s·2^-32 mod 1 for x = a·2^-53 and s the 32-bit shift: exact. Any other x ∈ [0, 1)
/// is first truncated to a = ⌊x·2^53⌋ (a scaling by a power of two: exact).
FREQMC_HOST_DEVICE constexpr double shift_mod_one(double x, std::uint32_t shift) noexcept {
  const auto a = static_cast<std::uint64_t>(x * 0x1.0p53);
  return static_cast<double>((a + (std::uint64_t{shift} << 21)) & ((std::uint64_t{1} << 53) - 1)) * 0x1.0p-53;
}

/// x + the shift of (shift seed, dimension) mod 1, or x when the shift seed is 0.
FREQMC_HOST_DEVICE constexpr double shift_value(double x, std::uint32_t shift_seed, std::uint32_t dimension) noexcept {
  return shift_seed == 0 ? x : shift_mod_one(x, dimension_shift(shift_seed, dimension));
}

}  // namespace detail
}  // namespace freqmc
