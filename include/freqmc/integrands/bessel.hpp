// SPDX-License-Identifier: MIT
// freqmc/integrands/bessel.hpp — the Bessel function J_1, accurate to a few ulps of
// its scale everywhere (libstdc++'s std::cyl_bessel_j loses up to 1e-13 near x ≈ 500).
//   x < 1/2:    the power series Σ (−1)^m (x/2)^{2m+1} / (m!(m+1)!)  (no cancellation);
//   x < 20:     Miller's backward recurrence (in long double) J_{n−1} = (2n/x) J_n − J_{n+1} from
//               n₀ ≈ x + 40, normalized by J_0 + 2 Σ_{m≥1} J_{2m} = 1;
//   x ≥ 20:     Hankel's expansion (DLMF 10.17.3) J_1(x) = √(2/(πx)) (P cos ω − Q sin ω),
//               ω = x − 3π/4, written as (P(sin x − cos x) + Q(sin x + cos x))/√(πx) so
//               that no multiple of π is subtracted from x in floating point.
#pragma once

#include <cmath>

#include "freqmc/core/constants.hpp"

namespace freqmc {
namespace detail {

inline double bessel_j1(double x) noexcept {
  if (x < 0.0) return -bessel_j1(-x);
  if (x < 0.5) {
    const double h = 0.5 * x, h2 = h * h;
    double term = h, sum = h;
    for (int m = 1; m < 12; ++m) {
      term *= -h2 / (static_cast<double>(m) * static_cast<double>(m + 1));
      sum += term;
    }
    return sum;
  }
  if (x < 20.0) {
    int start = static_cast<int>(x) + 40;
    start += start % 2;  // even
    // In long double: the recurrence's rounding grows with the ~60 steps.
    long double above = 0.0L, current = 1e-30L, j1 = 0.0L, normalization = 0.0L;
    for (int n = start; n >= 1; --n) {
      const long double below = 2.0L * n / x * current - above;  // J_{n−1}
      above = current;
      current = below;
      if (n - 1 == 1) j1 = current;
      if ((n - 1) % 2 == 0) normalization += (n - 1 == 0 ? 1.0L : 2.0L) * current;
    }
    return static_cast<double>(j1 / normalization);
  }
  // Hankel's asymptotic series with μ = 4: a_k = Π_{j≤k} (μ − (2j−1)²) / (k! 8^k);
  // P = Σ (−1)^m a_{2m} x^{−2m}, Q = Σ (−1)^m a_{2m+1} x^{−2m−1}. Stop at the smallest term.
  double p = 0.0, q = 0.0, term = 1.0, previous = HUGE_VAL;
  for (int k = 0; k < 60; ++k) {
    if (std::abs(term) >= previous) break;
    previous = std::abs(term);
    const int sign = (k / 2) % 2 == 0 ? 1 : -1;
    if (k % 2 == 0)
      p += sign * term;
    else
      q += sign * term;
    if (std::abs(term) < 1e-18) break;
    const double odd = 2.0 * k + 1.0;
    term *= (4.0 - odd * odd) / ((k + 1.0) * 8.0 * x);
  }
  const double s = std::sin(x), c = std::cos(x);
  return (p * (s - c) + q * (s + c)) / std::sqrt(pi * x);
}

}  // namespace detail
}  // namespace freqmc
