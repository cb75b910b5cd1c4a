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
//   pair_float(pixel, index, pair)        the same as floats, never 1.0f;
//   fill(pixel, block, out, capacity)     a block of samples × dimensions (SampleBlock)
//                                         into a buffer of doubles or floats, bit for
//                                         bit value() (value_float()), compiled for
//                                         AVX2 besides the build's target and chosen
//                                         by the running CPU (sequences/cpu_dispatch.hpp):
//                                         the renderer's draw in a binary built for
//                                         generic x86-64.
// They come from PixelDraws (CRTP), which derives them from value(); a sampler that
// has a faster route defines its own, which hides the generic one.
#pragma once

#include <cstddef>
#include <cstdint>

#include "freqmc/samplers/pixel_key.hpp"
#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/config.hpp"
#include "freqmc/sequences/cpu_dispatch.hpp"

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

/// A block of a pixel's samples: indices first_index … first_index + samples − 1,
/// dimensions first_dimension … first_dimension + dimensions − 1, as fill() writes it:
/// sample by sample, each sample's dimensions side by side (out[s·dimensions + d]).
///   SampleBlock::of_samples(0, 16).with_dimensions(0, 8)   16 samples of 8 dimensions
struct SampleBlock {
  /// The first sample index.
  std::uint32_t first_index = 0;
  /// How many samples.
  std::uint32_t samples = 1;
  /// The first dimension.
  std::uint32_t first_dimension = 0;
  /// How many dimensions each sample has.
  std::uint32_t dimensions = 1;

  /// Samples first … first + count − 1, dimension 0 only.
  /// @param first the first sample index.
  /// @param count how many samples.
  /// @return the block.
  static constexpr SampleBlock of_samples(std::uint32_t first, std::uint32_t count) noexcept {
    return {first, count, 0, 1};
  }
  /// This block's samples, dimensions first … first + count − 1.
  /// @param first the first dimension.
  /// @param count how many dimensions.
  /// @return the block.
  constexpr SampleBlock with_dimensions(std::uint32_t first, std::uint32_t count) const noexcept {
    return {first_index, samples, first, count};
  }
  /// @return samples × dimensions: the values the block holds.
  constexpr std::size_t size() const noexcept { return std::size_t{samples} * dimensions; }
};

}  // namespace samplers

namespace detail {

/// A draw as the type of the buffer it goes into: the double, or the float that is
/// never 1.
FREQMC_HOST_DEVICE inline void store_draw(double x, double& out) noexcept { out = x; }
FREQMC_HOST_DEVICE inline void store_draw(double x, float& out) noexcept { out = float_below_one(x); }

/// fill()'s loop. Dimensions go in chunks of 8 (the 32-bit lanes of an AVX2 register),
/// the samples of one chunk innermost but one: a chunk's per-dimension keys do not
/// depend on the sample, and a loop of 8 is what compilers vectorize at -O2 too. A
/// last, partial chunk computes its missing lanes at the block's last dimension (a
/// valid one) and keeps only the lanes it has.
template <class Sampler, class T>
FREQMC_ALWAYS_INLINE void fill_loop(const Sampler& s, samplers::Pixel pixel, samplers::SampleBlock block,
                                    T* out) FREQMC_NOEXCEPT {
  constexpr std::uint32_t kLanes = 8;
  const std::uint32_t n = block.dimensions;
  const std::uint32_t last = block.first_dimension + (n - 1);
  for (std::uint32_t c = 0; c < n; c += kLanes) {
    const std::uint32_t first = block.first_dimension + c;
    if (n - c >= kLanes) {
      for (std::uint32_t i = 0; i < block.samples; ++i) {
        T* row = out + std::size_t{i} * n + c;
        for (std::uint32_t l = 0; l < kLanes; ++l) store_draw(s.value(pixel, block.first_index + i, first + l), row[l]);
      }
    } else {
      for (std::uint32_t i = 0; i < block.samples; ++i) {
        T lanes[kLanes];
        for (std::uint32_t l = 0; l < kLanes; ++l) {
          const std::uint32_t d = first + l;
          store_draw(s.value(pixel, block.first_index + i, d < last ? d : last), lanes[l]);
        }
        T* row = out + std::size_t{i} * n + c;
        for (std::uint32_t l = 0; l < n - c; ++l) row[l] = lanes[l];
      }
    }
  }
}

/// fill()'s loop for the build's target and, where FREQMC_CPU_DISPATCH, for AVX2; and
/// the choice between them. Tests call both versions directly.
template <class Sampler, class T>
void fill_baseline(const Sampler& s, samplers::Pixel pixel, samplers::SampleBlock block, T* out) FREQMC_NOEXCEPT {
  fill_loop(s, pixel, block, out);
}
#if FREQMC_CPU_DISPATCH
template <class Sampler, class T>
FREQMC_TARGET_AVX2 __attribute__((noinline)) void fill_avx2(const Sampler& s, samplers::Pixel pixel,
                                                            samplers::SampleBlock block, T* out) FREQMC_NOEXCEPT {
  fill_loop(s, pixel, block, out);
}
#endif
template <class Sampler, class T>
void fill_block(const Sampler& s, samplers::Pixel pixel, samplers::SampleBlock block, T* out,
                std::size_t capacity) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(capacity >= block.size());
  // Neither the indices nor the dimensions wrap past 2^32 − 1.
  FREQMC_ASSERT(block.samples == 0 || block.first_index + (block.samples - 1) >= block.first_index);
  FREQMC_ASSERT(block.dimensions == 0 || block.first_dimension + (block.dimensions - 1) >= block.first_dimension);
  (void)capacity;
#if FREQMC_CPU_DISPATCH
  if (cpu_runs_avx2()) {
    fill_avx2(s, pixel, block, out);
    return;
  }
#endif
  fill_baseline(s, pixel, block, out);
}

}  // namespace detail

namespace samplers {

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
  /// The block's values: out[s·block.dimensions + d] = value(pixel, block.first_index +
  /// s, block.first_dimension + d), bit for bit, for s < block.samples and
  /// d < block.dimensions. One call for many values: where FREQMC_CPU_DISPATCH, it runs
  /// an AVX2 version on a CPU that has AVX2, whatever the build's target.
  /// @param pixel the pixel.
  /// @param block the samples and dimensions.
  /// @param out the buffer, block.size() values.
  /// @param capacity how many values `out` holds.
  /// @pre capacity ≥ block.size(); the block's indices and dimensions do not wrap past
  ///      2^32 − 1; Derived::value()'s preconditions for each (FREQMC_ASSERT).
  void fill(Pixel pixel, SampleBlock block, double* out, std::size_t capacity) const FREQMC_NOEXCEPT {
    detail::fill_block(self(), pixel, block, out, capacity);
  }
  /// The same as floats: value_float() of each, never 1.0f.
  /// @param pixel the pixel.
  /// @param block the samples and dimensions.
  /// @param out the buffer, block.size() values.
  /// @param capacity how many values `out` holds.
  /// @pre as fill() of doubles.
  void fill(Pixel pixel, SampleBlock block, float* out, std::size_t capacity) const FREQMC_NOEXCEPT {
    detail::fill_block(self(), pixel, block, out, capacity);
  }

 private:
  const Derived& self() const noexcept { return static_cast<const Derived&>(*this); }
};

}  // namespace samplers
}  // namespace freqmc
