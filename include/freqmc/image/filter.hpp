// SPDX-License-Identifier: MIT
// freqmc/image/filter.hpp — the pixel filter ℓ of Durand (2011) §3, eq. (21).
//
// On the image torus [0, 1)^p with P pixels per axis, the filter of pixel j, centred at
// x_j = (j + ½)/P, is ℓ(x_j − x) with ℓ(u) = Π_a P·λ(P·u_a) periodized, λ a profile in
// pixel units with ∫λ = 1, so ∫ℓ = 1 and a constant image stays constant. Its Fourier
// coefficients are ℓ̂(m) = Π_a λ̂(m_a/P), λ̂(ν) = ∫ λ(u) e^{−2πiνu} du:
//   box   λ = 1 on |u| < ½ (one pixel, the renderer's default)   λ̂(ν) = sinc(πν)
//   tent  λ = 1 − |u| on |u| < 1 (two pixels wide, bilinear)     λ̂(ν) = sinc²(πν)
// with sinc(z) = sin(z)/z. The sums over the replicas of the pixel grid that the image
// error spectrum takes (image/prediction.hpp) need Σ_s |λ̂(ν + s)|, ν ∈ [0, 1):
//   tent  Σ_s sinc²(π(ν + s)) = 1 exactly (the tent's samples at the integers sum to 1),
//         and the replicas |s| > S add at most (1/S + 1/(S − 1))/π² (|ν + s| ≥ S there
//         for s ≤ −(S + 1) and ≥ S + 1 for s ≥ S + 1; Σ_{m ≥ n} 1/m² ≤ 1/(n − 1));
//   box   Σ_s |sinc(π(ν + s))| diverges (like Σ 1/s): the replica sum converges only
//         conditionally, and no bound is claimed (as for discontinuous integrands).
#pragma once

#include <cmath>
#include <limits>

#include "freqmc/core/constants.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/phase.hpp"

namespace freqmc {

/// The profile of a pixel filter (see the file comment).
enum class FilterShape {
  box,   ///< one pixel: λ = 1 on |u| < ½
  tent,  ///< two pixels: λ = 1 − |u| on |u| < 1
};

/// The pixel filter ℓ, the same profile on every image axis.
class PixelFilter {
 public:
  /// @param shape the profile.
  /// @pre shape is one of the enumerators (throws freqmc::invalid_argument).
  explicit PixelFilter(FilterShape shape = FilterShape::box) : shape_(shape) {
    detail::check_enum(shape, 2, "the pixel filter's shape");
  }
  /// @return the one-pixel box, ℓ̂ = sinc.
  static PixelFilter box() { return PixelFilter(FilterShape::box); }
  /// @return the two-pixel tent, ℓ̂ = sinc².
  static PixelFilter tent() { return PixelFilter(FilterShape::tent); }

  /// @return the profile.
  FilterShape shape() const noexcept { return shape_; }
  /// @return the half-width of the profile in pixels (½ or 1): λ(u) = 0 for |u| ≥ it.
  double radius() const noexcept { return shape_ == FilterShape::box ? 0.5 : 1.0; }

  /// λ(u), u in pixels.
  /// @param u the offset from the pixel's centre, in pixels.
  /// @return the profile's value (∫λ = 1).
  double profile(double u) const noexcept {
    const double a = std::fabs(u);
    if (shape_ == FilterShape::box) return a < 0.5 ? 1.0 : 0.0;
    return a < 1.0 ? 1.0 - a : 0.0;
  }

  /// λ̂(ν) = ∫ λ(u) e^{−2πiνu} du (real: the profiles are even).
  /// @param nu the frequency in cycles per pixel (m/P for image frequency m).
  /// @return sinc(πν) (box) or sinc²(πν) (tent).
  double spectrum(double nu) const noexcept {
    if (nu == 0.0) return 1.0;
    // sin(πν) = sin(2π·(ν/2 mod 1)): the turn reduced exactly (|ν| < 2^51), so that
    // λ̂ vanishes exactly at the non-zero integers.
    const double half = 0.5 * nu;
    double s = 0, c = 0;
    detail::sincos_turn(half - detail::nearest_integer(half), s, c);
    const double v = s / (detail::pi * nu);
    return shape_ == FilterShape::box ? v : v * v;
  }

  /// An upper bound on Σ_s |λ̂(ν + s)| over all integers s, for ν ∈ [0, 1).
  /// @return 1 (tent, exact), +∞ (box: the sum diverges).
  double replica_sum_bound() const noexcept {
    return shape_ == FilterShape::tent ? 1.0 : std::numeric_limits<double>::infinity();
  }
  /// An upper bound on Σ_{|s| > S} |λ̂(ν + s)| for ν ∈ [0, 1).
  /// @param S the replicas kept, S ≥ 2 (smaller S give the whole sum's bound).
  /// @return (1/S + 1/(S − 1))/π² (tent), +∞ (box).
  double replica_tail_bound(long long S) const noexcept {
    if (shape_ == FilterShape::box) return std::numeric_limits<double>::infinity();
    if (S < 2) return replica_sum_bound();
    const double s = static_cast<double>(S);
    return (1.0 / s + 1.0 / (s - 1.0)) / (detail::pi * detail::pi);
  }

 private:
  FilterShape shape_;
};

}  // namespace freqmc
