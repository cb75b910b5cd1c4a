// SPDX-License-Identifier: MIT
// freqmc/analysis/boundary_aliasing.hpp — the error of an integrand that is not periodic
// as aliasing at DC, made rigorous by its boundary part (the paper's §4).
//
// On the torus f = Π_j g_j jumps at the seam, Σ_k |f̂(k)| diverges, and aliasing_error
// has no truncation bound. Split each factor g_j = B_j + P_j (integrands/nonperiodic.hpp):
// B_j its boundary part of order M (the jumps of g_j^{(m)}, m < M, at the seam and at
// its breakpoints, as Bernoulli polynomials: integrands/boundary.hpp), P_j = g_j − B_j
// periodic to order M, |P̂_j(k)| = O(|k|^−(M+1)). Then f = Σ_A T_A over the subsets A of
// the axes, T_A = Π_{j∈A} B_j Π_{j∉A} P_j, and the error is
//   I_N − I = V_K + Σ_{A≠∅} (E_A − V_{A,K}) + R_∅,
// V_K = Σ_{‖k‖∞≤K} f̂(k) conj(Ŝ(k)) − f̂(0) the in-band sum (aliasing_error's value),
// E_A = Σ_i w_i T_A(x_i) − ∫T_A the error of term A, computed from the points (B_j and
// P_j are known in x), V_{A,K} its in-band part from the coefficients: their difference
// is what term A aliases from beyond K, exactly. What remains, R_∅ = Σ_{‖k‖∞>K}
// P̂(k) conj(Ŝ(k)) with P = Π_j P_j, converges absolutely:
//   |R_∅| ≤ Σ_i|w_i| · (Π_j (S_j + T_j) − Π_j S_j),
// S_j = Σ_{|n|≤K} |P̂_j(n)|, T_j ≥ Σ_{|n|>K} |P̂_j(n)| (remainder_tail_bound). So the
// boundary's share beyond the band is computed, not bounded, and the bound is the
// periodic remainder's, O(K^−M).
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "freqmc/analysis/aliasing.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/integrands/genz.hpp"

