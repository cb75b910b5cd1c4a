// SPDX-License-Identifier: MIT
// freqmc/image/moving_texture.hpp — a scene of Durand (2011) §3 with a finite spectrum:
// a texture of sinusoids translating over the shutter interval (motion blur), on the
// joint torus of p image and q integration axes.
//
//   f(x, t) = mean + Σ_m a_m cos(2π(n_m·x − e_m·t) + φ_m)
// is wave m, of spatial frequency n_m, moving with velocity v_m (in image widths per
// shutter interval) along the integration axes: n_m·(x − v_m t) with e_m = n_m·v_m, an
// integer so that f is periodic in t (the torus; a velocity that is not is the boundary
// case of §4). Its spectrum is sheared: f̂(n_m, −e_m) = (a_m/2) e^{iφ_m} and
// f̂(−n_m, e_m) = (a_m/2) e^{−iφ_m}, on the line ω_t = −v·ω_x. It is what every scene
// needs to be analysed (image/scene.hpp): its value, its spectrum as a finite list of
// terms, and from them the true image and the weighted spectrum.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <vector>

#include "freqmc/core/constants.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/scene.hpp"

namespace freqmc {

/// A texture of translating sinusoids (see the file comment).
/// @tparam ImageDim p.
/// @tparam IntegrationDim q.
template <int ImageDim, int IntegrationDim>
class MovingTexture {
 public:
  /// p.
  static constexpr int image_dimensions = ImageDim;
  /// q.
  static constexpr int integration_dimensions = IntegrationDim;
  /// p + q.
  static constexpr int dimension = ImageDim + IntegrationDim;

  /// One wave: a cos(2π(n·x − e·t) + φ).
  struct Wave {
    /// n, its spatial frequency.
    std::array<std::int64_t, std::size_t{ImageDim}> spatial;
    /// e, its temporal frequency n·v per integration axis (cycles per interval).
    std::array<std::int64_t, std::size_t{IntegrationDim}> temporal;
    /// a.
    double amplitude;
    /// φ.
    double phase;
  };

  /// @param mean the texture's mean.
  /// @param waves the waves.
  /// @pre mean, every amplitude and phase finite, every frequency below 2^40 in
  ///      magnitude (throws freqmc::invalid_argument).
  MovingTexture(double mean, std::vector<Wave> waves) : mean_(mean), waves_(std::move(waves)) {
    if (!std::isfinite(mean)) detail::fail("a moving texture's mean ", mean, " is not finite");
    constexpr std::int64_t limit = std::int64_t{1} << 40;
    for (std::size_t m = 0; m < waves_.size(); ++m) {
      const Wave& w = waves_[m];
      if (!std::isfinite(w.amplitude) || !std::isfinite(w.phase))
        detail::fail("wave ", m, "'s amplitude ", w.amplitude, " and phase ", w.phase, " must be finite");
      for (std::int64_t k : w.spatial)
        if (k <= -limit || k >= limit) detail::fail("wave ", m, "'s spatial frequency ", k, " is past ±2^40");
      for (std::int64_t k : w.temporal)
        if (k <= -limit || k >= limit) detail::fail("wave ", m, "'s temporal frequency ", k, " is past ±2^40");
    }
  }

  /// f(x, t).
  /// @param y the joint point, image coordinates first.
  /// @return the texture's value (phases reduced exactly, core/phase.hpp).
  double operator()(const Point<ImageDim + IntegrationDim>& y) const {
    CompensatedSum sum(mean_);
    for (const Wave& w : waves_) {
      double k[std::size_t{dimension}], x[std::size_t{dimension}];
      for (int a = 0; a < ImageDim; ++a) k[a] = static_cast<double>(w.spatial[static_cast<std::size_t>(a)]);
      for (int b = 0; b < IntegrationDim; ++b)
        k[ImageDim + b] = -static_cast<double>(w.temporal[static_cast<std::size_t>(b)]);
      for (int d = 0; d < dimension; ++d) x[d] = y[d];
      double s = 0, c = 0;
      detail::sincos_turn(detail::phase<dimension>(k, x) + w.phase / (2.0 * detail::pi), s, c);
      sum.add(w.amplitude * c);
    }
    return sum.value();
  }

  /// The true image I(x_j), eq. (21), from the finite spectrum.
  /// @param setup the pixels, filter and weights.
  /// @return the P^p pixel values, j_0 fastest.
  std::vector<double> true_image(const ImageSetup<ImageDim, IntegrationDim>& setup) const {
    return detail::finite_true_image(spectrum_terms(), setup);
  }

  /// ĝ = f̂ ⊛_t ŵ, the weights' band R = cut.weight_band kept (image/scene.hpp).
  /// @param setup the pixels, filter and weights.
  /// @param cut the truncation (its harmonics are unused: the texture's are finite).
  /// @pre 0 ≤ R ≤ 2^20 (throws freqmc::invalid_argument).
  /// @return the terms, their mass and what the band leaves out.
  WeightedSpectrum<ImageDim, IntegrationDim> weighted_spectrum(const ImageSetup<ImageDim, IntegrationDim>& setup,
                                                               const SceneTruncation& cut) const {
    return detail::finite_weighted_spectrum(spectrum_terms(), setup, cut);
  }

  /// The spectrum: the mean at 0 and each wave's two conjugate terms.
  /// @return the terms (a frequency may appear more than once; terms add).
  std::vector<SceneFrequency<ImageDim, IntegrationDim>> spectrum_terms() const {
    std::vector<SceneFrequency<ImageDim, IntegrationDim>> terms;
    terms.push_back({{}, {}, mean_});
    for (const Wave& w : waves_) {
      SceneFrequency<ImageDim, IntegrationDim> plus{}, minus{};
      for (int a = 0; a < ImageDim; ++a) {
        plus.image[static_cast<std::size_t>(a)] = w.spatial[static_cast<std::size_t>(a)];
        minus.image[static_cast<std::size_t>(a)] = -w.spatial[static_cast<std::size_t>(a)];
      }
      for (int b = 0; b < IntegrationDim; ++b) {
        plus.integration[static_cast<std::size_t>(b)] = -w.temporal[static_cast<std::size_t>(b)];
        minus.integration[static_cast<std::size_t>(b)] = w.temporal[static_cast<std::size_t>(b)];
      }
      plus.coefficient = std::polar(0.5 * w.amplitude, w.phase);
      minus.coefficient = std::conj(plus.coefficient);
      terms.push_back(plus);
      terms.push_back(minus);
    }
    return terms;
  }

 private:
  double mean_;
  std::vector<Wave> waves_;
};

}  // namespace freqmc
