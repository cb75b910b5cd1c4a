// SPDX-License-Identifier: MIT
// freqmc/core/phase.hpp — phases k·x mod 1 without lost digits, and sin/cos of 2πt.
//
// Every exponential e^{−2πi k·x} in freqmc is computed as
//   t = k·x mod 1   (error-free: the product k·x is split exactly by one fma),
//   (sin 2πt, cos 2πt) by an exact quarter-turn reduction and Taylor polynomials,
// so that |k| = 10^6 or 10^9 costs no more digits than |k| = 1: a phase k·x rounds
// once, when its reduced value t is formed (absolute error ≤ 2^-53), a sum of D of
// them D times. Everything is branch-free; where the target has FMA instructions
// (x86-64 with -march=native or -mfma) loops over arrays vectorize, elsewhere
// std::fma is a correct but slow library call.
#pragma once

#include <cmath>
#include <cstddef>
#include <utility>

#if defined(__FAST_MATH__)
#error "freqmc needs IEEE arithmetic: its error-free products and compensated sums do not survive -ffast-math"
#endif

namespace freqmc {
namespace detail {

/// The integer nearest to x (ties to even) for |x| < 2^51: adding 1.5·2^52 leaves
/// no fraction bits, so the sum rounds x exactly once.
inline double nearest_integer(double x) noexcept {
  constexpr double kShift = 0x1.8p52;
  return (x + kShift) - kShift;
}

/// A representative of (k·x) mod 1 of magnitude at most 1/2 + ulp(k·x)/2 (below
/// 0.52 for |k·x| < 2^48), k integer-valued: the product k·x = p + e is exact, p the
/// rounded product and e = fma(k, x, −p). Only the final addition rounds.
inline double phase(double k, double x) noexcept {
  const double p = k * x;
  const double e = std::fma(k, x, -p);
  return (p - nearest_integer(p)) + e;  // p − nearest(p) is exact
}

/// A representative of Σ_j (k_j·x_j) mod 1 of magnitude at most 0.52·D, for D pairs
/// with |k_j·x_j| < 2^48, each product split exactly; D roundings in all.
template <int D>
inline double phase(const double* k, const double* x) noexcept {
  double fraction = 0.0, residual = 0.0;
  for (int j = 0; j < D; ++j) {
    const double p = k[j] * x[j];
    residual += std::fma(k[j], x[j], -p);
    fraction += p - nearest_integer(p);
  }
  return fraction + residual;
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

/// Horner's rule on c[0] + c[1] z + … + c[N−1] z^{N−1}, unrolled at compile time (a
/// loop over the coefficients would keep callers' loops from vectorizing).
template <std::size_t... I>
inline double horner(const double (&c)[sizeof...(I)], double z, std::index_sequence<I...>) noexcept {
  double p = 0.0;
  ((p = p * z + c[sizeof...(I) - 1 - I]), ...);
  return p;
}

/// sin(2πt) and cos(2πt) for |t| < 2^48, within about 1 ulp.
inline void sincos_turn(double t, double& s, double& c) noexcept {
  const double q = nearest_integer(4.0 * t);  // nearest quarter turn
  const double r = t - 0.25 * q;              // exact (Sterbenz), |r| ≤ 1/8
  const double r2 = r * r;
  constexpr auto terms = std::make_index_sequence<TurnPolynomials::kTerms>{};
  const double sr = horner(kTurn.sin, r2, terms) * r, cr = horner(kTurn.cos, r2, terms);
  // Rotate by q quarter turns (q mod 4, as q − 4·nearest(q/4) ∈ {−2, …, 2}): exact
  // swaps and sign changes.
  double quadrant = q - 4.0 * nearest_integer(0.25 * q);
  quadrant = quadrant < 0.0 ? quadrant + 4.0 : quadrant;  // 0, 1, 2 or 3
  const bool odd = quadrant == 1.0 || quadrant == 3.0;
  const double ss = odd ? cr : sr, cc = odd ? sr : cr;
  s = quadrant >= 2.0 ? -ss : ss;
  c = (quadrant == 1.0 || quadrant == 2.0) ? -cc : cc;
}

}  // namespace detail
}  // namespace freqmc
