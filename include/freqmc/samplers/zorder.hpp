// SPDX-License-Identifier: MIT
// freqmc/samplers/zorder.hpp — ZOrder<Sampler>: the pixels of a base-2 sampler along a
// scrambled Morton curve, so that the error is spread as blue noise on the screen.
//
// A. G. M. Ahmed and P. Wonka, "Screen-space blue-noise diffusion of Monte Carlo
// sampling error via hierarchical ordering of pixels" (SIGGRAPH Asia 2020): pixels
// ranked along a Morton (Z) curve whose quadtree is scrambled take consecutive blocks
// of samples_per_pixel samples of one sequence, so that every 2 × 2, 4 × 4, … block of
// pixels together holds a good pattern and the error is distributed as blue noise over
// the screen. For base-2 sequences (Sobol', PMJ02), whose aligned power-of-two blocks
// are nets. An adaptor rather than a fourth Decorrelation so that the other modes'
// value() stays branch-free (a branch to the z-order path keeps compilers from
// vectorizing).
#pragma once

#include <cstdint>
#include <type_traits>
#include <utility>

#include "freqmc/core/error.hpp"
#include "freqmc/samplers/draws.hpp"
#include "freqmc/samplers/pixel_key.hpp"
#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/hash.hpp"
#include "freqmc/sequences/scramble.hpp"
#include "freqmc/sequences/seeding.hpp"

namespace freqmc {
namespace detail {

/// Ahmed–Wonka's rank of a pixel: its Morton code's low `bits` bits (0 ≤ bits ≤ 32),
/// nested-scrambled so that every quadtree node keeps its pixels together in one
/// aligned range of ranks. The high bits name the pixel's tile (2^bits pixels):
/// `tile` is set to them, and the scramble differs from tile to tile. Pixels of
/// different tiles may share a rank: samplers randomize each tile on its own.
inline std::uint32_t z_order_rank(std::uint64_t seed, std::uint32_t x, std::uint32_t y, int bits, std::uint64_t& tile) noexcept {
  const std::uint64_t m = morton_code(x, y);
  tile = bits >= 64 ? 0 : m >> bits;
  if (bits == 0) return 0;
  const auto local = static_cast<std::uint32_t>(m & ((std::uint64_t{1} << bits) - 1));
  const auto tile_seed = static_cast<std::uint32_t>(hash_combine(seed ^ 0x2545F4914F6CDD1Dull, tile));
  return owen_scramble_fast(local << (32 - bits), tile_seed) >> (32 - bits);
}

/// Whether a sampler's aligned power-of-two blocks of samples are nets (what ZOrder
/// divides between pixels).
template <class Sampler, class = void>
struct has_net_blocks : std::false_type {};
template <class Sampler>
struct has_net_blocks<Sampler, std::void_t<decltype(Sampler::aligned_blocks_are_nets)>>
    : std::integral_constant<bool, Sampler::aligned_blocks_are_nets> {};

}  // namespace detail

namespace samplers {

/// Ahmed and Wonka's z-order over a base-2 sampler (SobolSampler, Pmj02Sampler) made
/// with Decorrelation::scramble: sample i of a pixel is sample rank·samples_per_pixel + i
/// of its tile's sequence, the rank being the pixel's place on a scrambled Morton
/// curve. A sampler's indices have index_bits() bits; each tile of
/// 2^(index_bits − log2 samples_per_pixel) pixels is one sequence with its own scramble
/// (the tile's key is what the sampler hashes), so no two pixels share samples.
/// @tparam Sampler a sampler with aligned_blocks_are_nets (SobolSampler, Pmj02Sampler).
template <class Sampler>
class ZOrder : public PixelDraws<ZOrder<Sampler>> {
  static_assert(::freqmc::detail::has_net_blocks<Sampler>::value,
                "freqmc: ZOrder needs a base-2 sampler whose aligned power-of-two blocks of samples are nets "
                "(aligned_blocks_are_nets: SobolSampler, Pmj02Sampler)");

 public:
  /// @param sampler the base-2 sampler whose sequences the tiles share out.
  /// @param samples_per_pixel the samples of each pixel, a power of two.
  /// @param seed the seed of the Morton curve's scramble.
  /// @pre sampler.decorrelation() is Decorrelation::scramble (throws freqmc::invalid_argument).
  /// @pre samples_per_pixel is a power of two ≥ 1, at most 2^sampler.index_bits() (throws
  ///      freqmc::invalid_argument).
  ZOrder(Sampler sampler, std::uint32_t samples_per_pixel, std::uint64_t seed = 0)
      : sampler_(sampler), seed_(seed) {
    if (sampler.decorrelation() != Decorrelation::scramble)
      ::freqmc::detail::fail("z-order needs a sampler made with Decorrelation::scramble (each tile its own scramble)");
    if (samples_per_pixel == 0 || (samples_per_pixel & (samples_per_pixel - 1)) != 0)
      ::freqmc::detail::fail("z-order needs samples_per_pixel, a power of two; got ", samples_per_pixel);
    log2_samples_ = __builtin_ctz(samples_per_pixel);
    rank_bits_ = sampler.index_bits() - log2_samples_;
    if (rank_bits_ < 0)
      ::freqmc::detail::fail("z-order: ", samples_per_pixel, " samples per pixel exceed the sampler's 2^",
                             sampler.index_bits());
  }

  /// Sample `index` < samples_per_pixel (FREQMC_ASSERT: a larger one would be a sample
  /// of the next pixel on the curve) of `pixel` (its x and y), coordinate `dimension`.
  /// @param pixel the pixel, Pixel::at(x, y).
  /// @param index the sample index.
  /// @param dimension the dimension.
  /// @pre index < samples_per_pixel() (FREQMC_ASSERT), and the sampler's value()
  ///      preconditions on the dimension (FREQMC_ASSERT).
  /// @return sample rank·samples_per_pixel() + index of the tile's sequence.
  double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const FREQMC_NOEXCEPT {
    FREQMC_ASSERT(index < samples_per_pixel());
    std::uint64_t tile = 0;
    const std::uint32_t rank = ::freqmc::detail::z_order_rank(seed_, pixel.x(), pixel.y(), rank_bits_, tile);
    const std::uint32_t high = rank_bits_ == 0 ? 0 : rank << log2_samples_;
    return sampler_.value(Pixel::from_key(tile), high | index, dimension);
  }

  /// @return the samples of each pixel.
  std::uint64_t samples_per_pixel() const noexcept { return std::uint64_t{1} << log2_samples_; }
  /// @return log2 samples_per_pixel(): a pixel's indices are below 2^index_bits().
  int index_bits() const noexcept { return log2_samples_; }
  /// @return the sampler's dimensions().
  std::uint64_t dimensions() const noexcept { return sampler_.dimensions(); }
  /// @return the seed of the Morton curve's scramble.
  std::uint64_t seed() const noexcept { return seed_; }
  /// @return the sampler's decorrelation (Decorrelation::scramble).
  Decorrelation decorrelation() const noexcept { return sampler_.decorrelation(); }
  /// @return the base sampler.
  const Sampler& sampler() const noexcept { return sampler_; }

 private:
  Sampler sampler_;
  std::uint64_t seed_;
  int log2_samples_ = 0;
  int rank_bits_ = 0;
};

}  // namespace samplers
}  // namespace freqmc
