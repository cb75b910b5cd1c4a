// SPDX-License-Identifier: MIT
// freqmc/analysis/variance.hpp — the variance of an integrator from spectra, and measured.
//
// With I_N = Σ_k f̂(k) conj Ŝ(k), μ(k) = E Ŝ(k) and C(k, k') = E[(Ŝ(k) − μ(k))·conj(Ŝ(k') − μ(k'))]:
//   E I_N − I = Σ_k f̂(k) conj μ(k) − f̂(0),
//   Var[I_N]  = Σ_{k,k'} f̂(k) conj f̂(k') conj C(k, k').
// For a stationary pattern (invariant in law under toroidal shifts: independent points,
// or any pattern after a random Cranley–Patterson shift) C vanishes off the diagonal and
//   Var[I_N] = Σ_k |f̂(k)|² C(k, k) = Σ_{k≠0} |f̂(k)|² E|Ŝ(k)|²   (DESIGN §3).
// A jittered pattern of n strata per axis is not stationary: C(k, k') survives when
// k − k' ∈ nZ^Dim, and the diagonal formula is then wrong. Each second-moment model
// below says whether it is stationary and on which lattice its cross terms live, and
// predicted_variance() uses the full form wherever the model is not stationary —
// never the diagonal one silently.
//
// Models (closed forms, derived in the comments): PoissonMoments, JitteredMoments,
// LatinHypercubeMoments, FixedPatternMoments (a deterministic pattern) and
// ShiftedMoments<Model> (any model after a random toroidal shift). Each also bounds the
// variance it gives a zero-mean function r by remainder_factor()·‖r‖², which bounds
// what the band ‖k‖∞ ≤ K leaves out (see predicted_variance).
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "freqmc/core/constants.hpp"
#include "freqmc/analysis/aliasing.hpp"
#include "freqmc/core/concepts.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/statistics.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/integrands/detail.hpp"
#include "freqmc/spectrum/direct.hpp"

