// SPDX-License-Identifier: MIT
// freqmc/samplers/pmj02.hpp — progressive multi-jittered (0, 2) samples through the
// per-pixel query API (see pixel.hpp).
//
// PMJ02 points are made by a sequential algorithm (Christensen, Kensler and
// Kilpatrick 2018), so the sampler reads one shared table of the first 2^m points
// (built once per process and size, never destroyed) and randomizes it per pixel and
// dimension pair the way that keeps nets nets: Burley's shuffle of the index within the
// table (aligned blocks onto aligned blocks) and a nested (Owen) scramble of each
// coordinate's top 32 binary digits (B. Burley, "Practical hash-based Owen
// scrambling", JCGT 9(4), 2020, applies the same recipe to PMJ02). Every aligned
// block of 2^k samples of a pixel's pair is then a (0, k, 2)-net, as in the table.
// value() is constant time and allocation-free; the sampler is a pointer and a few
// words, trivially copyable.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/samplers/draws.hpp"
#include "freqmc/samplers/pixel.hpp"
#include "freqmc/sequences/pmj.hpp"
#include "freqmc/sequences/scramble.hpp"
#include "freqmc/sequences/seeding.hpp"

namespace freqmc {
namespace detail {

/// The first 2^log2_count points of PMJ02 (seed 0, realization 0) as 53-bit fixed-point
/// pairs, shared by all samplers of that size.
struct Pmj02SharedTable {
  int log2_count;
  const std::uint64_t* xy;  // x, y of point i at 2i, 2i + 1 (x·2^53); never freed
};
template <int Level>
const Pmj02SharedTable& pmj02_table_of_level() {
  // A function-local static per level: built on first use, once, thread-safe (the
  // language's guarantee, no <mutex> in every includer), never destroyed. The
  // generator's own integers: no round trip through doubles.
  static const Pmj02SharedTable table = [] {
    detail::PmjCoordinates X, Y;
    pmj_generate(PmjVariant::zero_two, 0, 0, std::size_t{1} << Level, X, Y);
    auto* xy = new std::uint64_t[2 * X.size()];
    for (std::size_t i = 0; i < X.size(); ++i) {
      xy[2 * i] = X[i];
      xy[2 * i + 1] = Y[i];
    }
    return Pmj02SharedTable{Level, xy};
  }();
  return table;
}
template <std::size_t... Levels>
const Pmj02SharedTable& pmj02_table_dispatch(int log2_count, std::index_sequence<Levels...>) {
  using Table = const Pmj02SharedTable& (*)();
  static constexpr Table tables[] = {&pmj02_table_of_level<static_cast<int>(Levels)>...};
  return tables[log2_count]();
}
inline const Pmj02SharedTable& pmj02_shared_table(int log2_count) {
  if (log2_count < 0 || log2_count > kPmjMaxLevel)
    fail("a PMJ02 table holds 2^0 to 2^", kPmjMaxLevel, " points; log2_count = ", log2_count);
  return pmj02_table_dispatch(log2_count, std::make_index_sequence<kPmjMaxLevel + 1>{});
}

}  // namespace detail

namespace samplers {

/// Progressive multi-jittered (0, 2) samples through value(pixel, index, dimension):
/// one shared table of the first 2^m PMJ02 points (Christensen, Kensler & Kilpatrick
/// 2018), its index shuffled and its coordinates Owen-scrambled per pixel and dimension
/// pair (Burley 2020), so that every aligned block of 2^k samples of a pair is a
/// (0, k, 2)-net.
class Pmj02Sampler : public PixelDraws<Pmj02Sampler>, public SamplerSeed {
 public:
  /// Up to 2^log2_samples samples per pixel (default 2^16; the table takes
  /// 16·2^log2_samples bytes, once per process).
  /// @param seed the sampler's seed.
  /// @param decorrelation how pixels differ.
  /// @param log2_samples m: 2^m samples per pixel.
  /// @pre decorrelation is one of the three enumerators, and 0 ≤ log2_samples ≤ 24
  ///      (throws freqmc::invalid_argument).
  explicit Pmj02Sampler(std::uint64_t seed = 0, Decorrelation decorrelation = Decorrelation::scramble,
                        int log2_samples = 16)
      : SamplerSeed(seed, decorrelation) {
    if (log2_samples < 0 || log2_samples > 24)
      detail::fail("a PMJ02 sampler holds 2^0 to 2^24 samples per pixel; 2^", log2_samples, " asked for");
    table_ = &detail::pmj02_shared_table(log2_samples);
  }

