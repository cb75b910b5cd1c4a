// SPDX-License-Identifier: MIT
// freqmc/samplers/draws.hpp — the draws a renderer makes besides value(): a float
// that is never 1, 32 random bits, and a 2-D pair per call.
//
// Every sampler of this directory has, besides value(pixel, index, dimension):
//   value_float(pixel, index, dimension)  the float nearest value(), except that it is
//                                         never 1.0f (a plain float(value) rounds to 1
//                                         for value ≥ 1 − 2^-25);
//   value_bits(pixel, index, dimension)   ⌊value·2^32⌋, a 32-bit integer draw (for
//                                         Sobol' and PMJ02, the scrambled digits);
//   pair(pixel, index, pair)              dimensions 2·pair and 2·pair + 1 as a
//                                         Point2<double>, bit for bit the two values;
//                                         Sobol' and PMJ02 compute the pair's keys and
//                                         shuffle once;
//   pair_float(pixel, index, pair)        the same as floats, never 1.0f.
// They come from PixelDraws (CRTP), which derives them from value(); a sampler that
// has a faster route defines its own, which hides the generic one.
#pragma once

#include <cstdint>

#include "freqmc/samplers/pixel_key.hpp"
#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/config.hpp"

namespace freqmc {
namespace samplers {

/// Two coordinates of a sample: dimensions 2·pair (x) and 2·pair + 1 (y).
template <class T>
struct Point2 {
  /// Dimension 2·pair.
  T x;
  /// Dimension 2·pair + 1.
  T y;
};

/// The draws of the file comment, from Derived's value() (and Derived's pair(), if it
/// has its own).
/// @tparam Derived the sampler (CRTP), with value(pixel, index, dimension).
template <class Derived>
class PixelDraws {
 public:
  /// value() as a float in [0, 1): nearest, but never 1.0f.
  /// @param pixel the pixel.
  /// @param index the sample index.
  /// @param dimension the dimension.
  /// @pre Derived::value()'s preconditions (FREQMC_ASSERT).
  /// @return float(value()), or 1 − 2^-24 where that rounds to 1.
  float value_float(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    return detail::float_below_one(self().value(pixel, index, dimension));
  }
  /// ⌊value()·2^32⌋: 32 random bits.
  /// @param pixel the pixel.
  /// @param index the sample index.
  /// @param dimension the dimension.
  /// @pre Derived::value()'s preconditions (FREQMC_ASSERT).
  /// @return ⌊value(pixel, index, dimension)·2^32⌋.
  std::uint32_t value_bits(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    return detail::digits_of_unit(self().value(pixel, index, dimension));
  }
  /// Dimensions 2·pair and 2·pair + 1; pair < 2^31 (FREQMC_ASSERT).
  /// @param pixel the pixel.
  /// @param index the sample index.
  /// @param pair the dimension pair.
  /// @pre pair < 2^31, and Derived::value()'s preconditions (FREQMC_ASSERT).
  /// @return {value(pixel, index, 2·pair), value(pixel, index, 2·pair + 1)}, bit for bit.
  Point2<double> pair(Pixel pixel, std::uint32_t index, std::uint32_t pair) const FREQMC_NOEXCEPT {
    FREQMC_ASSERT(pair < (1u << 31));
    return {self().value(pixel, index, 2 * pair), self().value(pixel, index, 2 * pair + 1)};
  }
  /// pair() as floats in [0, 1), never 1.0f.
  /// @param pixel the pixel.
  /// @param index the sample index.
  /// @param pair the dimension pair.
  /// @pre as pair() (FREQMC_ASSERT).
  /// @return both coordinates of Derived's pair() as value_float() rounds them.
  Point2<float> pair_float(Pixel pixel, std::uint32_t index, std::uint32_t pair) const FREQMC_NOEXCEPT {
    const Point2<double> p = self().pair(pixel, index, pair);
    return {detail::float_below_one(p.x), detail::float_below_one(p.y)};
  }

 private:
  const Derived& self() const noexcept { return static_cast<const Derived&>(*this); }
};

}  // namespace samplers
}  // namespace freqmc
