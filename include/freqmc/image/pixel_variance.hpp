// SPDX-License-Identifier: MIT
// freqmc/image/pixel_variance.hpp — one pixel's expected squared error from its
// integrand's spectrum on a support, for a stationary per-pixel sampler: the L2 side of
// Durand (2011) §3 without rendering, where the frequency cube cannot be held.
//
// With the box filter a renderer's pixel j integrates h_j(u, t) = f((j + u)/P, t) w(t)
// over its own torus (u ∈ [0, 1)^p its position in the pixel, t the q integration axes),
// from N samples of a per-pixel sampler. For a sampler that is stationary on that torus
// (a uniform random toroidal shift of each pixel's samples: Decorrelation::shift, random
// sampling, shifted jitter) the error's mean is 0 and its variance is
//   Var e_j = Σ_{k ≠ 0} |ĥ_j(k)|² E|Ŝ(k)|²                         (Durand 2011 §2.4)
// over the joint frequencies k = (κ, β). A scene declares where ĥ_j lives (a moving edge:
// the tube |κ_a − k n_a/P| ≤ R, |β_b + k v_b| ≤ R around its sheared line, |k| ≤ H), and
// the sum is taken there alone: its cost grows with the support, not with the cube that
// holds it. What it leaves out is bounded by Parseval, from the pixel's exact energy
// ‖h_j‖² (closed form): with ĥ' the coefficients kept (each within δ of ĥ_j, the
// harmonics past H), E' = ‖h_j‖² − Σ_support |ĥ'|², D = Σ_support δ(2|ĥ'| + δ) and
// E|Ŝ(k)|² ≤ P_max off the support,
//   |Var e_j − Σ_support |ĥ'|² E|Ŝ|²| ≤ P_max·(E' + 2D).
// Expected powers here: random sampling, 1/N; jitter of n_1 × … × n_d strata under a
// random shift, (1/N)(1 − Π_d sinc²(πk_d/n_d)) (each stratum's point is independent, so
// E|Ŝ|² = |E Ŝ|² + (1/N)(1 − |φ(k)|²) with φ the stratum's characteristic function, and
// the shift makes E Ŝ(k) = 0 at k ≠ 0); both at most 1/N.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "freqmc/core/constants.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/image/scene.hpp"

