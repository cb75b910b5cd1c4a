// SPDX-License-Identifier: MIT
// freqmc/samplers/sobol.hpp — Owen-scrambled Sobol' through the per-pixel query API.
//
// Dimension pair p of sample i of a pixel is point j of Sobol' dimensions (0, 1),
// where j is i under Burley's shuffle with the pair's own seed (so pairs are
// decorrelated), and each coordinate is scrambled with a seed of its own
// (B. Burley, "Practical hash-based Owen scrambling", JCGT 9(4), 2020, §4–§5).
// Dimensions 0 and 1 of Sobol' are a (0, 2)-sequence, so every aligned block of 2^m
// samples of any pair of any pixel is a (0, m, 2)-net under shared and scramble (a
// Cranley–Patterson shift, Decorrelation::shift, does not keep nets nets).
// With randomization none the sampler is the plain sequence: value(·, i, d) is point i
// of Sobol' dimension d < 1024, the same for every pixel (no padding, no shuffle).
#pragma once

#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/samplers/draws.hpp"
#include "freqmc/samplers/pixel.hpp"
#include "freqmc/sequences/seeding.hpp"
#include "freqmc/sequences/sobol.hpp"

namespace freqmc {
namespace samplers {

using freqmc::SobolRandomization;

/// Owen-scrambled Sobol' through value(pixel, index, dimension). The randomization is
/// a template parameter so that the renderer's path (owen_fast) carries no switch;
/// SobolSampler is that one, and the others serve analyses (owen is the exact
/// reference, 35× slower; digital_shift the cheap one; none the plain sequence).
/// @tparam R the randomization.
template <SobolRandomization R>
class BasicSobolSampler : public PixelDraws<BasicSobolSampler<R>>, public SamplerSeed {
 public:
  /// The randomization, R.
  static constexpr SobolRandomization randomization = R;
  /// The samples of one pixel (at()).
  class PixelSequence;

  /// @param seed the sampler's seed.
  /// @param decorrelation how pixels differ: shared without randomization, scramble by
  ///        default otherwise.
  /// @pre decorrelation is one of the three enumerators (throws freqmc::invalid_argument).
  /// @pre without randomization, decorrelation is Decorrelation::shared (throws
  ///      freqmc::invalid_argument).
  explicit BasicSobolSampler(std::uint64_t seed = 0, Decorrelation decorrelation = default_decorrelation())
      : SamplerSeed(seed, decorrelation) {
    if (R == SobolRandomization::none && decorrelation != Decorrelation::shared)
      detail::fail("a Sobol' sampler without randomization is one sequence for every pixel: use Decorrelation::shared");
    if (R == SobolRandomization::none) detail::sobol_matrices();  // built now, not in a query
  }

  /// The samples of one pixel: value(pixel, i, d) is at(pixel).value(i, d). A renderer
  /// that draws many samples of a pixel takes its sequence once.
  /// @param pixel the pixel.
  /// @return the pixel's sequence (its keys, hashed once).
  PixelSequence at(Pixel pixel) const noexcept;

  /// Sample `index` of `pixel`, coordinate `dimension`, in [0, 1); without
  /// randomization, dimension < 1024 (FREQMC_ASSERT; without assertions a larger one
  /// reads dimension mod 1024). Branch-free and in 32-bit arithmetic: a renderer's loop
  /// over dimensions vectorizes (8 lanes on AVX2).
  /// @param pixel the pixel.
  /// @param index the sample index (any).
  /// @param dimension the dimension.
  /// @pre without randomization, dimension < 1024 (FREQMC_ASSERT).
  /// @return at(pixel).value(index, dimension).
  FREQMC_ALWAYS_INLINE double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    return at(pixel).value(index, dimension);
  }
  /// The top 32 digits of value(): the scrambled Sobol' digits (plus the shift).
  /// @param pixel the pixel.
  /// @param index the sample index (any).
  /// @param dimension the dimension.
  /// @pre without randomization, dimension < 1024 (FREQMC_ASSERT).
  /// @return ⌊value()·2^32⌋.
  std::uint32_t value_bits(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    return at(pixel).fixed(index, dimension).digits;
  }
  /// Dimensions 2·pair and 2·pair + 1, the pair's keys and shuffle computed once; the
  /// same bits as two value() calls. pair < 2^31 (FREQMC_ASSERT).
  /// @param pixel the pixel.
  /// @param index the sample index (any).
  /// @param pair the dimension pair.
  /// @pre pair < 2^31, and without randomization 2·pair + 1 < 1024 (FREQMC_ASSERT).
  /// @return {value(pixel, index, 2·pair), value(pixel, index, 2·pair + 1)}.
  Point2<double> pair(Pixel pixel, std::uint32_t index, std::uint32_t pair) const FREQMC_NOEXCEPT {
    return at(pixel).pair(index, pair);
  }

  /// Indices are below 2^index_bits() (what ZOrder divides between pixels).
  /// @return 32.
  static constexpr int index_bits() noexcept { return 32; }
  /// @return 2^32.
  static constexpr std::uint64_t samples_per_pixel() noexcept { return std::uint64_t{1} << 32; }
  /// 1024 dimensions without randomization (the direction numbers), any with.
  /// @return 1024 or 2^32.
  static constexpr std::uint64_t dimensions() noexcept {
    return R == SobolRandomization::none ? std::uint64_t{detail::kSobolDimensions} : std::uint64_t{1} << 32;
  }
  /// Every aligned block of 2^m samples of a pair is a (0, m, 2)-net (what ZOrder needs).
  static constexpr bool aligned_blocks_are_nets = true;

