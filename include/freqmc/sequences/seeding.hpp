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
//   pixel key    base = hash(seed, pixel) under scramble; one key for all pixels under
//                shared and shift (then a per-pixel shift seed besides);
//   pair key     pair = mix64(base + (p + 1)·γ) for dimension pair p (γ the golden
//                ratio's 64-bit Weyl increment): its high half shuffles the index
//                (Burley's shuffle), its low half keys axis 0, pair·c axis 1.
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

/// The key of pixel `pixel` under sampler seed `seed` (the whole 64-bit key is hashed).
FREQMC_HOST_DEVICE constexpr std::uint64_t pixel_seed(std::uint64_t seed, std::uint64_t pixel) noexcept {
  return hash_combine(seed, pixel);
}

/// The seed of a pixel's values under a decorrelation: its own (scramble), or the
/// sampler's (shared, shift); and, for shift, the seed of its shifts (0 otherwise).
struct PixelSeeds {
  std::uint64_t base;
  std::uint64_t shift;
};
FREQMC_HOST_DEVICE constexpr PixelSeeds pixel_seeds(std::uint64_t seed, samplers::Decorrelation decorrelation,
                                                    std::uint64_t pixel) noexcept {
  const std::uint64_t own = pixel_seed(seed, pixel);
  return {decorrelation == samplers::Decorrelation::scramble ? own : mix64(seed ^ 0x94D049BB133111EBull),
          decorrelation == samplers::Decorrelation::shift ? (own ^ 0x2545F4914F6CDD1Dull) | 1u : 0};
}

/// The keys of dimension pair `pair` of a pixel whose seed is `base` (see the file
/// comment): the index shuffle, and the scramble of each axis.
struct PairKeys {
  std::uint64_t pair;
  FREQMC_HOST_DEVICE constexpr std::uint32_t shuffle() const noexcept { return static_cast<std::uint32_t>(pair >> 32); }
  FREQMC_HOST_DEVICE constexpr std::uint64_t axis(std::uint32_t a) const noexcept {
    return a != 0 ? pair * 0xD6E8FEB86659FD93ull : pair;
  }
};
FREQMC_HOST_DEVICE constexpr PairKeys pair_keys(std::uint64_t base, std::uint32_t pair) noexcept {
  return {mix64(base + (std::uint64_t{pair} + 1) * 0x9E3779B97F4A7C15ull)};
}

/// x + Δ mod 1 for x = a·2^-53 and Δ = the top 53 bits of `shift`: exact. Any other
/// x ∈ [0, 1) is first truncated to a = ⌊x·2^53⌋ (x·2^53 is exact, a scaling by a power
/// of two, and no addition follows it, so no contraction can change a).
FREQMC_HOST_DEVICE constexpr double shift_mod_one(double x, std::uint64_t shift) noexcept {
  const auto a = static_cast<std::uint64_t>(x * 0x1.0p53);
  return static_cast<double>((a + (shift >> 11)) & ((std::uint64_t{1} << 53) - 1)) * 0x1.0p-53;
}

/// The Cranley–Patterson shift (a 64-bit fraction) of one dimension of a pixel whose
/// shift seed is `shift_seed`; 0 for seed 0 (no shift), without a branch.
FREQMC_HOST_DEVICE constexpr std::uint64_t pixel_shift(std::uint64_t shift_seed, std::uint32_t dimension) noexcept {
  return mix64(shift_seed + (std::uint64_t{dimension} + 1) * 0xBF58476D1CE4E5B9ull) &
         (0 - std::uint64_t{shift_seed != 0});
}

/// x + the shift of (seeds, dimension) mod 1, or x when seeds.shift is 0.
FREQMC_HOST_DEVICE constexpr double shift_value(double x, std::uint64_t shift_seed, std::uint32_t dimension) noexcept {
  return shift_seed == 0 ? x : shift_mod_one(x, pixel_shift(shift_seed, dimension));
}

}  // namespace detail
}  // namespace freqmc
