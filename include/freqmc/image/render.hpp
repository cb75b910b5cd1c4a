// SPDX-License-Identifier: MIT
// freqmc/image/render.hpp — an image rendered from a sampling pattern over the joint
// domain, the true image, and their difference, the error image (Durand 2011 §3).
//
// For a pattern S = Σ_i w_i δ(y − y_i) over [0, 1)^{p+q}, y_i = (x_i, t_i) (from
// per-pixel samples, image/image_pattern.hpp, or one pattern over the whole image), the
// estimated image is eq. (22), the samples weighted by the filter and the weights:
//   I_S(x_j) = Σ_i w_i f(y_i) ℓ(x_j − x_i) w(t_i).
// The true image (21) is each scene's closed form (image/scene.hpp).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "freqmc/core/concepts.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/scene.hpp"

namespace freqmc {

namespace detail {

/// The pixels (wrapped onto the image) whose filter covers image coordinate u = x·P on
/// one axis, and the filter's value P·λ there: at most kMaxFilterTaps (the Gaussian's
/// cut at its largest σ spans 2·9.2·1.5 + 1 < 29 pixels).
inline constexpr int kMaxFilterTaps = 32;
struct FilterTaps {
  int count = 0;
  std::int64_t pixel[kMaxFilterTaps];  // the first `count` are set
  double value[kMaxFilterTaps];
};
inline FilterTaps filter_taps(const PixelFilter& filter, double u, std::int64_t P) noexcept {
  FilterTaps taps;
  if (filter.shape() == FilterShape::box) {  // the one pixel that holds u
    const auto j = static_cast<std::int64_t>(std::floor(u));
    taps.count = 1;
    taps.pixel[0] = ((j % P) + P) % P;
    taps.value[0] = static_cast<double>(P);
    return taps;
  }
  const double r = filter.radius();
  const auto first = static_cast<std::int64_t>(std::floor(u - 0.5 - r));
  const auto last = static_cast<std::int64_t>(std::ceil(u - 0.5 + r));
  for (std::int64_t j = first; j <= last && taps.count < kMaxFilterTaps; ++j) {
    const double v = filter.profile(u - (static_cast<double>(j) + 0.5));
    if (v > 0.0) {
      taps.pixel[taps.count] = ((j % P) + P) % P;
      taps.value[taps.count] = static_cast<double>(P) * v;
      ++taps.count;
    }
  }
  return taps;
}

}  // namespace detail

/// The estimated image I_S(x_j) = Σ_i w_i f(y_i) ℓ(x_j − x_i) w(t_i), eq. (22).
/// @tparam Scene a scene of the setup's p and q (image/moving_texture.hpp).
/// @tparam Pattern a SamplingPattern<p + q> or its view.
/// @param scene f.
/// @param pattern S over the joint domain, image coordinates first.
/// @param setup the pixels, filter and weights.
/// @pre every f(y_i) finite (throws freqmc::invalid_argument).
/// @return the P^p pixel values, j_0 fastest.
template <class Scene, class Pattern, int ImageDim, int IntegrationDim>
std::vector<double> estimated_image(const Scene& scene, const Pattern& pattern,
                                    const ImageSetup<ImageDim, IntegrationDim>& setup) {
  constexpr int Dim = ImageDim + IntegrationDim;
  detail::check_scene<Scene, ImageDim, IntegrationDim>();
  static_assert(std::decay_t<Pattern>::dimension == Dim,
                "freqmc: the pattern must cover the joint domain, image axes then integration axes");
  const std::int64_t P = setup.pixels();
  std::vector<double> image(setup.pixel_count(), 0.0);
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const Point<Dim> y = pattern.point(i);
    const double value = scene(y);
    if (!std::isfinite(value)) detail::fail("the scene's value at sample ", i, " is ", value, ", not finite");
    double t[IntegrationDim > 0 ? std::size_t{IntegrationDim} : 1] = {};
    for (int b = 0; b < IntegrationDim; ++b) t[b] = y[ImageDim + b];
    const double contribution = pattern.weight(i) * value * setup.weight_at(t);
    detail::FilterTaps taps[std::size_t{ImageDim}];
    for (int a = 0; a < ImageDim; ++a)
      taps[a] = detail::filter_taps(setup.filter(), y[a] * static_cast<double>(P), P);
    if constexpr (ImageDim == 1) {
      for (int u = 0; u < taps[0].count; ++u)
        image[static_cast<std::size_t>(taps[0].pixel[u])] += contribution * taps[0].value[u];
    } else {
      for (int v = 0; v < taps[1].count; ++v)
        for (int u = 0; u < taps[0].count; ++u)
          image[static_cast<std::size_t>(taps[0].pixel[u] + P * taps[1].pixel[v])] +=
              contribution * taps[0].value[u] * taps[1].value[v];
    }
  }
  return image;
}

/// The true image I(x_j), eq. (21): the scene's own closed form (image/scene.hpp).
/// @tparam Scene a scene of the setup's p and q.
/// @param scene f.
/// @param setup the pixels, filter and weights.
/// @return the P^p pixel values, j_0 fastest.
template <class Scene, int ImageDim, int IntegrationDim>
std::vector<double> reference_image(const Scene& scene, const ImageSetup<ImageDim, IntegrationDim>& setup) {
  detail::check_scene<Scene, ImageDim, IntegrationDim>();
  return scene.true_image(setup);
}

/// The error image e_j = I_S(x_j) − I(x_j).
/// @param scene f.
/// @param pattern S.
/// @param setup the pixels, filter and weights.
/// @pre as estimated_image() (throws freqmc::invalid_argument).
/// @return the P^p pixel errors, j_0 fastest.
template <class Scene, class Pattern, int ImageDim, int IntegrationDim>
std::vector<double> error_image(const Scene& scene, const Pattern& pattern,
                                const ImageSetup<ImageDim, IntegrationDim>& setup) {
  std::vector<double> e = estimated_image(scene, pattern, setup);
  const std::vector<double> truth = reference_image(scene, setup);
  for (std::size_t j = 0; j < e.size(); ++j) e[j] -= truth[j];
  return e;
}

}  // namespace freqmc
