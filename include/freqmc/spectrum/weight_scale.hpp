// SPDX-License-Identifier: MIT
// freqmc/spectrum/weight_scale.hpp — weights of any finite magnitude.
//
// Ŝ(k) = Σ_i w_i e^{−2πi k·x_i} is linear in the weights, and multiplying a double by a
// power of two is exact (unless the result leaves the normal range). The evaluators
// therefore work on w_i·2^−e, where 2^(e−1) ≤ max_i |w_i| < 2^e, and multiply Ŝ by 2^e at
// the end: for ordinary weights the bits are those of the unscaled computation, weights
// near DBL_MAX no longer overflow the fast path's sums (its fine grid and FFT reach
// about W^Dim·Σ|w_i|), and subnormal weights keep their digits. Weights below
// 2^−1074·max|w_i| vanish, an error below 2^−1074·Σ|w_i|. (Σ|w_i| itself is finite:
// patterns refuse weights whose Σ|w_i| overflows, core/pattern.hpp.)
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>


namespace freqmc {
namespace detail {

class WeightScale {
 public:
  template <class View>
  explicit WeightScale(const View& pattern) {
    const std::size_t n = pattern.size();
    double largest = 0.0;
    if (pattern.uniform_weights())
      largest = std::abs(pattern.weight(0));
    else
      for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, std::abs(pattern.weight(i)));
    if (largest == 0.0) return;  // all weights zero: Ŝ = 0, nothing to scale
    std::frexp(largest, &exponent_);  // largest = f·2^e, f ∈ [1/2, 1)
    // 2^∓e in two factors, each a normal double for any e ∈ [−1073, 1024].
    const int half = exponent_ / 2;
    down_[0] = std::ldexp(1.0, -half);
    down_[1] = std::ldexp(1.0, half - exponent_);
    up_[0] = std::ldexp(1.0, half);
    up_[1] = std::ldexp(1.0, exponent_ - half);
  }

  /// w·2^−e (exact for |w| ≥ 2^(e−1074)).
  double scale(double w) const noexcept { return w * down_[0] * down_[1]; }
  /// v·2^e.
  double restore(double v) const noexcept { return v * up_[0] * up_[1]; }
  std::complex<double> restore(std::complex<double> v) const noexcept { return {restore(v.real()), restore(v.imag())}; }
  int exponent() const noexcept { return exponent_; }

 private:
  int exponent_ = 0;
  double down_[2] = {1.0, 1.0}, up_[2] = {1.0, 1.0};
};

}  // namespace detail
}  // namespace freqmc
