// SPDX-License-Identifier: MIT
// freqmc/core/phase.hpp — phases k·x mod 1 without lost digits, and sin/cos of 2πt.
//
// Every exponential e^{−2πi k·x} in freqmc is computed as
//   t = k·x mod 1   (error-free: the product k·x is split exactly by one fma),
//   (sin 2πt, cos 2πt) by an exact quarter-turn reduction and Taylor polynomials,
// so that |k| = 10^6 or 10^9 costs no more digits than |k| = 1: the only rounding
// of the phase is that of the reduced value t ∈ [0, 1), at most 2^-54.
#pragma once

#include <cmath>
#include <cstddef>

namespace freqmc {
namespace detail {

/// (k·x) mod 1 for a double k with |k·x| < 2^52 (an integer k: the product
/// k·x = p + e is exact, p the rounded product and e = fma(k, x, −p)). The
/// result lies in [−2^-52, 1 + 2^-52]; only its final rounding is inexact.
inline double phase(double k, double x) noexcept {
  const double p = k * x;
  const double e = std::fma(k, x, -p);
  return (p - std::floor(p)) + e;  // p − floor(p) is exact
}

/// Σ_j (k_j·x_j) mod 1 for D pairs, each product split exactly.
template <int D>
inline double phase(const double* k, const double* x) noexcept {
  double fraction = 0.0, residual = 0.0;
  for (int j = 0; j < D; ++j) {
    const double p = k[j] * x[j];
    residual += std::fma(k[j], x[j], -p);
    fraction += p - std::floor(p);
  }
  const double t = fraction + residual;
  return t - std::floor(t);
}

/// Taylor coefficients of sin(2πr) = r Σ_m S[m] r^{2m} and cos(2πr) = Σ_m C[m] r^{2m},
/// computed in long double and rounded once. On |r| ≤ 1/8 (|2πr| ≤ π/4) the first
/// omitted terms, (π/4)^21/21! and (π/4)^20/20!, are below 10^-19.
struct TurnPolynomials {
  static constexpr int kTerms = 10;
  double sin[kTerms] = {};
  double cos[kTerms] = {};
  constexpr TurnPolynomials() {
    constexpr long double two_pi = 6.283185307179586476925286766559005768L;
    long double term = 1.0L;  // (2π)^n / n!
    for (int n = 0; n < 2 * kTerms; ++n) {
      const long double sign = (n / 2) % 2 == 0 ? 1.0L : -1.0L;
      if (n % 2 == 0)
        cos[n / 2] = static_cast<double>(sign * term);
      else
        sin[n / 2] = static_cast<double>(sign * term);
      term *= two_pi / static_cast<long double>(n + 1);
    }
  }
};
inline constexpr TurnPolynomials kTurn{};

/// sin(2πt) and cos(2πt) for |t| < 2^50, within about 1 ulp. Branch-free, so that
/// loops over arrays of t vectorize.
inline void sincos_turn(double t, double& s, double& c) noexcept {
  const double q = std::nearbyint(4.0 * t);  // nearest quarter turn
  const double r = t - 0.25 * q;             // exact (Sterbenz), |r| ≤ 1/8
  const double r2 = r * r;
  double ps = kTurn.sin[TurnPolynomials::kTerms - 1];
  double pc = kTurn.cos[TurnPolynomials::kTerms - 1];
  for (int m = TurnPolynomials::kTerms - 2; m >= 0; --m) {
    ps = ps * r2 + kTurn.sin[m];
    pc = pc * r2 + kTurn.cos[m];
  }
  const double sr = ps * r, cr = pc;
  // Rotate by q quarter turns: exact swaps and sign changes.
  const double quadrant = q - 4.0 * std::floor(0.25 * q);  // 0, 1, 2 or 3
  const bool odd = quadrant == 1.0 || quadrant == 3.0;
  const double ss = odd ? cr : sr, cc = odd ? sr : cr;
  s = quadrant >= 2.0 ? -ss : ss;
  c = (quadrant == 1.0 || quadrant == 2.0) ? -cc : cc;
}

}  // namespace detail
}  // namespace freqmc