namespace freqmc {

/// The error of a separable non-periodic integrand as aliasing at DC with the boundary's
/// share beyond the band computed (see the file comment).
struct BoundaryAliasingError {
  /// The in-band sum V_K, as aliasing_error computes it (boundary_tail set, no bound).
  AliasingError spectral;
  /// Σ_{A≠∅} (E_A − V_{A,K}): what the boundary parts alias from beyond K, from the points.
  double boundary = 0.0;
  /// V_K + boundary: the error but for the periodic remainder's tail.
  double value = 0.0;
  /// ≥ |(I_N − I) − value|: Σ|w_i|·(Π_j (S_j + T_j) − Π_j S_j), the remainder's tail.
  double truncation_bound = 0.0;
  /// ≥ the rounding error of value (the sums over the points and the band).
  double rounding_bound = 0.0;
  /// The boundary parts' order M.
  int order = 0;
};

/// The error of f = Π_j g_j (non-periodic factors) on a pattern, with the boundary's
/// share beyond ‖k‖∞ ≤ K computed and a rigorous bound on the rest (file comment).
/// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim>.
/// @tparam Factor a non-periodic 1-D factor (integrands/nonperiodic.hpp).
/// @param pattern the pattern.
/// @param pattern_spectrum Ŝ on the grid ‖k‖∞ ≤ K (direct_spectrum: within kDirectAccuracy).
/// @param f the integrand.
/// @param M the boundary parts' order, 1 … 16: the bound falls like K^−M.
/// @pre 1 ≤ M ≤ 16, Dim ≤ 3, and aliasing_error's preconditions (throws freqmc::invalid_argument).
/// @return the in-band sum, the boundary's share beyond it, and the bounds.
template <class Pattern, class Factor, int Dim>
BoundaryAliasingError boundary_aliasing_error(const Pattern& pattern, const Spectrum<Dim>& pattern_spectrum,
                                              const integrands::FactorProduct<Factor, Dim>& f, int M = 4) {
  static_assert(Dim <= 3, "freqmc: boundary_aliasing_error expands 2^Dim terms; Dim ≤ 3");
  detail::require_pattern<Pattern>();
  if (M < 1 || M > 16) detail::fail("boundary_aliasing_error: the order M = ", M, " must be 1 … 16");
  const FrequencyGrid<Dim>& grid = pattern_spectrum.grid();
  const std::int64_t K = grid.bound();
  BoundaryAliasingError out;
  out.order = M;
  out.spectral = aliasing_error(pattern, pattern_spectrum, f);
  const auto view = detail::as_view(pattern);
  const double mass = detail::weight_mass(view);

  // Per axis: B_j and P_j at −K … K (P̂ = ĝ − B̂), S_j and T_j.
  const std::vector<Factor>& g = f.factors();
  std::vector<integrands::BoundaryPart> B;
  std::vector<std::vector<std::complex<double>>> Bk(Dim), Pk(Dim);
  std::vector<double> S(Dim, 0.0), T(Dim, 0.0), l1(Dim, 0.0);
  for (std::size_t j = 0; j < static_cast<std::size_t>(Dim); ++j) {
    B.push_back(g[j].boundary_part(M));
    for (std::int64_t n = -K; n <= K; ++n) {
      const Frequency<1> k{n};
      const std::complex<double> b = B[j].coefficient(k), p = g[j].coefficient(k) - b;
      Bk[j].push_back(b);
      Pk[j].push_back(p);
      S[j] += std::abs(p);
      l1[j] += std::abs(b) + std::abs(p);
    }
    T[j] = g[j].remainder_tail_bound(K, M);
  }
  // The 2^Dim − 1 terms with a boundary factor: E_A from the points, V_{A,K} from the band.
  CompensatedSum boundary;
  double magnitude = 0.0;  // Σ |terms| summed, for the rounding bound
  for (unsigned A = 1; A < (1u << Dim); ++A) {
    CompensatedSum E;
    for (std::size_t i = 0; i < view.size(); ++i) {
      // t = w_i Π_j (B_j or P_j = g_j − B_j)(x_ij); `size` bounds the magnitudes its
      // rounding is relative to (P_j = g_j − B_j cancels: |g_j| + |B_j|).
      double t = view.weight(i), size = std::abs(t);
      for (int j = 0; j < Dim; ++j) {
        const Point<1> x(view.coordinate(j, i));
        const auto J = static_cast<std::size_t>(j);
        const double b = B[J](x);
        if (A >> j & 1u) {
          t *= b;
          size *= std::abs(b);
        } else {
          const double v = g[J](x);
          t *= v - b;
          size *= std::abs(v) + std::abs(b);
        }
      }
      E.add(t);
      magnitude += size;
    }
    // ∫T_A = 0: each B_j integrates to 0. V_{A,K} = Σ_k T̂_A(k) conj(Ŝ(k)) over the band.
    CompensatedSum V;
    Frequency<Dim> k;
    k.fill(-K);
    for (std::size_t flat = 0; flat < grid.size(); ++flat, detail::next_frequency<Dim>(k, K)) {
      std::complex<double> c = 1.0;
      for (int j = 0; j < Dim; ++j) {
        const auto J = static_cast<std::size_t>(j);
        const auto at = static_cast<std::size_t>(k[J] + K);
        c *= (A >> j & 1u) ? Bk[J][at] : Pk[J][at];
      }
      const std::complex<double> s = pattern_spectrum[flat];
      const double term = c.real() * s.real() + c.imag() * s.imag();
      V.add(term);
      magnitude += std::abs(term);
    }
    boundary.add(E.value());
    boundary.add(-V.value());
  }
  out.boundary = boundary.value();
  out.value = out.spectral.value + out.boundary;
  // Π_j (S_j + T_j) − Π_j S_j = Σ_{A≠∅} Π_{j∈A} T_j Π_{j∉A} S_j, summed term by term: the
  // difference itself would cancel to nothing once T_j < u·S_j.
  double tail = 0.0, coefficients = 1.0;
  for (unsigned A = 1; A < (1u << Dim); ++A) {
    double term = 1.0;
    for (std::size_t j = 0; j < static_cast<std::size_t>(Dim); ++j) term *= (A >> j & 1u) ? T[j] : S[j];
    tail += term;
  }
  for (std::size_t j = 0; j < static_cast<std::size_t>(Dim); ++j) coefficients *= l1[j];
  out.truncation_bound = detail::rounded_up(mass * tail, 8);
  // Per unit of `magnitude` (Σ of the terms' sizes): a term's Dim products (Dim·u), its
  // factors' evaluations and the subtractions g_j − B_j (6u granted in all), and the
  // compensated sums' 2u: (Dim + 8)u. And the coefficients of the 2^Dim terms against
  // Ŝ's error kDirectAccuracy·Σ|w_i|.
  out.rounding_bound = out.spectral.rounding_bound + (Dim + 8) * 0x1.0p-53 * magnitude +
                       static_cast<double>(1u << Dim) * detail::kDirectAccuracy * mass * coefficients;
  return out;
}

}  // namespace freqmc
