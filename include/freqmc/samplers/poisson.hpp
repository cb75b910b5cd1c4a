// SPDX-License-Identifier: MIT
// freqmc/samplers/poisson.hpp — independent samples through the per-pixel query API
// (see pixel.hpp): PoissonSampler, every value an independent uniform,
// Philox4x32-10 of (pixel's seed, index, dimension): the baseline, E|Ŝ(k)|² = 1/N at
// every k ≠ 0 (the paper's Poisson sampling, Durand 2011 §2.4).
#pragma once

#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/samplers/draws.hpp"
#include "freqmc/samplers/pixel.hpp"
#include "freqmc/sequences/philox.hpp"
#include "freqmc/sequences/seeding.hpp"

namespace freqmc {
namespace samplers {

/// Independent uniform values: plain Monte Carlo through the query API.
class PoissonSampler : public PixelDraws<PoissonSampler>, public SamplerSeed {
 public:
  /// @param seed the sampler's seed.
  /// @param decorrelation how pixels differ.
  /// @pre decorrelation is one of the three enumerators (throws freqmc::invalid_argument).
  explicit PoissonSampler(std::uint64_t seed = 0, Decorrelation decorrelation = Decorrelation::scramble)
      : SamplerSeed(seed, decorrelation) {
  }

  /// Sample `index` of `pixel`, coordinate `dimension`: no precondition.
  /// @param pixel the pixel.
  /// @param index the sample index (any).
  /// @param dimension the dimension (any).
  /// @return value `index` of the pixel's stream of `dimension`, uniform on [0, 1) (then
  ///         shifted under Decorrelation::shift).
  double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const noexcept {
    const auto seeds = pixel_seeds(pixel);
    const double u = detail::uniform_from_bits(detail::stream_bits(seeds.base, 0, dimension, StreamDomain::pattern, index));
    return detail::shift_value(u, seeds.shift, dimension);
  }

  /// Any index and dimension (2^32 of each).
  /// @return 32.
  static constexpr int index_bits() noexcept { return 32; }
  /// @return 2^32.
  static constexpr std::uint64_t samples_per_pixel() noexcept { return std::uint64_t{1} << 32; }
  /// @return 2^32.
  static constexpr std::uint64_t dimensions() noexcept { return std::uint64_t{1} << 32; }
};

/// The former name of PoissonSampler.
using IndependentSampler [[deprecated("freqmc: IndependentSampler is PoissonSampler (the paper's word)")]] = PoissonSampler;

}  // namespace samplers
}  // namespace freqmc