 private:
  static constexpr Decorrelation default_decorrelation() noexcept {
    return R == SobolRandomization::none ? Decorrelation::shared : Decorrelation::scramble;
  }
};

/// The samples of one pixel of a BasicSobolSampler: its keys, hashed once.
template <SobolRandomization R>
class BasicSobolSampler<R>::PixelSequence {
 public:
  /// Sample `index`, coordinate `dimension`, in [0, 1).
  /// @param index the sample index (any).
  /// @param dimension the dimension.
  /// @pre without randomization, dimension < 1024 (FREQMC_ASSERT).
  /// @return fixed(index, dimension) as a double, exactly.
  FREQMC_ALWAYS_INLINE double value(std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    return detail::fraction_from_bits(fixed(index, dimension));
  }

  /// Sample `index`, coordinate `dimension`, as a 53-bit fraction.
  /// @param index the sample index (any).
  /// @param dimension the dimension.
  /// @pre without randomization, dimension < 1024 (FREQMC_ASSERT).
  /// @return the fraction (digits·2^21 + low)·2^-53: the scrambled Sobol' digits (plus
  ///         the shift) and the 21 below them.
  FREQMC_ALWAYS_INLINE detail::Fixed53 fixed(std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    if constexpr (R == SobolRandomization::none) {
      FREQMC_ASSERT(dimension < static_cast<std::uint32_t>(detail::kSobolDimensions));
      // Past the table (a build without assertions), dimension mod 1024: never memory
      // outside it.
      const std::uint32_t d = dimension % static_cast<std::uint32_t>(detail::kSobolDimensions);
      return {detail::sobol_bits(index, detail::sobol_matrices().v[d]), 0};
    } else {
      // The pair's keys (sequences/seeding.hpp): the index shuffled (Burley's shuffle),
      // then Sobol' dimension 0 or 1 at the shuffled index, in reversed digits (the
      // form the scramble takes: dimension 0 is reverse(j), so its reversed digits
      // are j), randomized with the axis's key. All 32-bit lanes.
      const std::uint32_t axis = dimension & 1u;
      const std::uint32_t pair = detail::pair_seed(base_, dimension >> 1);
      const std::uint32_t j = detail::shuffled_index(index, pair);
      // Dimension 1 or 0, by a mask: a select can stay a branch and keep loops scalar.
      const std::uint32_t reversed = j ^ ((detail::sobol_second_dimension_reversed(j) ^ j) & (0u - axis));
      detail::Fixed53 x = detail::sobol_randomized<R>(reversed, detail::axis_key(base_, pair, axis));
      // The Cranley–Patterson shift, 0 unless Decorrelation::shift: x + s·2^-32 mod 1
      // on the digits, without a branch (which keeps some loops scalar).
      x.digits += detail::dimension_shift(shift_, dimension);
      return x;
    }
  }

  /// Dimensions 2·pair and 2·pair + 1: the bits of value(index, 2·pair) and
  /// value(index, 2·pair + 1), the pair's seed and the shuffled index computed once.
  /// @param index the sample index (any).
  /// @param pair the dimension pair.
  /// @pre pair < 2^31, and without randomization 2·pair + 1 < 1024 (FREQMC_ASSERT).
  /// @return {value(index, 2·pair), value(index, 2·pair + 1)}.
  Point2<double> pair(std::uint32_t index, std::uint32_t pair) const FREQMC_NOEXCEPT {
    FREQMC_ASSERT(pair < (1u << 31));
    if constexpr (R == SobolRandomization::none) {
      return {value(index, 2 * pair), value(index, 2 * pair + 1)};
    } else {
      const std::uint32_t seed = detail::pair_seed(base_, pair);
      detail::Fixed53 x{}, y{};
      const std::uint32_t key = detail::axis_key(base_, seed, 0);
      detail::sobol_pair<R>(index, seed, key, detail::second_axis_key(key), x, y);
      if (shift_ != 0) {  // a pair draw is scalar code: a branch that skips two hashes
        x.digits += detail::dimension_shift(shift_, 2 * pair);
        y.digits += detail::dimension_shift(shift_, 2 * pair + 1);
      }
      return {detail::fraction_from_bits(x), detail::fraction_from_bits(y)};
    }
  }

 private:
  friend class BasicSobolSampler;
  std::uint64_t base_ = 0;    // the pixel's key, the pairs' keys are drawn from
  std::uint32_t shift_ = 0;  // the seed of its Cranley–Patterson shifts (0: none)
};

// Without branches, so that value() stays branch-free and vectorizable; inline (as
// the members defined in the class are), so that compilers inline it into loops.
template <SobolRandomization R>
inline typename BasicSobolSampler<R>::PixelSequence BasicSobolSampler<R>::at(Pixel pixel) const noexcept {
  PixelSequence s;
  const auto seeds = pixel_seeds(pixel);
  s.base_ = seeds.base;
  s.shift_ = seeds.shift;
  return s;
}

/// The renderer's sampler: Burley's hash-based Owen scrambling.
using SobolSampler = BasicSobolSampler<SobolRandomization::owen_fast>;

}  // namespace samplers
}  // namespace freqmc