  /// Sample `index` < samples_per_pixel() (FREQMC_ASSERT) of `pixel`, coordinate
  /// `dimension`, in [0, 1).
  /// @param pixel the pixel.
  /// @param index the sample index.
  /// @param dimension the dimension (any).
  /// @pre index < samples_per_pixel() (FREQMC_ASSERT).
  /// @return the pair's scrambled coordinate of the shuffled table point (plus the shift).
  double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    return detail::fraction_from_bits(fixed(pixel, index, dimension));
  }
  /// The top 32 digits of value(): the scrambled table digits (plus the shift).
  /// @param pixel the pixel.
  /// @param index the sample index.
  /// @param dimension the dimension (any).
  /// @pre index < samples_per_pixel() (FREQMC_ASSERT).
  /// @return ⌊value()·2^32⌋.
  std::uint32_t value_bits(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    return fixed(pixel, index, dimension).digits;
  }
  /// Dimensions 2·pair and 2·pair + 1, the pair's keys and shuffled index computed once:
  /// the bits of the two value() calls. pair < 2^31 (FREQMC_ASSERT).
  /// @param pixel the pixel.
  /// @param index the sample index.
  /// @param pair the dimension pair.
  /// @pre index < samples_per_pixel() and pair < 2^31 (FREQMC_ASSERT).
  /// @return {value(pixel, index, 2·pair), value(pixel, index, 2·pair + 1)}.
  Point2<double> pair(Pixel pixel, std::uint32_t index, std::uint32_t pair) const FREQMC_NOEXCEPT {
    FREQMC_ASSERT(index < samples_per_pixel());
    FREQMC_ASSERT(pair < (1u << 31));
    const auto seeds = pixel_seeds(pixel);
    const std::uint32_t seed = detail::pair_seed(seeds.base, pair);
    const std::uint32_t j = detail::shuffled_index(index, seed, table_->log2_count);
    const std::uint32_t key = detail::axis_key(seeds.base, seed, 0);
    return {detail::fraction_from_bits(coordinate(j, 0, key, seeds.shift, 2 * pair)),
            detail::fraction_from_bits(coordinate(j, 1, detail::second_axis_key(key), seeds.shift, 2 * pair + 1))};
  }

  /// @return 2^m.
  std::uint64_t samples_per_pixel() const noexcept { return std::uint64_t{1} << table_->log2_count; }
  /// Indices are below 2^index_bits() (what ZOrder divides between pixels).
  /// @return m.
  int index_bits() const noexcept { return table_->log2_count; }
  /// Any dimension: pairs of the table, each with its own shuffle and scramble.
  /// @return 2^32.
  static constexpr std::uint64_t dimensions() noexcept { return std::uint64_t{1} << 32; }
  /// Every aligned block of 2^m samples of a pair is a (0, m, 2)-net (what ZOrder needs).
  static constexpr bool aligned_blocks_are_nets = true;

 private:
  // Sample `index`, coordinate `dimension`, as a 53-bit fraction.
  detail::Fixed53 fixed(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    FREQMC_ASSERT(index < samples_per_pixel());
    const auto seeds = pixel_seeds(pixel);
    const std::uint32_t seed = detail::pair_seed(seeds.base, dimension >> 1);
    // Burley's shuffle within [0, 2^m): the nested scramble of the index's m digits.
    const std::uint32_t j = detail::shuffled_index(index, seed, table_->log2_count);
    return coordinate(j, dimension & 1u, detail::axis_key(seeds.base, seed, dimension & 1u), seeds.shift, dimension);
  }
  // Coordinate `axis` of table point j: its top 32 digits scrambled with `key` (the 21
  // below stay: the table's random offsets), then the dimension's shift.
  detail::Fixed53 coordinate(std::uint32_t j, std::uint32_t axis, std::uint32_t key, std::uint32_t shift_seed,
                             std::uint32_t dimension) const FREQMC_NOEXCEPT {
    const std::uint64_t fixed = table_->xy[2 * std::size_t{j} + axis];
    const std::uint32_t digits = detail::owen_scramble_fast(static_cast<std::uint32_t>(fixed >> 21), key);
    return {digits + detail::dimension_shift(shift_seed, dimension), static_cast<std::uint32_t>(fixed) & 0x1FFFFFu};
  }

  const detail::Pmj02SharedTable* table_ = nullptr;
};

}  // namespace samplers
}  // namespace freqmc
