// SPDX-License-Identifier: MIT
// freqmc/image/weight.hpp — the weight w(t) of an integration axis of Durand (2011) §3:
// the shutter over time, the aperture over the lens, the emission along a light.
//
// Each integration axis t ∈ [0, 1) has a weight with ∫w = 1, and the weight of a point
// of [0, 1)^q is the product over its axes. Fourier coefficients ŵ(r) = ∫ w e^{−2πirt}:
//   uniform  w = 1 (box shutter, uniform aperture or light)      ŵ(r) = [r = 0]
//   hat      w = 2 − 4|t − ½| (a shutter that opens and closes)  ŵ(r) = (−1)^r sinc²(πr/2),
//            that is 1 at r = 0, −4/(π²r²) at odd r, 0 at even r ≠ 0,
// so Σ_r |ŵ(r)| = 1 (uniform) and 1 + (8/π²)·Σ_{odd r ≥ 1} 1/r² = 2 (hat), and the
// terms |r| > R of the hat add at most 4/(π²(R − 1)) (R ≥ 2: the odd r > R are spaced by
// two, so Σ 1/r² over them is at most ½∫_{R−1}^∞ dr/r²).
#pragma once

#include <cmath>
#include <complex>

#include "freqmc/core/constants.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/phase.hpp"

namespace freqmc {

/// The profile of an integration axis's weight (see the file comment).
enum class WeightShape {
  uniform,  ///< w = 1: a box shutter, a uniform aperture or light
  hat,      ///< w = 2 − 4|t − ½|: a shutter that opens and closes linearly
};

/// The weight w(t) of one integration axis, ∫w = 1.
class IntegrationWeight {
 public:
  /// The uniform weight.
  IntegrationWeight() noexcept = default;
  /// @param shape the profile.
  /// @pre shape is one of the enumerators (throws freqmc::invalid_argument).
  explicit IntegrationWeight(WeightShape shape) : shape_(shape) {
    detail::check_enum(shape, 2, "the integration weight's shape");
  }
  /// @return w = 1.
  static IntegrationWeight uniform() { return IntegrationWeight(WeightShape::uniform); }
  /// @return w = 2 − 4|t − ½|.
  static IntegrationWeight hat() { return IntegrationWeight(WeightShape::hat); }

  /// @return the profile.
  WeightShape shape() const noexcept { return shape_; }

  /// w(t).
  /// @param t the coordinate, in [0, 1).
  /// @return the weight.
  double operator()(double t) const noexcept {
    return shape_ == WeightShape::uniform ? 1.0 : 2.0 - 4.0 * std::fabs(t - 0.5);
  }

  /// ŵ(r), real (both profiles are even about ½, hence the sign (−1)^r).
  /// @param r the frequency.
  /// @return [r = 0] (uniform), (−1)^r sinc²(πr/2) (hat).
  double spectrum(long long r) const noexcept {
    if (r == 0) return 1.0;
    if (shape_ == WeightShape::uniform || r % 2 == 0) return 0.0;
    const double z = detail::pi * static_cast<double>(r);
    return -4.0 / (z * z);
  }

  /// The Fourier transform at a real frequency, ∫_0^1 w(t) e^{−2πiνt} dt: what a scene
  /// moving at a velocity that is not an integer sees (image/moving_box.hpp). Both profiles
  /// are symmetric about ½, so it is e^{−iπν} times a real window.
  /// @param nu ν, finite.
  /// @return e^{−iπν} sinc(πν) (uniform), e^{−iπν} sinc²(πν/2) (hat); spectrum(r) at an
  ///         integer r.
  std::complex<double> transform(double nu) const noexcept {
    if (nu == 0.0) return 1.0;
    // The half turns ν/2 and ν/4 reduced mod 1 exactly (a double's fraction is exact).
    const double half = 0.5 * nu;
    double s = 0, c = 0;
    detail::sincos_turn(-(half - detail::nearest_integer(half)), s, c);
    double window = 0.0;
    if (shape_ == WeightShape::uniform) {
      double sn = 0, cn = 0;
      detail::sincos_turn(half - detail::nearest_integer(half), sn, cn);  // sin(πν)
      window = sn / (detail::pi * nu);
    } else {
      const double quarter = 0.25 * nu;
      double sn = 0, cn = 0;
      detail::sincos_turn(quarter - detail::nearest_integer(quarter), sn, cn);  // sin(πν/2)
      const double v = sn / (0.5 * detail::pi * nu);
      window = v * v;
    }
    return {window * c, window * s};
  }

  /// The frequencies r with ŵ(r) ≠ 0 that a truncation at |r| ≤ R keeps: R itself, or 0
  /// for the uniform weight (whose spectrum is r = 0 alone).
  /// @param R the band asked for.
  /// @return the band worth summing.
  long long band(long long R) const noexcept { return shape_ == WeightShape::uniform ? 0 : R; }

  /// @return Σ_r |ŵ(r)|: 1 (uniform), 2 (hat).
  double spectrum_sum() const noexcept { return shape_ == WeightShape::uniform ? 1.0 : 2.0; }
  /// An upper bound on Σ_{|r| > R} |ŵ(r)|.
  /// @param R the band kept.
  /// @return 0 (uniform), 4/(π²(R − 1)) for R ≥ 2 (hat), and the whole sum for R < 2.
  double tail_bound(long long R) const noexcept {
    if (shape_ == WeightShape::uniform) return 0.0;
    if (R < 2) return spectrum_sum();
    return 4.0 / (detail::pi * detail::pi * static_cast<double>(R - 1));
  }

 private:
  WeightShape shape_ = WeightShape::uniform;
};

}  // namespace freqmc
