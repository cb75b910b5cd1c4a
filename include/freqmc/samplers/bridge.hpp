// SPDX-License-Identifier: MIT
// freqmc/samplers/bridge.hpp — from a renderer's draws to the analyses: a pixel's
// samples as a SamplingPattern<Dim>, and a sampler as a pattern generator.
//
// pixel_pattern(sampler, pixel, N, dims) is the pattern Σ_i (1/N) δ(x − x_i) of samples
// first … first + N − 1 of `pixel`, x_i = (value(pixel, i, dims_0), …): exactly the
// values the renderer draws. pixel_patterns<Dim>(sampler, dims) is the generator whose
// realization r is pixel key r, so expected_power, variance predictions and run_sweep
// take a sampler as they take any generator: E P(k) over realizations is the expected
// power over pixels. Any type that keeps the PixelSampler contract (contract.hpp) will
// do, a renderer's own sampler among them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/samplers/contract.hpp"
#include "freqmc/samplers/pixel.hpp"

namespace freqmc {
namespace samplers {

/// The dimensions of a sampler a pattern takes: dims[j] is the pattern's axis j.
template <int Dim>
using Dimensions = std::array<std::uint32_t, std::size_t{Dim}>;

/// Dimensions first, first + 1, …, first + Dim − 1.
/// @param first the first dimension.
/// @return {first, first + 1, …, first + Dim − 1}.
template <int Dim>
constexpr Dimensions<Dim> consecutive_dimensions(std::uint32_t first = 0) noexcept {
  Dimensions<Dim> d{};
  for (int j = 0; j < Dim; ++j) d[static_cast<std::size_t>(j)] = first + static_cast<std::uint32_t>(j);
  return d;
}

/// Samples first_index … first_index + N − 1 of `pixel`, dimensions `dims`, as a pattern
/// of N points of weight 1/N. Refuses N = 0, indices past samples_per_pixel() and
/// dimensions past dimensions().
/// @tparam Sampler a type that keeps the PixelSampler contract (contract.hpp).
/// @param sampler the sampler.
/// @param pixel the pixel.
/// @param N the number of samples.
/// @param dims the sampler's dimension of each axis.
/// @param first_index the first sample's index.
/// @pre N ≥ 1, first_index + N ≤ sampler.samples_per_pixel(), every dims[j] <
/// sampler.dimensions(), and N·(Dim + 1) doubles fit in the address space and in this
/// machine's memory (throws freqmc::invalid_argument).
/// @pre every value drawn lies in [0, 1) (throws freqmc::invalid_argument).
/// @return Σ_i (1/N) δ(x − x_i), x_i = (value(pixel, first_index + i, dims_j))_j.
template <int Dim, class Sampler>
SamplingPattern<Dim> pixel_pattern(const Sampler& sampler, Pixel pixel, std::size_t N, const Dimensions<Dim>& dims,
                                   std::uint32_t first_index = 0) {
  detail::require_pixel_sampler<Sampler>();
  if (N == 0) detail::fail("a pixel's pattern needs N > 0 samples");
  if (std::uint64_t{first_index} + N > static_cast<std::uint64_t>(sampler.samples_per_pixel()))
    detail::fail("a pixel's pattern of samples ", first_index, " … ", std::uint64_t{first_index} + N - 1,
                 " asks for more than the sampler's ", static_cast<std::uint64_t>(sampler.samples_per_pixel()),
                 " samples per pixel");
  for (int j = 0; j < Dim; ++j)
    if (dims[static_cast<std::size_t>(j)] >= static_cast<std::uint64_t>(sampler.dimensions()))
      detail::fail("a pixel's pattern asks for dimension ", dims[static_cast<std::size_t>(j)], " of a sampler with ",
                   static_cast<std::uint64_t>(sampler.dimensions()), " dimensions");
  detail::check_allocation(N, (Dim + 1) * sizeof(double), "a pixel's pattern");
  PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(N));
  for (std::size_t i = 0; i < N; ++i)
    for (int j = 0; j < Dim; ++j)
      points(j, static_cast<Eigen::Index>(i)) =
          sampler.value(pixel, first_index + static_cast<std::uint32_t>(i), dims[static_cast<std::size_t>(j)]);
  return SamplingPattern<Dim>(std::move(points));
}

/// The same for dimensions first_dimension … first_dimension + Dim − 1.
/// @param sampler the sampler.
/// @param pixel the pixel.
/// @param N the number of samples, from index 0.
/// @param first_dimension the sampler's dimension of axis 0.
/// @pre as pixel_pattern(sampler, pixel, N, dims) (throws freqmc::invalid_argument).
/// @return pixel_pattern(sampler, pixel, N, consecutive_dimensions<Dim>(first_dimension)).
template <int Dim, class Sampler>
SamplingPattern<Dim> pixel_pattern(const Sampler& sampler, Pixel pixel, std::size_t N, std::uint32_t first_dimension = 0) {
  return pixel_pattern<Dim>(sampler, pixel, N, consecutive_dimensions<Dim>(first_dimension));
}

/// A sampler as a pattern generator: realization r is the pattern of pixel key r
/// (Pixel::from_key(r): x = r mod 2^32, y = r / 2^32), N samples from index 0.
template <int Dim, class Sampler>
struct PixelPatterns {
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// The sampler.
  Sampler sampler;
  /// The sampler's dimension of each axis.
  Dimensions<Dim> dims = consecutive_dimensions<Dim>();

  /// @param N the number of samples, from index 0.
  /// @param realization the realization r: the pixel key.
  /// @pre as pixel_pattern() (throws freqmc::invalid_argument).
  /// @return pixel_pattern(sampler, Pixel::from_key(r), N, dims).
  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t realization = 0) const {
    return pixel_pattern<Dim>(sampler, Pixel::from_key(realization), N, dims);
  }
};

/// pixel_patterns<Dim>(sampler, dims): the generator of the sampler's pixels.
/// @tparam Sampler a type that keeps the PixelSampler contract (contract.hpp).
/// @param sampler the sampler.
/// @param dims the sampler's dimension of each axis.
/// @return PixelPatterns<Dim, Sampler>{sampler, dims}.
template <int Dim, class Sampler>
PixelPatterns<Dim, Sampler> pixel_patterns(const Sampler& sampler, const Dimensions<Dim>& dims = consecutive_dimensions<Dim>()) {
  detail::require_pixel_sampler<Sampler>();
  return PixelPatterns<Dim, Sampler>{sampler, dims};
}

}  // namespace samplers
}  // namespace freqmc
