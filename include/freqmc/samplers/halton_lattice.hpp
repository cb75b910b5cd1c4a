// SPDX-License-Identifier: MIT
// freqmc/samplers/halton_lattice.hpp — Halton and the extensible rank-1 lattice
// through the per-pixel query API (see pixel.hpp).
//
// HaltonSampler: value(pixel, i, d) is coordinate d of Halton point i, base p_d (2, 3,
// 5, …, d < 1024), randomized by the pixel's seed (Owen scrambling by default, or
// random digit permutations). A dimension pair (2k, 2k + 1) is the 2-D Halton pattern
// in bases (p_2k, p_2k+1), each dimension with its own key; higher bases stratify only
// from b² samples on, which Owen scrambling keeps from showing as structure.
// LatticeSampler: coordinate d of point i of the Cools–Kuo–Nuyens lattice sequence
// (d < 3600), under a toroidal shift: its randomization. Every power-of-two prefix
// 2^m is a rank-1 lattice of 2^m points.
// Both cost what their per-value functions cost (sequences/halton.hpp, lattice.hpp):
// constant time, no allocation, trivially copyable, thread-safe.
#pragma once

#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/samplers/draws.hpp"
#include "freqmc/samplers/pixel.hpp"
#include "freqmc/sequences/halton.hpp"
#include "freqmc/sequences/lattice.hpp"
#include "freqmc/sequences/seeding.hpp"

namespace freqmc {
namespace samplers {

/// The Halton sequence through value(pixel, index, dimension): coordinate d of point i
/// is φ_{p_d}(i), base p_d the d-th prime (d < 1024), randomized by the pixel's seed.
class HaltonSampler : public PixelDraws<HaltonSampler>, public SamplerSeed {
 public:
  /// How the sequence is randomized.
  using Randomization = HaltonRandomization;

  /// @param seed the sampler's seed.
  /// @param decorrelation how pixels differ.
  /// @param randomization Owen's scrambling, random digit permutations, or none.
  /// @pre decorrelation and randomization are enumerators (throws freqmc::invalid_argument).
  /// @pre without randomization, decorrelation is Decorrelation::shared (throws
  ///      freqmc::invalid_argument).
  explicit HaltonSampler(std::uint64_t seed = 0, Decorrelation decorrelation = Decorrelation::scramble,
                         Randomization randomization = Randomization::owen)
      : SamplerSeed(seed, decorrelation), randomization_(randomization) {
    detail::check_enum(randomization, 3, "the Halton randomization");
    if (randomization == Randomization::none && decorrelation != Decorrelation::shared)
      detail::fail("a Halton sampler without randomization is one sequence for every pixel: use Decorrelation::shared");
  }

  /// Sample `index` of `pixel`, coordinate `dimension` < 1024 (FREQMC_ASSERT), in [0, 1).
  /// @param pixel the pixel.
  /// @param index the sample index (any).
  /// @param dimension the dimension.
  /// @pre dimension < 1024 (FREQMC_ASSERT).
  /// @return φ_{p_d}(index), randomized (then shifted under Decorrelation::shift).
  double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    FREQMC_ASSERT(dimension < detail::kHaltonDimensions);
    const auto seeds = pixel_seeds(pixel);
    return detail::shift_value(detail::halton_value(index, dimension, randomization_, seeds.base), seeds.shift, dimension);
  }

  /// @return 32.
  static constexpr int index_bits() noexcept { return 32; }
  /// @return 2^32.
  static constexpr std::uint64_t samples_per_pixel() noexcept { return std::uint64_t{1} << 32; }
  /// One per prime 2 … 8161.
  /// @return 1024.
  static constexpr std::uint64_t dimensions() noexcept { return detail::kHaltonDimensions; }
  /// @return the randomization.
  Randomization randomization() const noexcept { return randomization_; }

 private:
  Randomization randomization_;
};

/// The Cools–Kuo–Nuyens extensible lattice sequence through value(pixel, index,
/// dimension): coordinate d of point i is frac(φ_2(i)·z_d + Δ_d), d < 3600, under a
/// toroidal shift Δ.
class LatticeSampler : public PixelDraws<LatticeSampler>, public SamplerSeed {
 public:
  /// The shift is the lattice's randomization: `scramble` draws one per pixel,
  /// `shift` adds a per-pixel shift to the shared one (the same distribution), and
  /// `shared` shifts every pixel alike.
  /// @param seed the sampler's seed.
  /// @param decorrelation how pixels differ.
  /// @pre decorrelation is one of the three enumerators (throws freqmc::invalid_argument).
  explicit LatticeSampler(std::uint64_t seed = 0, Decorrelation decorrelation = Decorrelation::scramble)
      : SamplerSeed(seed, decorrelation) {
  }

  /// Sample `index` of `pixel`, coordinate `dimension` < 3600 (FREQMC_ASSERT), in [0, 1).
  /// @param pixel the pixel.
  /// @param index the sample index (any).
  /// @param dimension the dimension.
  /// @pre dimension < 3600 (FREQMC_ASSERT).
  /// @return frac(φ_2(index)·z_d + Δ_d) (then shifted under Decorrelation::shift).
  double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    FREQMC_ASSERT(dimension < detail::kLatticeSequenceDimensions);
    const auto seeds = pixel_seeds(pixel);
    return detail::shift_value(detail::lattice_sequence_value(index, dimension, seeds.base), seeds.shift, dimension);
  }

  /// @return 32.
  static constexpr int index_bits() noexcept { return 32; }
  /// @return 2^32.
  static constexpr std::uint64_t samples_per_pixel() noexcept { return std::uint64_t{1} << 32; }
  /// The generating vector's 3600 components.
  /// @return 3600.
  static constexpr std::uint64_t dimensions() noexcept { return detail::kLatticeSequenceDimensions; }
};

}  // namespace samplers
}  // namespace freqmc