namespace freqmc {
namespace detail {

/// φ(k/n) = E e^{−2πi(k/n)u} for u uniform on [0, 1): (1 − e^{−2πiν})/(2πiν) =
/// e^{−iπν}·sin(πν)/(πν), ν = k/n, 1 at k = 0. The product form does not cancel for
/// small ν (the difference form loses all digits at ν ≈ 10^-9), and with k = qn + r,
/// e^{−iπν} sin(πν) = e^{−iπr/n} sin(πr/n) for any integer q: exactly 0 when n | k ≠ 0.
inline std::complex<double> uniform_characteristic(std::int64_t k, std::int64_t n) noexcept {
  if (k == 0) return 1.0;
  // r ≡ k mod n in (−n/2, n/2]: t = r/(2n) within ±1/4, where its rounding moves
  // sin(2πt) by a relative u at most (near t = 1/2 it would be amplified by 1/(1 − 2t)).
  std::int64_t r = k % n;
  if (r > n / 2) r -= n;
  if (r <= -(n + 1) / 2) r += n;
  double s, c;
  sincos_turn(static_cast<double>(r) / (2.0 * static_cast<double>(n)), s, c);  // sin, cos of πr/n
  const double x = detail::pi * (static_cast<double>(k) / static_cast<double>(n));
  return std::complex<double>(c, -s) * (s / x);
}

/// 1 − |φ(k/n)|² = 1 − sinc²(x), x = πk/n, without cancellation: below |x| = 1 by its
/// series Σ_{m≥2} (−1)^m 2^{2m−1} x^{2m−2}/(2m)! (from sinc² x = (1 − cos 2x)/(2x²);
/// terms alternate and fall by 4x²/((2m+1)(2m+2)) ≤ 2/15, so 16 terms reach u), above it
/// directly (1 − sinc² ≥ 0.29 there, so the rounding of |φ|² is not amplified).
inline double uniform_power_deficit(std::int64_t k, std::int64_t n) noexcept {
  if (k == 0) return 0.0;
  const double x = detail::pi * (static_cast<double>(k) / static_cast<double>(n));
  if (std::abs(x) < 1.0) {
    const double x2 = x * x;
    double term = x2 / 3.0, sum = 0.0;
    for (int m = 2; m < 18; ++m) {
      sum += term;
      term *= -4.0 * x2 / ((2.0 * m + 1.0) * (2.0 * m + 2.0));
    }
    return sum;
  }
  return 1.0 - std::norm(uniform_characteristic(k, n));
}

inline bool divides(std::int64_t n, std::int64_t k) noexcept { return k % n == 0; }

/// Strata counts of the second-moment models: 1 ≤ n ≤ 2^62, so that k mod n and the
/// reduction into (−n/2, n/2] cannot overflow.
inline void check_strata(std::int64_t n, const char* what) {
  if (n < 1 || n > (std::int64_t{1} << 62)) fail(what, " = ", n, " must lie in [1, 2^62]");
}

}  // namespace detail

/// Independent uniform points with weights 1/N: μ(k) = [k = 0], C(k, k) = 1/N (k ≠ 0).
template <int Dim>
struct PoissonMoments {
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// N ≥ 1 points.
  /// @param points N.
  /// @pre N ≥ 1 (throws freqmc::invalid_argument).
  PoissonMoments(std::size_t points) : N(points) {
    if (N == 0) detail::fail("PoissonMoments: N = 0 points (a pattern needs at least one)");
  }
  /// The number of points N.
  std::size_t N;
  /// @return true: independent uniform points are stationary.
  bool stationary() const noexcept { return true; }
  /// @return no lattice of cross terms (zeros).
  std::array<std::int64_t, std::size_t{Dim}> period() const noexcept { return {}; }
  /// @param k the frequency.
  /// @return μ(k) = E Ŝ(k) = [k = 0].
  std::complex<double> mean(const Frequency<Dim>& k) const noexcept { return max_norm<Dim>(k) == 0 ? 1.0 : 0.0; }
  /// @param k a frequency.
  /// @param l a frequency.
  /// @return C(k, l) = [k = l ≠ 0]/N.
  std::complex<double> covariance(const Frequency<Dim>& k, const Frequency<Dim>& l) const noexcept {
    return k == l && max_norm<Dim>(k) != 0 ? 1.0 / static_cast<double>(N) : 0.0;
  }
  /// Independent points: Var(Σ r(x_i)/N) = ‖r‖²/N for a zero-mean r.
  /// @return 1/N.
  double remainder_factor() const noexcept { return 1.0 / static_cast<double>(N); }  // independent points
  /// @return sup_{k≠0} |μ(k)|² = 0.
  double max_mean_power() const noexcept { return 0.0; }                               // sup_{k≠0} |μ(k)|²
};

/// Jittered sampling of n strata per axis (N = n^Dim): with φ_D(k) = Π_j φ(k_j/n),
///   μ(k) = φ_D(k)·[n | k],  C(k, k') = (1/N)·[n | k − k']·(φ_D(k − k') − φ_D(k)·conj φ_D(k'))
/// (sum over cells of independent offsets; the cross terms need k ≡ k' mod n).
template <int Dim>
struct JitteredMoments {
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// n ≥ 1 strata per axis, at most 2^62 (k mod n stays within 64 bits).
  /// @param strata n.
  /// @pre 1 ≤ n ≤ 2^62 (throws freqmc::invalid_argument).
  JitteredMoments(std::int64_t strata) : n(strata) { detail::check_strata(n, "JitteredMoments: strata per axis n"); }
  /// The strata per axis n.
  std::int64_t n;
  /// @return false: plain jitter is not stationary.
  bool stationary() const noexcept { return false; }
  /// @return (n, …, n): C(k, k') ≠ 0 only for k − k' ∈ nZ^Dim.
  std::array<std::int64_t, std::size_t{Dim}> period() const noexcept {
    std::array<std::int64_t, std::size_t{Dim}> p;
    p.fill(n);
    return p;
  }
  /// @param k the frequency.
  /// @return φ_D(k) = Π_j φ(k_j/n), φ(ν) = e^{−iπν} sin(πν)/(πν) (1 at ν = 0).
  std::complex<double> phi(const Frequency<Dim>& k) const noexcept {
    std::complex<double> v = 1.0;
    for (auto kj : k) v *= detail::uniform_characteristic(kj, n);
    return v;
  }
  /// @param k the frequency.
  /// @return μ(k) = φ_D(k)·[n | k].
  std::complex<double> mean(const Frequency<Dim>& k) const noexcept {
    for (auto kj : k)
      if (!detail::divides(n, kj)) return 0.0;
    return phi(k);
  }
  /// @param k a frequency.
  /// @param l a frequency.
  /// @return C(k, l) = (1/N)·[n | k − l]·(φ_D(k − l) − φ_D(k)·conj φ_D(l)); at l = k,
  ///         (1 − Π_j |φ(k_j/n)|²)/N without cancellation.
  std::complex<double> covariance(const Frequency<Dim>& k, const Frequency<Dim>& l) const noexcept {
    if (k == l) {
      // 1 − Π_j(1 − a_j), a_j = 1 − |φ(k_j/n)|², accumulated as t + a(1 − t): no
      // cancellation when the k_j/n are small.
      double t = 0.0;
      for (auto kj : k) {
        const double a = detail::uniform_power_deficit(kj, n);
        t += a * (1.0 - t);
      }
      return t / cells();
    }
    Frequency<Dim> d;
    for (std::size_t j = 0; j < Dim; ++j) {
      d[j] = k[j] - l[j];
      if (!detail::divides(n, d[j])) return 0.0;
    }
    return (phi(d) - phi(k) * std::conj(phi(l))) / cells();
  }
  /// @return N = n^Dim.
  double cells() const noexcept { return std::pow(static_cast<double>(n), Dim); }
  /// Independent points, one per cell: Var(Σ r(x_c)/N) ≤ Σ_c E r(x_c)²/N² = ‖r‖²/N.
  /// @return 1/N.
  double remainder_factor() const noexcept { return 1.0 / cells(); }
  /// @return sup_{k≠0} |μ(k)|² = 0 (φ(m) = 0 at integers m ≠ 0).
  double max_mean_power() const noexcept { return 0.0; }  // φ(m) = 0 at integers m ≠ 0
};

/// Latin hypercube sampling of N points: per axis the strata are a uniform random
/// permutation, so a pair of distinct points sits in a uniform pair of distinct strata.
/// With φ_a(k) = e^{−2πika/N} φ(k/N) the characteristic function of stratum a,
///   μ(k) = Π_j φ(k_j/N)·[N | k_j],
///   E[Ŝ(k) conj Ŝ(k')] = (1/N)[k = k'] + ((N−1)/N)·Π_j h(k_j, k'_j),
///   h(k, k') = φ(k/N) conj φ(k'/N)·(N²[N | k][N | k'] − N[N | k − k'])/(N(N − 1)).
template <int Dim>
struct LatinHypercubeMoments {
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// N ≥ 1 points (strata per axis), at most 2^62.
  /// @param points N.
  /// @pre 1 ≤ N ≤ 2^62 (throws freqmc::invalid_argument).
  LatinHypercubeMoments(std::int64_t points) : N(points) { detail::check_strata(N, "LatinHypercubeMoments: points N"); }
  /// The number of points N.
  std::int64_t N;
  /// @return false: a Latin hypercube is not stationary.
  bool stationary() const noexcept { return false; }
  /// @return (N, …, N): the lattice of its cross terms.
  std::array<std::int64_t, std::size_t{Dim}> period() const noexcept {
    std::array<std::int64_t, std::size_t{Dim}> p;
    p.fill(N);
    return p;
  }
  /// @param k the frequency.
  /// @return μ(k) = Π_j φ(k_j/N)·[N | k_j].
  std::complex<double> mean(const Frequency<Dim>& k) const noexcept {
    std::complex<double> v = 1.0;
    for (auto kj : k) {
      if (!detail::divides(N, kj)) return 0.0;
      v *= detail::uniform_characteristic(kj, N);
    }
    return v;
  }
  /// @param k a frequency.
  /// @param l a frequency.
  /// @return C(k, l) = E[Ŝ(k) conj Ŝ(l)] − μ(k) conj μ(l) (the second moment of the class
  ///         comment); variance(k) at l = k.
  std::complex<double> covariance(const Frequency<Dim>& k, const Frequency<Dim>& l) const noexcept {
    const double n = static_cast<double>(N);
    if (k == l) return variance(k);
    std::complex<double> pair = 1.0;
    for (std::size_t j = 0; j < Dim; ++j) {
      const double both = detail::divides(N, k[j]) && detail::divides(N, l[j]) ? n * n : 0.0;
      const double diff = detail::divides(N, k[j] - l[j]) ? n : 0.0;
      if (both - diff == 0.0) {
        pair = 0.0;
        break;
      }
      pair *= detail::uniform_characteristic(k[j], N) * std::conj(detail::uniform_characteristic(l[j], N)) *
              (both - diff) / (n * (n - 1.0));
    }
    const std::complex<double> second = (k == l ? 1.0 / n : 0.0) + (n - 1.0) / n * pair;
    return second - mean(k) * std::conj(mean(l));
  }
  /// C(k, k) by cases, so that it does not cancel: with m the axes where N ∤ k_j (an
  /// axis with N | k_j ≠ 0 makes h = |φ(integer)|² = 0, and C = 1/N), h = 1 on the axes
  /// k_j = 0 and −|φ_j|²/(N − 1) on the m others; m = 0 is k = 0 (C = 0), m = 1 gives
  /// (1 − |φ_j|²)/N, and m ≥ 2 gives 1/N + (N − 1)/N·Π_j h_j, whose second term is at
  /// most Π_j|φ_j|²/(N(N − 1)^{m−1}) ≤ 1/(2N) in size (N ≥ 3; N = 2: |φ(1/2)|⁴ =
  /// 16/π⁴ < 1/2): no cancellation.
  /// @param k the frequency.
  /// @return C(k, k).
  double variance(const Frequency<Dim>& k) const noexcept {
    const double n = static_cast<double>(N);
    int moving = 0;
    std::size_t axis = 0;
    double product = 1.0;
    for (std::size_t j = 0; j < Dim; ++j) {
      if (k[j] == 0) continue;
      if (detail::divides(N, k[j])) return 1.0 / n;
      ++moving, axis = j;
      product *= -std::norm(detail::uniform_characteristic(k[j], N)) / (n - 1.0);
    }
    if (moving == 0) return 0.0;
    if (moving == 1) return detail::uniform_power_deficit(k[axis], N) / n;
    return 1.0 / n + (n - 1.0) / n * product;
  }
  /// Var_LHS ≤ N/(N − 1)·Var_MC = ‖r‖²/(N − 1) (A. B. Owen, "Monte Carlo variance of
  /// scrambled net quadrature", SIAM J. Numer. Anal. 34(5), 1997, for Latin hypercubes);
  /// N = 1 is one uniform point, Var = ‖r‖².
  /// @return 1/(N − 1), or 1 for N = 1.
  double remainder_factor() const noexcept { return N == 1 ? 1.0 : 1.0 / (static_cast<double>(N) - 1.0); }
  /// @return sup_{k≠0} |μ(k)|² = 0.
  double max_mean_power() const noexcept { return 0.0; }
};

/// A deterministic pattern: μ(k) = Ŝ(k) (exact, on the grid it was made for), C = 0.
template <int Dim>
struct FixedPatternMoments {
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// Ŝ on the grid the model was made for.
  Spectrum<Dim> spectrum;
  /// Σ_i |w_i|.
  double mass = 0.0;  // Σ_i |w_i|
  /// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim> (a static_assert says so).
  /// @param p the pattern.
  /// @param grid the frequencies ‖k‖∞ ≤ K of its spectrum.
  /// @pre as direct_spectrum() (throws freqmc::invalid_argument).
  template <class Pattern>
  FixedPatternMoments(const Pattern& p, const FrequencyGrid<Dim>& grid)
      : spectrum(direct_spectrum(p, grid)), mass(detail::weight_mass(detail::as_view(p))) {
    detail::require_pattern<Pattern>();
  }
  /// @return true: no randomness, no cross terms.
  bool stationary() const noexcept { return true; }  // no randomness: no cross terms
  /// @return no lattice of cross terms (zeros).
  std::array<std::int64_t, std::size_t{Dim}> period() const noexcept { return {}; }
  /// Ŝ(k) on the grid the model was made for; refused outside it.
  /// @param k the frequency.
  /// @pre k on the model's grid (throws freqmc::invalid_argument).
  /// @return μ(k) = Ŝ(k).
  std::complex<double> mean(const Frequency<Dim>& k) const {
    if (!spectrum.grid().contains(k))
      detail::fail("FixedPatternMoments: its spectrum was computed for K = ", spectrum.grid().bound(), ", and k = ",
                   detail::text<Dim>(k), " lies outside");
    return spectrum(k);
  }
  /// @return C = 0: a deterministic pattern.
  std::complex<double> covariance(const Frequency<Dim>&, const Frequency<Dim>&) const noexcept { return 0.0; }
  /// @return 0: a deterministic pattern has no variance.
  double remainder_factor() const noexcept { return 0.0; }  // deterministic
  /// sup over all k ≠ 0 (in the band or not) of |Ŝ(k)|² ≤ (Σ_i|w_i|)², for weights of
  /// either sign.
  /// @return (Σ_i|w_i|)².
  double max_mean_power() const noexcept { return mass * mass; }
};

/// Any model after a random toroidal shift u: Ŝ'(k) = e^{−2πik·u} Ŝ(k), so for k ≠ 0
/// μ'(k) = 0 and C'(k, k') = [k = k']·E|Ŝ(k)|² = [k = k'](C(k, k) + |μ(k)|²); Ŝ'(0) = Ŝ(0).
template <class Model>
struct ShiftedMoments {
  /// The dimension, the base model's.
  static constexpr int dimension = Model::dimension;
  /// The model of the pattern before the shift.
  Model base;
  /// @return true: a random shift makes any pattern stationary.
  bool stationary() const noexcept { return true; }
  /// @return no lattice of cross terms (zeros).
  std::array<std::int64_t, std::size_t{dimension}> period() const noexcept { return {}; }
  /// @param k the frequency.
  /// @pre the base model's preconditions at k = 0 (FixedPatternMoments throws outside its grid).
  /// @return μ'(k) = [k = 0]·μ(0).
  std::complex<double> mean(const Frequency<dimension>& k) const {
    return max_norm<dimension>(k) == 0 ? base.mean(k) : 0.0;
  }
  /// @param k a frequency.
  /// @param l a frequency.
  /// @pre the base model's preconditions at k (FixedPatternMoments throws outside its grid).
  /// @return C'(k, l) = [k = l]·(C(k, k) + |μ(k)|²) for k ≠ 0, C(0, 0) at k = l = 0.
  std::complex<double> covariance(const Frequency<dimension>& k, const Frequency<dimension>& l) const {
    if (k != l) return 0.0;
    if (max_norm<dimension>(k) == 0) return base.covariance(k, k);
    return base.covariance(k, k) + std::norm(base.mean(k));
  }
  /// Var(R) = E_u Var(R | u) + Var_u E(R | u) ≤ (base factor + sup_{k≠0}|μ(k)|²)·‖r‖².
  /// @return base.remainder_factor() + base.max_mean_power().
  double remainder_factor() const { return base.remainder_factor() + base.max_mean_power(); }
  /// @return sup_{k≠0} |μ'(k)|² = 0.
  double max_mean_power() const noexcept { return 0.0; }
};

/// The variance and bias of I_N predicted from spectra, over the frequencies of a grid.
struct VariancePrediction {
  /// Var[I_N] over the band.
  double variance = 0.0;  // Var[I_N]
  /// E[I_N] − I over the band.
  double bias = 0.0;      // E[I_N] − I
  /// true: Σ_k |f̂(k)|² C(k, k); false: the full form with cross terms.
  bool stationary = true; // true: Σ_k |f̂(k)|² C(k, k); false: the full form with cross terms
  /// ≥ |√Var[I_N] − √variance|, what the band leaves out, when it is known (absent when
  /// the integrand gives neither ∫f² nor a finite tail bound).
  std::optional<double> std_truncation_bound;
  /// @return which form was computed, as a sentence (static storage).
  const char* form() const noexcept {
    return stationary ? "stationary: sum over k of |f(k)|^2 C(k,k)"
                      : "full second-moment form: cross terms C(k,k') for k - k' on the pattern's lattice";
  }
};

/// Var[I_N] and E[I_N] − I for the integrand f and a pattern's second-moment model, over
/// ‖k‖∞ ≤ K. What the band leaves out, R = Σ_i w_i r(x_i) for the high-pass r = f − S_K f,
/// has Var R ≤ remainder_factor·‖r‖², ‖r‖² = Σ_{‖k‖∞>K}|f̂(k)|² (Parseval) = ‖f‖² −
/// Σ_{‖k‖∞≤K}|f̂(k)|² when f knows ‖f‖², else at most (Σ_{‖k‖∞>K}|f̂(k)|)²; and by
/// Minkowski |√Var[I_N] − √variance| ≤ √Var R. Cost: O(|grid|) for stationary models,
/// O(|grid|·Π_j(2K/p_j + 1)) with cross terms on the lattice p (for jitter p = n).
/// Var[I_N] = Σ_{k,k'} f̂(k) conj f̂(k') conj C(k, k'), E I_N − I = Σ_k f̂(k) conj μ(k) − f̂(0).
/// @tparam Model a second-moment model of dimension Dim (a static_assert says so).
/// @tparam F an integrand with coefficient(k) (a static_assert says so).
/// @param model the pattern's second-moment model.
/// @param f the integrand.
/// @param grid the band ‖k‖∞ ≤ K.
/// @pre as integrand_spectrum() (throws freqmc::invalid_argument).
/// @pre f.squared_norm(), when f has one, finite and ≥ 0; else f.tail_bound(K), when it
///      has one, ≥ 0 or +∞ (throws freqmc::invalid_argument).
/// @pre the model's preconditions on the grid's frequencies, and the sums finite (throws
///      freqmc::invalid_argument).
/// @return the variance, the bias, the form used, and a bound on what the band leaves out
///         of the standard deviation when one is known.
template <class Model, class F, int Dim = F::dimension>
VariancePrediction predicted_variance(const Model& model, const F& f, const FrequencyGrid<Dim>& grid) {
  detail::require_coefficients<F>();
  static_assert(Model::dimension == Dim, "freqmc: the model and the integrand have different dimensions");
  const Spectrum<Dim> fk = integrand_spectrum(f, grid);
  // What the band leaves out, checked before the sums: ≥ ‖r‖².
  std::optional<double> high_pass;
  if constexpr (has_squared_norm_v<F>) {
    const double norm = static_cast<double>(f.squared_norm());
    if (!(norm >= 0.0 && std::isfinite(norm)))
      detail::fail("the integrand's squared_norm() is ", norm, ": ∫f² must be finite and ≥ 0");
    CompensatedSum inside;
    for (std::size_t a = 0; a < grid.size(); ++a) inside.add(std::norm(fk[a]));
    // The difference of two nearly equal sums: allow their rounding, 8u·‖f‖².
    high_pass = std::max(0.0, norm - inside.value()) + 8.0 * 0x1.0p-53 * norm;
  } else if constexpr (has_tail_bound_v<F>) {
    const double tail = static_cast<double>(f.tail_bound(grid.bound()));
    detail::check_tail_bound(tail, "the integrand's tail_bound(K)", grid.bound());
    high_pass = tail * tail;
  }
  const std::int64_t K = grid.bound();
  VariancePrediction out;
  out.stationary = model.stationary();
  CompensatedSum variance, mean;
  const auto period = model.period();
  for (std::size_t a = 0; a < grid.size(); ++a) {
    const Frequency<Dim> k = grid.frequency(a);
    mean.add((fk[a] * std::conj(model.mean(k))).real());
    if (fk[a] == 0.0) continue;
    if (out.stationary) {
      variance.add(std::norm(fk[a]) * model.covariance(k, k).real());
      continue;
    }
    // k' = k + period ⊙ m for every m with k' in the grid.
    Frequency<Dim> m, lo, hi;
    for (std::size_t j = 0; j < Dim; ++j) {
      lo[j] = -((k[j] + K) / period[j]);
      hi[j] = (K - k[j]) / period[j];
      m[j] = lo[j];
    }
    for (;;) {
      Frequency<Dim> l;
      for (std::size_t j = 0; j < Dim; ++j) l[j] = k[j] + period[j] * m[j];
      const std::complex<double> fl = fk[grid.index(l)];
      if (fl != 0.0) variance.add((fk[a] * std::conj(fl) * std::conj(model.covariance(k, l))).real());
      std::size_t j = 0;
      while (j < Dim && m[j] == hi[j]) m[j] = lo[j], ++j;
      if (j == Dim) break;
      ++m[j];
    }
  }
  out.variance = std::max(variance.value(), 0.0);
  out.bias = mean.value() - static_cast<double>(fk(Frequency<Dim>{}).real());
  if (!std::isfinite(variance.value()) || !std::isfinite(out.bias))
    detail::fail("predicted_variance: the spectral sums over K = ", K, " overflow (variance ", variance.value(), ", bias ",
                 out.bias, ")");
  if (high_pass) {
    const double bound = std::sqrt(model.remainder_factor() * *high_pass);
    if (std::isfinite(bound)) out.std_truncation_bound = bound;  // +∞ (an infinite tail): no bound
  }
  return out;
}

/// The measured statistics of the error I_N − I over realizations [first, first + count)
/// of a generator: mean (the bias), variance and their standard errors, mergeable
/// across shards (RunningMoments).
/// @tparam Generator a pattern generator G(N, realization) (a static_assert says so).
/// @tparam F an integrand with integral() (a static_assert says so).
/// @param generator the generator.
/// @param N the number of points of each pattern.
/// @param f the integrand.
/// @param first the first realization.
/// @param count the number of realizations.
/// @pre count ≥ 1 and first + count ≤ 2^64 − 1 (throws freqmc::invalid_argument).
/// @pre the generator's and integration_error()'s preconditions for each realization,
///      and each error accepted by RunningMoments::add() (throws freqmc::invalid_argument,
///      naming the realization).
/// @return the moments of I_N − I over the realizations.
template <class Generator, class F>
RunningMoments measured_error(const Generator& generator, std::size_t N, const F& f, std::uint64_t first,
                              std::uint64_t count) {
  static_assert(is_pattern_generator_v<Generator>, "freqmc: measured_error needs a pattern generator G(N, realization)");
  detail::require_integral<F>();
  detail::check_realizations(first, count, "measured_error");
  RunningMoments m;
  for (std::uint64_t r = first; r - first < count; ++r) {
    try {
      m.add(integration_error(generator(N, r), f));
    } catch (const invalid_argument& e) {
      detail::rethrow_with(e, "measured_error: realization ", r);
    }
  }
  return m;
}

}  // namespace freqmc
