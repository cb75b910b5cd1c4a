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
#include "freqmc/patterns/sobol.hpp"
#include "freqmc/samplers/pixel.hpp"

namespace freqmc {
namespace samplers {

/// Owen-scrambled Sobol' through value(pixel, index, dimension). The randomization is
/// a template parameter so that the renderer's path (owen_fast) carries no switch;
/// SobolSampler is that one, and the others serve analyses (owen is the exact
/// reference, 35× slower; digital_shift the cheap one; none the plain sequence).
template <patterns::SobolRandomization R>
class BasicSobolSampler {
 public:
  static constexpr patterns::SobolRandomization randomization = R;
  class PixelSequence;

  explicit BasicSobolSampler(std::uint64_t seed = 0, Decorrelation decorrelation = default_decorrelation())
      : seed_(seed), decorrelation_(decorrelation) {
    detail::check_decorrelation(decorrelation);
    if (R == patterns::SobolRandomization::none && decorrelation != Decorrelation::shared)
      detail::fail("a Sobol' sampler without randomization is one sequence for every pixel: use Decorrelation::shared");
    if (R == patterns::SobolRandomization::none) detail::sobol_matrices();  // built now, not in a query
  }

  /// The samples of one pixel: value(pixel, i, d) is at(pixel).value(i, d). A renderer
  /// that draws many samples of a pixel takes its sequence once.
  PixelSequence at(Pixel pixel) const noexcept;

  /// Sample `index` of `pixel`, coordinate `dimension`, in [0, 1); without
  /// randomization, dimension < 1024. Branch-free: a renderer's loop over dimensions
  /// vectorizes.
  double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const {
    return at(pixel).value(index, dimension);
  }

  std::uint64_t seed() const noexcept { return seed_; }
  Decorrelation decorrelation() const noexcept { return decorrelation_; }
  /// Indices are below 2^index_bits() (what ZOrder divides between pixels).
  static constexpr int index_bits() noexcept { return 32; }

 private:
  static constexpr Decorrelation default_decorrelation() noexcept {
    return R == patterns::SobolRandomization::none ? Decorrelation::shared : Decorrelation::scramble;
  }
  std::uint64_t seed_;
  Decorrelation decorrelation_;
};

template <patterns::SobolRandomization R>
class BasicSobolSampler<R>::PixelSequence {
 public:
  double value(std::uint32_t index, std::uint32_t dimension) const {
    using patterns::SobolRandomization;
    if constexpr (R == SobolRandomization::none) {
      if (dimension >= static_cast<std::uint32_t>(detail::kSobolDimensions))
        detail::fail("the Sobol' sequence has ", detail::kSobolDimensions, " dimensions; dimension ", dimension, " was asked for");
      return detail::fraction_from_bits(detail::sobol_bits(index, detail::sobol_matrices().v[dimension]), 0);
    } else {
      // The pair's seed: its high half shuffles the index (Burley's shuffle: a nested
      // scramble of the index, done as the Laine–Karras permutation of its reversed
      // bits), its low half scrambles axis 0, and a multiple of it axis 1.
      const std::uint64_t pair = detail::mix64(base_ + (std::uint64_t{dimension >> 1} + 1) * 0x9E3779B97F4A7C15ull);
      const std::uint32_t j = detail::reverse_bits(
          detail::laine_karras_permutation(detail::reverse_bits(index), static_cast<std::uint32_t>(pair >> 32)));
      // The digits of Sobol' dimension 0 or 1 at j, bit-reversed (the form the
      // scramble takes): dimension 0 is reverse(j), so its reversed digits are j.
      const bool second = (dimension & 1u) != 0;
      const std::uint32_t reversed = second ? detail::sobol_second_dimension_reversed(j) : j;
      const std::uint64_t key = second ? pair * 0xD6E8FEB86659FD93ull : pair;
      std::uint32_t digits = 0;
      std::uint64_t low = 0;
      if constexpr (R == SobolRandomization::owen_fast) {
        digits = detail::reverse_bits(detail::laine_karras_permutation(reversed, static_cast<std::uint32_t>(key)));
        // Digits below 2^-32, hashed from the scrambled ones (they matter below 2^-32 only).
        low = ((std::uint64_t{digits} ^ key) * 0x9E3779B97F4A7C15ull) >> 43;
      } else if constexpr (R == SobolRandomization::owen) {
        const std::uint32_t x = detail::reverse_bits(reversed);
        digits = detail::owen_scramble_exact(x, key);
        low = detail::scrambled_low_digits(x, key);
      } else {  // digital shift
        digits = detail::reverse_bits(reversed) ^ static_cast<std::uint32_t>(key >> 32);
        low = key;
      }
      // The Cranley–Patterson shift, 0 unless Decorrelation::shift: added to the 53-bit
      // fixed-point value mod 1, without a branch (which would keep loops scalar).
      const std::uint64_t delta = detail::pixel_shift(shift_, dimension);
      return detail::unit_from_53_bits(((std::uint64_t{digits} << 21) | (low & 0x1FFFFFu)) + (delta >> 11));
    }
  }

 private:
  friend class BasicSobolSampler;
  std::uint64_t base_ = 0;    // the seed pairs are drawn from
  std::uint64_t shift_ = 0;  // per-pixel Cranley–Patterson shifts (0: none)
};

// Without branches, so that value() stays branch-free and vectorizable.
template <patterns::SobolRandomization R>
typename BasicSobolSampler<R>::PixelSequence BasicSobolSampler<R>::at(Pixel pixel) const noexcept {
  PixelSequence s;
  const auto seeds = detail::pixel_seeds(seed_, decorrelation_, pixel.key);
  s.base_ = seeds.base;
  s.shift_ = seeds.shift;
  return s;
}

/// The renderer's sampler: Burley's hash-based Owen scrambling.
using SobolSampler = BasicSobolSampler<patterns::SobolRandomization::owen_fast>;

}  // namespace samplers
}  // namespace freqmc
