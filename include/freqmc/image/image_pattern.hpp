// SPDX-License-Identifier: MIT
// freqmc/image/image_pattern.hpp — a renderer's draws over a whole image as one
// sampling pattern over the joint domain [0, 1)^{p+q} (Durand 2011 §3).
//
// Sample i of pixel j of a per-pixel sampler (samplers/, any decorrelation) is the
// joint point y = ((j + u)/P, t) with u the sampler's values in the pattern's first p
// dimensions (the position in the pixel) and t its values in the next q (time, lens,
// light), of weight 1/(P^p·N) for N samples per pixel: the pattern whose estimated
// image (image/render.hpp) is what the renderer computes with a box filter, and whose
// spectrum (spectrum/) says where its error goes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/samplers/bridge.hpp"
#include "freqmc/samplers/contract.hpp"

namespace freqmc {

namespace detail {

template <class S, class = void>
struct has_pixel_pair : std::false_type {};
template <class S>
struct has_pixel_pair<S, std::void_t<decltype(std::declval<const S&>().pair(samplers::Pixel{}, std::uint32_t{},
                                                                             std::uint32_t{}))>> : std::true_type {};

/// The sample's position in its pixel, u_a = value(pixel, index, dims[a]): through the
/// sampler's pair() (bit for bit the two values, one pixel hash instead of two) when it
/// has one and the two image axes are a dimension pair (2k, 2k + 1).
template <int ImageDim, class Sampler, class Dims>
void pixel_position(const Sampler& sampler, samplers::Pixel pixel, std::uint32_t index, const Dims& dims, double* u) {
  if constexpr (ImageDim == 2 && has_pixel_pair<Sampler>::value) {
    if (dims[0] % 2 == 0 && dims[1] == dims[0] + 1) {
      const auto p = sampler.pair(pixel, index, static_cast<std::uint32_t>(dims[0] / 2));
      u[0] = p.x;
      u[1] = p.y;
      return;
    }
  }
  for (int a = 0; a < ImageDim; ++a) u[a] = sampler.value(pixel, index, static_cast<std::uint32_t>(dims[static_cast<std::size_t>(a)]));
}

}  // namespace detail

/// N samples of every pixel of a P^p image as one pattern over [0, 1)^{p+q} (see the
/// file comment), pixels j_0 fastest, then samples.
/// @tparam ImageDim p, 1 (pixels (j, 0)) or 2.
/// @tparam IntegrationDim q.
/// @tparam Sampler a type that keeps the PixelSampler contract (samplers/contract.hpp).
/// @param sampler the sampler.
/// @param pixels P per image axis.
/// @param samples N per pixel.
/// @param dims the sampler's dimension of each joint axis (consecutive from 0 by default).
/// @pre 1 ≤ P ≤ 2^24 (2^14 for p = 2), N ≥ 1 and N ≤ samples_per_pixel(), every dims[j] <
///      sampler.dimensions(), and the pattern fits in memory (throws freqmc::invalid_argument).
/// @return Σ_{j,i} (1/(P^p N)) δ(y − y_{j,i}).
template <int ImageDim, int IntegrationDim, class Sampler>
SamplingPattern<ImageDim + IntegrationDim> image_pattern(
    const Sampler& sampler, std::int64_t pixels, std::size_t samples,
    const samplers::Dimensions<ImageDim + IntegrationDim>& dims =
        samplers::consecutive_dimensions<ImageDim + IntegrationDim>()) {
  static_assert(ImageDim == 1 || ImageDim == 2, "freqmc: an image has 1 or 2 axes");
  constexpr int Dim = ImageDim + IntegrationDim;
  detail::require_pixel_sampler<Sampler>();
  detail::check_pixels<ImageDim>(pixels);
  if (samples == 0) detail::fail("an image's pattern needs at least one sample per pixel");
  if (static_cast<std::uint64_t>(samples) > static_cast<std::uint64_t>(sampler.samples_per_pixel()))
    detail::fail("an image's pattern of ", samples, " samples per pixel asks for more than the sampler's ",
                 static_cast<std::uint64_t>(sampler.samples_per_pixel()));
  for (int d = 0; d < Dim; ++d)
    if (dims[static_cast<std::size_t>(d)] >= static_cast<std::uint64_t>(sampler.dimensions()))
      detail::fail("an image's pattern asks for dimension ", dims[static_cast<std::size_t>(d)],
                   " of a sampler with ", static_cast<std::uint64_t>(sampler.dimensions()), " dimensions");
  const auto P = static_cast<std::size_t>(pixels);
  const std::size_t count = (ImageDim == 1 ? P : P * P);
  if (samples > (std::size_t{1} << 40) / count) detail::fail("an image's pattern of ", count, " × ", samples, " samples is too large");
  detail::check_allocation(count * samples, (Dim + 1) * sizeof(double), "an image's pattern");
  PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(count * samples));
  constexpr double below_one = 1.0 - 0x1.0p-53;
  Eigen::Index column = 0;
  for (std::size_t index = 0; index < count; ++index) {
    const auto x = static_cast<std::uint32_t>(index % P), y = static_cast<std::uint32_t>(index / P);
    const samplers::Pixel pixel = samplers::Pixel::at(x, y);
    const std::uint32_t j[2] = {x, y};
    for (std::size_t i = 0; i < samples; ++i, ++column) {
      const auto sample = static_cast<std::uint32_t>(i);
      double u[std::size_t{ImageDim}];
      detail::pixel_position<ImageDim>(sampler, pixel, sample, dims, u);
      for (int a = 0; a < ImageDim; ++a) {
        // (j + u)/P can round up to 1 for the last pixel: the largest double below 1 then.
        const double v = (static_cast<double>(j[a]) + u[a]) / static_cast<double>(P);
        points(a, column) = v < 1.0 ? v : below_one;
      }
      for (int b = 0; b < IntegrationDim; ++b)
        points(ImageDim + b, column) = sampler.value(pixel, sample, dims[static_cast<std::size_t>(ImageDim + b)]);
    }
  }
  return SamplingPattern<Dim>(std::move(points));
}

}  // namespace freqmc
