// SPDX-License-Identifier: MIT
// freqmc/samplers/stratified.hpp — independent and stratified (jittered) samples
// through the per-pixel query API (see pixel.hpp).
//
// IndependentSampler: every value an independent uniform, Philox4x32-10 of (pixel's
// seed, index, dimension): the baseline, E|Ŝ(k)|² = 1/N at every k ≠ 0.
// StratifiedSampler: n × n strata per dimension pair (n² samples per pixel); sample i
// of pair p lies in stratum π_p(i) with a uniform offset inside it, π_p a random
// permutation of the n² strata drawn per pixel and pair, so that pairs are not
// correlated with each other (sample i does not sit in the same stratum of the lens
// and of the light).
#pragma once

#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/patterns/detail.hpp"
#include "freqmc/samplers/pixel.hpp"

namespace freqmc {
namespace detail {

/// A random permutation of [0, n), n ≥ 1, evaluated at i in expected O(1): a keyed
/// bijection of the w-bit words (the least w ≥ 2 with 2^w ≥ n) — multiplications by
/// odd numbers, additions and right xor-shifts, each invertible mod 2^w — applied
/// again until the value lands below n ("cycle walking", J. Black and P. Rogaway,
/// "Ciphers with arbitrary finite domains", CT-RSA 2002). The walk stays on i's cycle,
/// so the map is a bijection of [0, n); its expected length is below 2^w/n ≤ 2 for
/// n ≥ 3. Needs i < n (a cycle through i ≥ n may hold no value below n).
constexpr std::uint32_t permute(std::uint32_t i, std::uint32_t n, std::uint64_t seed) noexcept {
  int w = 2;
  while (w < 32 && (std::uint64_t{1} << w) < n) ++w;
  const std::uint64_t mask = (std::uint64_t{1} << w) - 1;
  const auto k0 = static_cast<std::uint32_t>(seed), k1 = static_cast<std::uint32_t>(seed >> 32);
  std::uint64_t x = i;
  do {
    for (int round = 0; round < 2; ++round) {
      x = (x * (0x9E3779B1u | 1u)) & mask;
      x ^= x >> (w / 2 + 1);
      x = (x + (round ? k1 : k0)) & mask;
      x = (x * ((round ? k0 : k1) | 1u)) & mask;
      x ^= x >> (w / 2);
    }
  } while (x >= n);
  return static_cast<std::uint32_t>(x);
}

}  // namespace detail

namespace samplers {

/// Independent uniform values: plain Monte Carlo through the query API.
class IndependentSampler {
 public:
  explicit IndependentSampler(std::uint64_t seed = 0, Decorrelation decorrelation = Decorrelation::scramble)
      : seed_(seed), decorrelation_(decorrelation) {
    detail::check_decorrelation(decorrelation);
  }

  double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const {
    const auto seeds = detail::pixel_seeds(seed_, decorrelation_, pixel.key);
    const double u = RandomStream(seeds.base, 0, dimension).uniform(index);
    return detail::shift_value(u, seeds.shift, dimension);
  }

  Decorrelation decorrelation() const noexcept { return decorrelation_; }

 private:
  std::uint64_t seed_;
  Decorrelation decorrelation_;
};

/// Jittered samples: n × n strata per dimension pair, samples_per_pixel = n².
class StratifiedSampler {
 public:
  StratifiedSampler(std::uint32_t strata_per_axis, std::uint64_t seed = 0,
                    Decorrelation decorrelation = Decorrelation::scramble)
      : n_(strata_per_axis), seed_(seed), decorrelation_(decorrelation) {
    detail::check_decorrelation(decorrelation);
    if (n_ == 0 || n_ > 65535) detail::fail("a stratified sampler needs 1 to 65535 strata per axis; got ", n_);
  }

  /// Sample `index` < samples_per_pixel() of `pixel`, coordinate `dimension`.
  double value(Pixel pixel, std::uint32_t index, std::uint32_t dimension) const {
    if (index >= samples_per_pixel()) fail_index(index);
    const auto seeds = detail::pixel_seeds(seed_, decorrelation_, pixel.key);
    const std::uint32_t pair = dimension >> 1;
    const std::uint32_t stratum =
        detail::permute(index, samples_per_pixel(), detail::pair_seed(seeds.base, pair));
    const std::uint32_t cell = (dimension & 1u) ? stratum / n_ : stratum % n_;
    const double u = RandomStream(seeds.base, 0, dimension).uniform(index);
    const double x = detail::inside_stratum(cell, u, n_);
    return detail::shift_value(x, seeds.shift, dimension);
  }

  std::uint32_t strata_per_axis() const noexcept { return n_; }
  [[noreturn]] void fail_index(std::uint32_t index) const {
    detail::fail("a stratified sampler of ", n_, " × ", n_, " strata has ", samples_per_pixel(),
                 " samples per pixel; sample ", index, " was asked for");
  }
  std::uint32_t samples_per_pixel() const noexcept { return n_ * n_; }
  Decorrelation decorrelation() const noexcept { return decorrelation_; }

 private:
  std::uint32_t n_;
  std::uint64_t seed_;
  Decorrelation decorrelation_;
};

}  // namespace samplers
}  // namespace freqmc
