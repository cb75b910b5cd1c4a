// SPDX-License-Identifier: MIT
// freqmc/samplers/pixel.hpp — what a renderer's integrator asks: value(pixel,
// sample_index, dimension), a double in [0, 1).
//
// A sampler of this directory is a small trivially copyable object, safe to share
// across threads; value() runs in constant time, allocates nothing and depends only on
// (the sampler's settings, pixel, index, dimension), so samples can be drawn in any
// order on any thread. Dimensions come in pairs (0, 1), (2, 3), …: each pair is a good
// 2-D pattern on its own (a (0, 2)-sequence, a lattice, stratified points) and pairs
// are randomized independently of each other ("padding").
//
// How pixels differ is a named choice, Decorrelation:
// - shared: every pixel draws the same sequence. This is the case of Durand (2011)
//   §3: the error of neighbouring pixels is the same function of the integrand, so
//   it shows as structure (bands, patterns) in the image. Kept so it can be analysed.
// - scramble: each pixel its own randomization (Owen seeds, digit permutations,
//   random streams): pixels' errors independent.
// - shift: one randomization for all pixels, then a Cranley–Patterson shift
//   (x + Δ mod 1) per pixel and dimension: errors independent across pixels, each
//   pixel's points a shifted copy of one pattern. A shift keeps a lattice a lattice
//   but not a net a net: on integrands that are not periodic (most in a renderer) it
//   costs accuracy — for ∫∫uv with 16 samples, RMS error 0.027 against 0.007 with
//   scramble, for Sobol' and PMJ02 alike (independent sampling: 0.055).
// - z-order, the adaptor ZOrder<Sampler> (samplers/zorder.hpp): Ahmed and Wonka 2020,
//   consecutive blocks of one sequence along a scrambled Morton curve.
// Pixel keys never wrap: Pixel packs 32 bits of x and 32 of y without loss, and every
// per-pixel randomization hashes the whole 64-bit key.
#pragma once

#include "freqmc/core/error.hpp"
#include "freqmc/samplers/draws.hpp"
#include "freqmc/samplers/pixel_key.hpp"
#include "freqmc/samplers/zorder.hpp"
#include "freqmc/sequences/seeding.hpp"

namespace freqmc {

namespace detail {

/// Refuses a Decorrelation that is none of the three (an integer cast to it).
inline void check_decorrelation(samplers::Decorrelation decorrelation) {
  check_enum(decorrelation, 3, "the decorrelation");
}

}  // namespace detail

/// Per-pixel samplers, what a renderer calls: value(pixel, index, dimension) ∈ [0, 1),
/// noexcept, constant time, with a named decorrelation across pixels (Durand 2011 §3);
/// and the bridge from a pixel's draws to a SamplingPattern (bridge.hpp).
namespace samplers {
/// What every sampler of this directory keeps: its seed, the seed's hash (the sampler
/// key, so that a query hashes only the pixel) and how pixels differ.
class SamplerSeed {
 public:
  /// @return the seed.
  std::uint64_t seed() const noexcept { return seed_; }
  /// @return how pixels differ.
  Decorrelation decorrelation() const noexcept { return decorrelation_; }

 protected:
  /// @param seed the sampler's seed.
  /// @param decorrelation how pixels differ.
  /// @pre decorrelation is one of the three enumerators (throws freqmc::invalid_argument).
  SamplerSeed(std::uint64_t seed, Decorrelation decorrelation)
      : seed_(seed), key_(detail::sampler_key(seed)), decorrelation_(decorrelation) {
    detail::check_decorrelation(decorrelation);
  }
  /// @param pixel the pixel.
  /// @return the seeds of its values under the decorrelation (sequences/seeding.hpp).
  FREQMC_HOST_DEVICE detail::PixelSeeds pixel_seeds(Pixel pixel) const noexcept {
    return detail::keyed_pixel_seeds(key_, decorrelation_, pixel.key);
  }

 private:
  std::uint64_t seed_;
  std::uint64_t key_;
  Decorrelation decorrelation_;
};

}  // namespace samplers
}  // namespace freqmc
