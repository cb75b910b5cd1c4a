// SPDX-License-Identifier: MIT
// freqmc/image/filter.hpp — the pixel filter ℓ of Durand (2011) §3, eq. (21).
//
// On the image torus [0, 1)^p with P pixels per axis, the filter of pixel j, centred at
// x_j = (j + ½)/P, is ℓ(x_j − x) with ℓ(u) = Π_a P·λ(P·u_a) periodized, λ a profile in
// pixel units with ∫λ = 1, so ∫ℓ = 1 and a constant image stays constant. Its Fourier
// coefficients are ℓ̂(m) = Π_a λ̂(m_a/P), λ̂(ν) = ∫ λ(u) e^{−2πiνu} du:
//   box   λ = 1 on |u| < ½ (one pixel, the renderer's default)   λ̂(ν) = sinc(πν)
//   tent  λ = 1 − |u| on |u| < 1 (two pixels wide, bilinear)     λ̂(ν) = sinc²(πν)
//   gaussian  λ = e^{−u²/(2σ²)}/(√(2π)σ), σ ∈ (0, 1.5] pixels     λ̂(ν) = e^{−2π²σ²ν²}
// with sinc(z) = sin(z)/z. A renderer cuts the Gaussian off; here it is cut at
// |u| = 9.2σ, where the mass left out, erfc(9.2/√2) < 4·10^-20, is below any double
// rounding of a pixel, so the rendered image (image/render.hpp) and the spectra agree. The sums over the replicas of the pixel grid that the image
// error spectrum takes (image/prediction.hpp) need Σ_s |λ̂(ν + s)|, ν ∈ [0, 1):
//   tent  Σ_s sinc²(π(ν + s)) = 1 exactly (the tent's samples at the integers sum to 1),
//         and the replicas |s| > S add at most (1/S + 1/(S − 1))/π² (|ν + s| ≥ S there
//         for s ≤ −(S + 1) and ≥ S + 1 for s ≥ S + 1; Σ_{m ≥ n} 1/m² ≤ 1/(n − 1));
//   box   Σ_s |sinc(π(ν + s))| diverges (like Σ 1/s): the replica sum converges only
//         conditionally, and no bound is claimed (as for discontinuous integrands);
//   gaussian  with c = 2π²σ², Σ_s e^{−c(ν + s)²} ≤ 2Σ_{j ≥ 0} e^{−cj²} ≤ 2/(1 − e^{−c}), and the
//         replicas |s| > S add at most 2e^{−cS²}/(1 − e^{−c(2S + 1)}) (|ν + s| ≥ S there;
//         consecutive terms shrink by e^{−c(2j + 1)} at least): they vanish like a
//         Gaussian, so a few replicas are exact to rounding.
#pragma once

#include <cmath>
#include <limits>

#include "freqmc/core/constants.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/phase.hpp"

namespace freqmc {

/// The profile of a pixel filter (see the file comment).
enum class FilterShape {
  box,       ///< one pixel: λ = 1 on |u| < ½
  tent,      ///< two pixels: λ = 1 − |u| on |u| < 1
  gaussian,  ///< λ = e^{−u²/(2σ²)}/(√(2π)σ), cut at 9.2σ
};

/// The pixel filter ℓ, the same profile on every image axis.
class PixelFilter {
 public:
  /// The largest Gaussian σ, in pixels: its cut, 9.2σ, covers at most 29 pixels per axis.
  static constexpr double max_sigma = 1.5;
  /// The Gaussian's cut, in units of σ (see the file comment).
  static constexpr double gaussian_cut = 9.2;

  /// @param shape the profile.
  /// @param sigma the Gaussian's σ in pixels (unused by the box and the tent).
  /// @pre shape is one of the enumerators; for the Gaussian 0 < σ ≤ max_sigma (throws
  ///      freqmc::invalid_argument).
  explicit PixelFilter(FilterShape shape = FilterShape::box, double sigma = 0.5) : shape_(shape), sigma_(sigma) {
    detail::check_enum(shape, 3, "the pixel filter's shape");
    if (shape == FilterShape::gaussian && !(sigma > 0.0 && sigma <= max_sigma))
      detail::fail("a Gaussian pixel filter's width σ = ", sigma, " pixels must lie in (0, ", max_sigma, "]");
  }
  /// @return the one-pixel box, ℓ̂ = sinc.
  static PixelFilter box() { return PixelFilter(FilterShape::box); }
  /// @return the two-pixel tent, ℓ̂ = sinc².
  static PixelFilter tent() { return PixelFilter(FilterShape::tent); }
  /// @param sigma σ in pixels, in (0, max_sigma] (0.5: a 1.5-pixel radius to 3σ).
  /// @pre 0 < σ ≤ max_sigma (throws freqmc::invalid_argument).
  /// @return the Gaussian, ℓ̂ = e^{−2π²σ²ν²}.
  static PixelFilter gaussian(double sigma = 0.5) { return PixelFilter(FilterShape::gaussian, sigma); }

