// SPDX-License-Identifier: MIT
// freqmc/image/render.hpp — an image rendered from a sampling pattern over the joint
// domain, the true image, and their difference, the error image (Durand 2011 §3).
//
// For a pattern S = Σ_i w_i δ(y − y_i) over [0, 1)^{p+q}, y_i = (x_i, t_i) (from
// per-pixel samples, image/image_pattern.hpp, or one pattern over the whole image), the
// estimated image is eq. (22), the samples weighted by the filter and the weights:
//   I_S(x_j) = Σ_i w_i f(y_i) ℓ(x_j − x_i) w(t_i).
// For a scene with a finite spectrum the true image (21) is the finite sum
//   I(x_j) = Σ_{(a,b)} f̂(a, b) ℓ̂(a) ŵ(−b) e^{2πi a·x_j}
// (∫ e^{2πi a·x} ℓ(x_j − x) dx = ℓ̂(a) e^{2πi a·x_j}, ∫ e^{2πi b·t} w(t) dt = ŵ(−b)).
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

namespace freqmc {

namespace detail {

/// The turn a·x_j mod 1 of pixel j, Σ_a a_a(2j_a + 1)/(2P) mod 1, in integers reduced
/// mod 2P (exact for any |a| < 2^40 and P ≤ 2^24), then divided by 2P (one rounding).
template <int ImageDim>
double pixel_turn(const std::array<std::int64_t, std::size_t{ImageDim}>& a, const std::array<std::int64_t, std::size_t{ImageDim}>& j,
                  std::int64_t P) noexcept {
  const std::int64_t period = 2 * P;
  std::int64_t sum = 0;
  for (int d = 0; d < ImageDim; ++d) {
    const std::int64_t r = a[static_cast<std::size_t>(d)] % period;  // |r| < 2P ≤ 2^25
    sum = (sum + r * (2 * j[static_cast<std::size_t>(d)] + 1)) % period;
  }
  if (sum < 0) sum += period;
  return static_cast<double>(sum) / static_cast<double>(period);  // the integers exact, the quotient rounded once
}

/// The pixels (raw index, not wrapped) whose filter covers image coordinate u = x·P on
/// one axis, and the filter's value P·λ there: at most three for the profiles here.
struct FilterTaps {
  int count = 0;
  std::int64_t pixel[3] = {};
  double value[3] = {};
};
inline FilterTaps filter_taps(const PixelFilter& filter, double u, std::int64_t P) noexcept {
  FilterTaps taps;
  const double r = filter.radius();
  const auto first = static_cast<std::int64_t>(std::floor(u - 0.5 - r));
  for (std::int64_t j = first; j <= first + 3 && taps.count < 3; ++j) {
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
  static_assert(Scene::image_dimensions == ImageDim && Scene::integration_dimensions == IntegrationDim,
                "freqmc: the scene's image and integration axes must be the setup's");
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

/// The true image I(x_j), eq. (21), from the scene's finite spectrum.
/// @tparam Scene a scene with spectrum_terms() (image/moving_texture.hpp).
/// @param scene f.
/// @param setup the pixels, filter and weights.
/// @return the P^p pixel values, j_0 fastest.
template <class Scene, int ImageDim, int IntegrationDim>
std::vector<double> reference_image(const Scene& scene, const ImageSetup<ImageDim, IntegrationDim>& setup) {
  static_assert(Scene::image_dimensions == ImageDim && Scene::integration_dimensions == IntegrationDim,
                "freqmc: the scene's image and integration axes must be the setup's");
  const auto terms = scene.spectrum_terms();
  std::vector<double> image(setup.pixel_count(), 0.0);
  for (std::size_t index = 0; index < image.size(); ++index) {
    const auto j = setup.pixel(index);
    CompensatedSum sum;
    for (const auto& term : terms) {
      std::array<std::int64_t, std::size_t{IntegrationDim}> minus_b{};
      for (int b = 0; b < IntegrationDim; ++b)
        minus_b[static_cast<std::size_t>(b)] = -term.integration[static_cast<std::size_t>(b)];
      const double window = setup.filter_spectrum(term.image) * setup.weight_spectrum(minus_b);
      if (window == 0.0) continue;
      double s = 0, c = 0;
      detail::sincos_turn(detail::pixel_turn<ImageDim>(term.image, j, setup.pixels()), s, c);
      // Re(f̂ e^{2πiθ}) = Re f̂ cos − Im f̂ sin: the terms come in conjugate pairs, so the
      // imaginary parts cancel and the real parts are the image.
      sum.add(window * (term.coefficient.real() * c - term.coefficient.imag() * s));
    }
    image[index] = sum.value();
  }
  return image;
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
