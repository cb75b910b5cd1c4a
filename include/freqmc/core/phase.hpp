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
#include <cstdint>
#include <array>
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

// sin and cos of 2πt for a 32-bit fraction t = j/2^32 by fixed polynomials, for
// algorithms whose output must be the same bits everywhere (std::sin and std::cos are
// not correctly rounded, and differ between libraries): the blue-noise generators.

/// sin(2πr) = r Σ_m S[m] r^{2m} and cos(2πr) = Σ_m C[m] r^{2m}: the Taylor
/// coefficients (2π)^n/n! with their signs, correctly rounded to double (computed in
/// 60-digit decimal arithmetic). On |r| ≤ 1/8 the first omitted terms are below 1e-17.
inline constexpr double kSinTurn[9] = {0x1.921fb54442d18p+2,  -0x1.4abbce625be53p+5, 0x1.466bc6775aae2p+6,
                                       -0x1.32d2cce62bd86p+6, 0x1.50783487ee782p+5,  -0x1.e3074fde8871fp+3,
                                       0x1.e8f434d018d63p+1,  -0x1.6fadb9f155744p-1, 0x1.aaec32af93359p-4};
inline constexpr double kCosTurn[9] = {0x1.0000000000000p+0,  -0x1.3bd3cc9be45dep+4, 0x1.03c1f081b5ac4p+6,
                                       -0x1.55d3c7e3cbffap+6, 0x1.e1f506891babbp+5,  -0x1.a6d1f2a204a8cp+4,
                                       0x1.f9d38a3763cc3p+2,  -0x1.b6e24f44b128fp+0, 0x1.20c62c2f2d7f5p-2};

/// (cos 2πt, sin 2πt) for t = j/2^32, by an exact quarter-turn reduction and Horner's
/// rule with explicit fma: the same bits on every machine.
inline std::array<double, 2> fixed_turn(std::uint32_t j) noexcept {
  const std::uint32_t quadrant = ((j + (std::uint32_t{1} << 29)) >> 30) & 3u;  // nearest quarter turn
  const auto offset = static_cast<std::int32_t>(j - (quadrant << 30));     // exact, |offset| ≤ 2^29
  const double r = static_cast<double>(offset) * 0x1.0p-32, r2 = r * r;    // |r| ≤ 1/8, exact
  double s = kSinTurn[8], c = kCosTurn[8];
  for (int m = 7; m >= 0; --m) {
    s = std::fma(s, r2, kSinTurn[m]);
    c = std::fma(c, r2, kCosTurn[m]);
  }
  s *= r;
  // Rotate by quadrant quarter turns: exact swaps and sign changes, without branches
  // (the quadrant is random).
  const bool odd = (quadrant & 1u) != 0;
  const double a = odd ? s : c, b = odd ? c : s;
  const double x_sign = quadrant == 1u || quadrant == 2u ? -1.0 : 1.0, y_sign = quadrant >= 2u ? -1.0 : 1.0;
  return {x_sign * a, y_sign * b};
}

/// (cos 2πt, sin 2πt) for t = j/2^32 from a table of 2^10 turns and a short series:
/// t = (h + 1/2)/2^10 + δ/2π with |δ| ≤ π/2^10, cos δ and sin δ to degree 4 and 5
/// (omitted terms below 1e-18), then one rotation. The table comes from fixed_turn(), so
/// every value is the same bits on every machine.
class FixedTurnTable {
 public:
  static constexpr int kBits = 10;
  FixedTurnTable() {
    for (std::uint32_t h = 0; h < (1u << kBits); ++h)
      table_[h] = fixed_turn((h << (32 - kBits)) + (std::uint32_t{1} << (31 - kBits)));
  }
  std::array<double, 2> operator()(std::uint32_t j) const noexcept {
    constexpr double kTwoPiOver2to32 = 0x1.921fb54442d18p-30;  // 2π/2^32, correctly rounded
    const std::array<double, 2>& base = table_[j >> (32 - kBits)];
    const auto rest = static_cast<std::int32_t>(j & ((1u << (32 - kBits)) - 1)) - (1 << (31 - kBits));
    const double delta = static_cast<double>(rest) * kTwoPiOver2to32, z = delta * delta;
    const double c = std::fma(std::fma(z, 1.0 / 24.0, -0.5), z, 1.0);
    const double s = delta * std::fma(std::fma(z, 1.0 / 120.0, -1.0 / 6.0), z, 1.0);
    return {std::fma(base[0], c, -(base[1] * s)), std::fma(base[1], c, base[0] * s)};
  }

 private:
  std::array<std::array<double, 2>, (1u << kBits)> table_;
};

}  // namespace detail
}  // namespace freqmc
