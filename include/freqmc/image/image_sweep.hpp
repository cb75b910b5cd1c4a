// SPDX-License-Identifier: MIT
// freqmc/image/image_sweep.hpp — pixels × time sweeps: the image L2 error against
// samples per pixel, for each sampler and decorrelation, through the sweep runner
// (analysis/sweep.hpp), so that image sweeps shard, merge and fit rates as every sweep.
//
// A cell's N is the samples per pixel: draw(N, r) is realization r's image pattern
// (image/image_pattern.hpp) of a per-pixel sampler made for (N, r), and a scene's "error"
// is the image's RMS error (P^{-p} Σ_j e_j²)^{1/2}, so that a cell's mse() is the mean
// image MSE over realizations and SweepResult::mse_rate() fits its power law in N (the
// sweep's rate() fits the variance of signed errors, which an image has not).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "freqmc/analysis/sweep.hpp"
#include "freqmc/analysis/sweep_result.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/image/image_pattern.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/render.hpp"

namespace freqmc {

/// A sampler of an image sweep (see the file comment).
/// @tparam ImageDim p.
/// @tparam IntegrationDim q.
/// @tparam MakeSampler a callable (N, r) ↦ a PixelSampler with at least N samples per pixel.
/// @param name the sampler's name in the sweep.
/// @param make the sampler of realization r for N samples per pixel (its seed r, say).
/// @param pixels P, per image axis.
/// @return {name, draw}, draw(N, r) = image_pattern(make(N, r), P, N).
template <int ImageDim, int IntegrationDim, class MakeSampler>
SweepSampler<ImageDim + IntegrationDim> image_sweep_sampler(std::string name, MakeSampler make, std::int64_t pixels) {
  detail::check_pixels<ImageDim>(pixels);
  return {std::move(name), [make, pixels](std::size_t N, std::uint64_t r) {
            return image_pattern<ImageDim, IntegrationDim>(make(N, r), pixels, N);
          }};
}

/// A scene of an image sweep: the image's RMS error (see the file comment).
/// @tparam Scene a scene of the setup's p and q (image/scene.hpp).
/// @param name the scene's name in the sweep.
/// @param scene f, copied.
/// @param setup the pixels, filter and weights, copied; P must be the samplers'.
/// @return {name, error}, error(S, r) = (P^{-p} Σ_j e_j²)^{1/2} of the error image of S;
///         a pattern whose size is not a multiple of P^p is refused.
template <class Scene, int ImageDim, int IntegrationDim>
SweepIntegrand<ImageDim + IntegrationDim> image_sweep_scene(std::string name, Scene scene,
                                                             ImageSetup<ImageDim, IntegrationDim> setup) {
  detail::check_scene<Scene, ImageDim, IntegrationDim>();
  // The true image is the same for every cell: made once, shared by the copies.
  const std::vector<double> truth = reference_image(scene, setup);
  return {std::move(name), [scene, setup, truth](const SamplingPattern<ImageDim + IntegrationDim>& pattern, std::uint64_t) {
            if (pattern.size() % setup.pixel_count() != 0)
              detail::fail("an image sweep's pattern of ", pattern.size(), " samples does not fill ", setup.pixel_count(),
                           " pixels equally: its sampler's P is not the scene's");
            const std::vector<double> estimate = estimated_image(scene, pattern, setup);
            double sum = 0.0;
            for (std::size_t j = 0; j < estimate.size(); ++j) sum += (estimate[j] - truth[j]) * (estimate[j] - truth[j]);
            return std::sqrt(sum / static_cast<double>(estimate.size()));
          }};
}

}  // namespace freqmc