namespace freqmc {

/// A pixel integrand's spectrum on its support (see the file comment).
template <int ImageDim, int IntegrationDim>
struct PixelSpectrum {
  /// ĥ' at the support's frequencies (κ, β), κ on the pixel's own torus.
  std::vector<SceneFrequency<ImageDim, IntegrationDim>> terms;
  /// ‖h_j‖² = ∫ h_j², exact.
  double energy = 0.0;
  /// ∫ h_j = ĥ_j(0), the true pixel value.
  double mean = 0.0;
  /// δ ≥ |ĥ_j − ĥ'| at each frequency of the support, in the order of `terms`.
  std::vector<double> coefficient_errors;
  /// The side of the smallest cube ‖k‖∞ ≤ K that holds the support: K.
  std::int64_t cube_bound = 0;
};

/// A pixel's expected squared error from its spectrum (see the file comment).
struct PixelVariance {
  /// Σ_{support, k ≠ 0} |ĥ'(k)|² E|Ŝ(k)|².
  double variance = 0.0;
  /// ≥ |Var e_j − variance|: P_max·(E' + 2D).
  double bound = 0.0;
  /// The frequencies of the support.
  std::size_t frequencies = 0;
  /// (2K + 1)^{p+q}, the cube that holds them.
  double cube_frequencies = 0.0;
};

/// The expected power of random sampling: 1/N at every k ≠ 0.
struct RandomPower {
  /// N.
  double samples = 1.0;
  /// @param k the frequency (unused).
  /// @return 1/N.
  template <class Frequency>
  double operator()(const Frequency& k) const noexcept {
    (void)k;
    return 1.0 / samples;
  }
  /// @return 1/N, the largest power.
  double bound() const noexcept { return 1.0 / samples; }
};

/// The expected power of shifted jitter: (1/N)(1 − Π_d sinc²(πk_d/n_d)), N = Π n_d.
/// @tparam Dim the pattern's dimension, p + q.
template <int Dim>
struct JitteredPower {
  /// n_d, the strata per axis.
  std::array<std::int64_t, std::size_t{Dim}> strata{};
  /// @param k the frequency, image part then integration part.
  /// @return E|Ŝ(k)|².
  double operator()(const std::array<std::int64_t, std::size_t{Dim}>& k) const noexcept {
    double product = 1.0;
    for (std::size_t d = 0; d < std::size_t{Dim}; ++d) {
      if (k[d] == 0) continue;
      const double nu = static_cast<double>(k[d]) / static_cast<double>(strata[d]);
      const double half = 0.5 * nu;
      double s = 0, c = 0;
      detail::sincos_turn(half - detail::nearest_integer(half), s, c);  // sin(πν), exact zeros
      const double v = s / (detail::pi * nu);
      product *= v * v;
    }
    return (1.0 - product) * bound();
  }
  /// @return 1/N, the largest power.
  double bound() const noexcept {
    double n = 1.0;
    for (std::int64_t s : strata) n *= static_cast<double>(s);
    return 1.0 / n;
  }
};

/// Var e_j on the support, and the bound on what the support leaves out.
/// @tparam Power a callable k ↦ E|Ŝ(k)|² (k the joint frequency as an array), with bound()
///         ≥ its values off the support (RandomPower, JitteredPower).
/// @param spectrum the pixel's spectrum on its support (a scene's pixel_spectrum()).
/// @param power the sampler's expected power.
/// @return the variance, its bound, the support's size and the cube's.
template <int ImageDim, int IntegrationDim, class Power>
PixelVariance predicted_pixel_variance(const PixelSpectrum<ImageDim, IntegrationDim>& spectrum, const Power& power) {
  constexpr int Dim = ImageDim + IntegrationDim;
  if (spectrum.coefficient_errors.size() != spectrum.terms.size())
    detail::fail("a pixel spectrum of ", spectrum.terms.size(), " terms has ", spectrum.coefficient_errors.size(),
                 " error bounds");
  CompensatedSum variance, kept, cross;
  for (std::size_t t = 0; t < spectrum.terms.size(); ++t) {
    const auto& term = spectrum.terms[t];
    const double delta = spectrum.coefficient_errors[t];
    std::array<std::int64_t, std::size_t{Dim}> k{};
    bool zero = true;
    for (int a = 0; a < ImageDim; ++a) {
      k[static_cast<std::size_t>(a)] = term.image[static_cast<std::size_t>(a)];
      zero = zero && k[static_cast<std::size_t>(a)] == 0;
    }
    for (int b = 0; b < IntegrationDim; ++b) {
      k[static_cast<std::size_t>(ImageDim + b)] = term.integration[static_cast<std::size_t>(b)];
      zero = zero && k[static_cast<std::size_t>(ImageDim + b)] == 0;
    }
    const double magnitude = std::abs(term.coefficient);
    kept.add(magnitude * magnitude);
    cross.add(delta * (2.0 * magnitude + delta));
    if (!zero) variance.add(magnitude * magnitude * power(k));
  }
  PixelVariance out;
  out.variance = variance.value();
  out.frequencies = spectrum.terms.size();
  out.cube_frequencies = std::pow(2.0 * static_cast<double>(spectrum.cube_bound) + 1.0, Dim);
  const double left_out = std::max(0.0, spectrum.energy - kept.value());
  // The sums' own rounding, a few ε of the energy, is far below the truncation's.
  out.bound = power.bound() * (left_out + 2.0 * cross.value()) +
              64.0 * std::numeric_limits<double>::epsilon() * spectrum.energy * power.bound();
  return out;
}

}  // namespace freqmc