  /// @return the profile.
  FilterShape shape() const noexcept { return shape_; }
  /// @return the Gaussian's σ in pixels.
  double sigma() const noexcept { return sigma_; }
  /// @return the half-width of the profile in pixels (½, 1, or the Gaussian's cut 9.2σ):
  ///         λ(u) = 0 for |u| ≥ it.
  double radius() const noexcept {
    switch (shape_) {
      case FilterShape::box:
        return 0.5;
      case FilterShape::tent:
        return 1.0;
      case FilterShape::gaussian:
        break;
    }
    return gaussian_cut * sigma_;
  }

  /// λ(u), u in pixels.
  /// @param u the offset from the pixel's centre, in pixels.
  /// @return the profile's value (∫λ = 1).
  double profile(double u) const noexcept {
    const double a = std::fabs(u);
    if (shape_ == FilterShape::box) return a < 0.5 ? 1.0 : 0.0;
    if (shape_ == FilterShape::tent) return a < 1.0 ? 1.0 - a : 0.0;
    if (a >= radius()) return 0.0;
    const double z = a / sigma_;
    return std::exp(-0.5 * z * z) / (std::sqrt(2.0 * detail::pi) * sigma_);
  }

  /// λ̂(ν) = ∫ λ(u) e^{−2πiνu} du (real: the profiles are even).
  /// @param nu the frequency in cycles per pixel (m/P for image frequency m).
  /// @return sinc(πν) (box), sinc²(πν) (tent), e^{−2π²σ²ν²} (Gaussian).
  double spectrum(double nu) const noexcept {
    if (nu == 0.0) return 1.0;
    if (shape_ == FilterShape::gaussian) {
      const double z = detail::pi * sigma_ * nu;
      return std::exp(-2.0 * z * z);
    }
    // sin(πν) = sin(2π·(ν/2 mod 1)): the turn reduced exactly (|ν| < 2^51), so that
    // λ̂ vanishes exactly at the non-zero integers.
    const double half = 0.5 * nu;
    double s = 0, c = 0;
    detail::sincos_turn(half - detail::nearest_integer(half), s, c);
    const double v = s / (detail::pi * nu);
    return shape_ == FilterShape::box ? v : v * v;
  }

  /// An upper bound on Σ_s |λ̂(ν + s)| over all integers s, for ν ∈ [0, 1).
  /// @return 1 (tent, exact), +∞ (box: the sum diverges), 2/(1 − e^{−2π²σ²}) (Gaussian).
  double replica_sum_bound() const noexcept {
    if (shape_ == FilterShape::gaussian) return 2.0 / -std::expm1(-gaussian_rate());
    return shape_ == FilterShape::tent ? 1.0 : std::numeric_limits<double>::infinity();
  }
  /// An upper bound on Σ_{|s| > S} |λ̂(ν + s)| for ν ∈ [0, 1).
  /// @param S the replicas kept, S ≥ 2 (smaller S give the whole sum's bound).
  /// @return (1/S + 1/(S − 1))/π² (tent), +∞ (box), 2e^{−cS²}/(1 − e^{−c(2S + 1)}),
  ///         c = 2π²σ² (Gaussian).
  double replica_tail_bound(long long S) const noexcept {
    if (shape_ == FilterShape::box) return std::numeric_limits<double>::infinity();
    if (shape_ == FilterShape::gaussian) {
      if (S < 1) return replica_sum_bound();
      const double s = static_cast<double>(S), c = gaussian_rate();
      return 2.0 * std::exp(-c * s * s) / -std::expm1(-c * (2.0 * s + 1.0));
    }
    if (S < 2) return replica_sum_bound();
    const double s = static_cast<double>(S);
    return (1.0 / s + 1.0 / (s - 1.0)) / (detail::pi * detail::pi);
  }

 private:
  double gaussian_rate() const noexcept { return 2.0 * detail::pi * detail::pi * sigma_ * sigma_; }

  FilterShape shape_;
  double sigma_;
};

}  // namespace freqmc
