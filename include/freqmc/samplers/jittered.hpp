// SPDX-License-Identifier: MIT
// freqmc/samplers/jittered.hpp — jittered (stratified) samples through the per-pixel
// query API (see pixel.hpp): JitteredSampler, n × n strata per dimension pair (n²
// samples per pixel); sample i of pair p lies in stratum π_p(i) with a uniform offset
// inside it, π_p a random permutation of the n² strata drawn per pixel and pair, so
// that pairs are not correlated with each other (sample i does not sit in the same
// stratum of the lens and of the light).
#pragma once

#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/samplers/draws.hpp"
#include "freqmc/samplers/pixel.hpp"
#include "freqmc/sequences/cell.hpp"
#include "freqmc/sequences/permutation.hpp"
#include "freqmc/sequences/philox.hpp"
#include "freqmc/sequences/seeding.hpp"

namespace freqmc {
namespace samplers {

/// Jittered samples: n × n strata per dimension pair, samples_per_pixel = n².
class JitteredSampler : public PixelDraws<JitteredSampler>, public SamplerSeed {
 public:
  /// @param strata_per_axis n: n × n strata per dimension pair.
  /// @param seed the sampler's seed.
  /// @param decorrelation how pixels differ.
  /// @pre decorrelation is one of the three enumerators, and 1 ≤ n ≤ 65 535 (throws
  ///      freqmc::invalid_argument).
  JitteredSampler(std::uint32_t strata_per_axis, std::uint64_t seed = 0,
                    Decorrelation decorrelation = Decorrelation::scramble)
      : SamplerSeed(seed, decorrelation), n_(strata_per_axis) {
    if (n_ == 0 || n_ > 65535) detail::fail("a stratified sampler needs 1 to 65535 strata per axis; got ", n_);
  }

  /// Sample `index` < samples_per_pixel() (FREQMC_ASSERT) of `pixel`, coordinate
  /// `dimension`. Pair p's strata are permuted with the pair's key
  /// (sequences/seeding.hpp), the offsets drawn from the pixel's stream of `dimension`.
  /// @param pixel the pixel.
  /// @param index the sample index.
  /// @param dimension the dimension (any).
  /// @pre index < samples_per_pixel() = n² (FREQMC_ASSERT).
  /// @return a uniform point of the stratum π_p(index)'s interval on this axis, p = ⌊dimension/2⌋
  ///         (then shifted under Decorrelation::shift).
  double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    FREQMC_ASSERT(index < samples_per_pixel());
    const auto seeds = pixel_seeds(pixel);
    const std::uint32_t stratum =
        detail::permute(index, n_ * n_, detail::pair_keys(seeds.base, dimension >> 1).wide());
    const std::uint32_t cell = (dimension & 1u) ? stratum / n_ : stratum % n_;
    const double u = detail::uniform_from_bits(detail::stream_bits(seeds.base, 0, dimension, StreamDomain::pattern, index));
    const double x = detail::inside_stratum(cell, u, n_);
    return detail::shift_value(x, seeds.shift, dimension);
  }

  /// @return n.
  std::uint32_t strata_per_axis() const noexcept { return n_; }
  /// @return n².
  std::uint64_t samples_per_pixel() const noexcept { return std::uint64_t{n_} * n_; }
  /// Indices are below n² ≤ 2^index_bits() (the least such power).
  /// @return ⌈log2 n²⌉.
  int index_bits() const noexcept {
    int bits = 0;
    while ((std::uint64_t{1} << bits) < samples_per_pixel()) ++bits;
    return bits;
  }
  /// Any dimension: pairs, each with its own permutation of the strata.
  /// @return 2^32.
  static constexpr std::uint64_t dimensions() noexcept { return std::uint64_t{1} << 32; }

 private:
  std::uint32_t n_;
};

/// The former name of JitteredSampler.
using StratifiedSampler [[deprecated("freqmc: StratifiedSampler is JitteredSampler (the paper's word)")]] = JitteredSampler;

}  // namespace samplers
}  // namespace freqmc
