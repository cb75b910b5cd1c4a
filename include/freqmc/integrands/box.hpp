// SPDX-License-Identifier: MIT
// freqmc/integrands/box.hpp — the box (indicator of an arc of the 1-D torus) and
// the Heaviside step, the discontinuous hard case:
//   f = 1 on [a, b) (wrapping through 0 when b < a),   I = length,
//   f̂(k) = (e^{−2πi k a} − e^{−2πi k b}) / (2πi k),    |f̂(k)| ≤ 1/(π|k|).
// Σ_k |f̂(k)| diverges, so no finite truncation bound exists (this type has no
// tail_bound). The Fourier partial sums converge at every point off the jumps, like
// 1/K (Dirichlet kernel: |S_K f(x) − f(x)| ≤ Σ_jumps 2/((2K+1)π sin(π d)), d the
// distance to the jump), and to the midpoint ½ at a jump.
#pragma once

#include <cmath>
#include <complex>
#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/integrands/detail.hpp"

namespace freqmc {
namespace integrands {

/// The indicator of the arc [a, b) of the 1-D torus (wrapping through 0 when b < a):
/// I = length, f̂(k) = (e^{−2πi k a} − e^{−2πi k b}) / (2πi k); no tail bound
/// (Σ_k |f̂(k)| diverges).
class Box {
 public:
  /// The dimension, 1.
  static constexpr int dimension = 1;

  /// The indicator of [a, b) on the torus; a, b ∈ [0, 1], a ≠ b (b = 1 is the seam).
  /// Any such pair is exact: the length b − a (or 1 − (a − b)) rounds once, the
  /// coefficients are within a few units of 2^-53 of 1/(π|k|) absolutely.
  /// @param a the start.
  /// @param b the end.
  /// @pre 0 ≤ a < 1, 0 ≤ b ≤ 1, a ≠ b, and not a = 0 with b = 1 (the whole torus) (throws
  ///      freqmc::invalid_argument).
  Box(double a, double b) : a_(a), b_(b == 1.0 ? 0.0 : b), length_(b > a ? b - a : 1.0 - (a - b)) {
    if (!(a >= 0.0 && a < 1.0)) detail::fail("box start a = ", a, " must lie in [0, 1)");
    if (!(b >= 0.0 && b <= 1.0)) detail::fail("box end b = ", b, " must lie in [0, 1]");
    if (a == b) detail::fail("box [", a, ", ", b, ") with a = b is empty");
    if (a_ == b_) detail::fail("box [", a, ", ", b, ") is the whole torus (b = 1 is the seam 0)");
  }

  /// f(x), periodic: x is reduced to [0, 1) first (x itself there).
  /// @param x the point.
  /// @return 1 inside the arc, else 0.
  double operator()(const Point<1>& x) const noexcept {
    const double t = detail::wrap_unit(x[0]);
    return (a_ < b_ ? (t >= a_ && t < b_) : (t >= a_ || t < b_)) ? 1.0 : 0.0;
  }
  /// @return I, the arc's length b − a (1 − (a − b) when it wraps).
  double integral() const noexcept { return length_; }
  /// @return ∫ f² = I.
  double squared_norm() const noexcept { return length_; }  // ∫ f² = ∫ f for an indicator
  /// f̂(k) for |k| ≤ 2^48.
  /// @param k the frequency.
  /// @pre |k| ≤ 2^48 (throws freqmc::invalid_argument).
  /// @return (e^{−2πi k a} − e^{−2πi k b}) / (2πi k); I at k = 0.
  std::complex<double> coefficient(const Frequency<1>& k) const {
    if (k[0] == 0) return length_;
    detail::check_coefficient_frequency<1>(k, "box");
    const double kd = static_cast<double>(k[0]);
    const std::complex<double> difference =
        detail::unit_phasor(detail::phase(kd, a_)) - detail::unit_phasor(detail::phase(kd, b_));
    return difference / std::complex<double>(0.0, 2.0 * detail::pi * kd);
  }
  /// @return a.
  double start() const noexcept { return a_; }
  /// @return b, with the seam b = 1 as 0.
  double end() const noexcept { return b_; }

 private:
  double a_, b_, length_;
};

/// The Heaviside step H(x − a) on [0, 1): the box [a, 1). Its second jump is the
/// seam 0 ≡ 1 of the torus.
/// @param a the jump.
/// @pre 0 < a < 1 (throws freqmc::invalid_argument).
/// @return Box(a, 1).
inline Box step(double a) { return Box(a, 1.0); }

}  // namespace integrands
}  // namespace freqmc
