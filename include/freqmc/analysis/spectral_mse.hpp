// SPDX-License-Identifier: MIT
// freqmc/analysis/spectral_mse.hpp — the spectral side of a sweep: the mean
// squared error a sampler's expected power spectrum predicts for an integrand (or a
// random family of integrands), to set beside the measured one (sweep.hpp).
//
// For a stationary pattern with Ŝ(0) = 1 (uniform weights 1/N; randomly shifted
// patterns, Poisson, Poisson disk) the error is Σ_{k≠0} f̂(k) conj Ŝ(k), its mean is 0
// and its variance Σ_{k≠0} |f̂(k)|² E|Ŝ(k)|² (Durand 2011 §2.4, DESIGN §5), with
// E|Ŝ(k)|² = E P(k)/N for the periodogram P = N|Ŝ|². For a random family, |f̂(k)|² is
// averaged over its members (patterns independent of the integrand). Over ‖k‖∞ ≤ K
// the sum is exact up to the estimate of E P; beyond K it is estimated as white,
// (‖f‖² − Σ_{‖k‖∞≤K} |f̂(k)|²)/N, which is what E P(k) → 1 at high frequencies gives
// (true of every sampler here, whose power is flat far above its rate) — reported
// apart, as `tail`. Not for non-stationary patterns (plain jitter, unshifted QMC):
// their cross terms are the subject of variance.hpp's predicted_variance.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#include "freqmc/analysis/aliasing.hpp"
#include "freqmc/analysis/power.hpp"
#include "freqmc/core/concepts.hpp"
#include "freqmc/core/summation.hpp"

namespace freqmc {

/// |f̂(k)|² on a grid.
/// @tparam F an integrand with coefficient(k) (a static_assert says so).
/// @param f the integrand.
/// @param grid the frequencies ‖k‖∞ ≤ K.
/// @pre integrand_spectrum()'s preconditions, and the power spectrum fits in memory
///      (throws freqmc::invalid_argument).
/// @pre every |f̂(k)|² finite (throws freqmc::invalid_argument, naming k).
/// @return |f̂(k)|² on the grid.
template <class F, int Dim = F::dimension>
PowerSpectrum<Dim> integrand_power(const F& f, const FrequencyGrid<Dim>& grid) {
  const Spectrum<Dim> fk = integrand_spectrum(f, grid);
  PowerSpectrum<Dim> p(grid);
  for (std::size_t a = 0; a < grid.size(); ++a) {
    p[a] = std::norm(fk[a]);
    if (!std::isfinite(p[a]))
      detail::fail("integrand_power: |f̂(k)|² overflows at k = ", detail::text<Dim>(grid.frequency(a)));
  }
  return p;
}

/// The mean of |f̂_r(k)|² over members r ∈ [first, first + count) of a random family,
/// and the mean of ‖f_r‖² (for the tail), when the members know it.
/// @tparam Dim the dimension.
template <int Dim>
struct FamilyPower {
  /// The mean of |f̂_r(k)|² over the members.
  PowerSpectrum<Dim> power;
  /// The mean of ‖f_r‖² = ∫f_r², or −1 when the members have no squared_norm().
  double squared_norm = -1;  // < 0: unknown
};
/// The mean of |f̂_r(k)|² over members r ∈ [first, first + count) of a random family,
/// and that of ∫f_r² when the members have squared_norm() (has_squared_norm_v).
/// @tparam Family a callable, family(r) the member r: an integrand with coefficient(k).
/// @param family the family.
/// @param grid the frequencies ‖k‖∞ ≤ K.
/// @param first the first member.
/// @param count the number of members.
/// @pre count ≥ 1 and first + count ≤ 2^64 − 1 (throws freqmc::invalid_argument).
/// @pre the power spectrum fits in memory (throws freqmc::invalid_argument).
/// @pre for each member r, family(r)'s and integrand_power()'s preconditions, and its
///      squared_norm(), where the members have one, finite and ≥ 0 (throws
///      freqmc::invalid_argument, naming r).
/// @return power = Σ_r |f̂_r(k)|²/count; squared_norm = Σ_r ∫f_r²/count, or −1 when the
///         members have no squared_norm().
template <class Family, int Dim = std::decay_t<decltype(std::declval<const Family&>()(std::uint64_t{}))>::dimension>
FamilyPower<Dim> family_power(const Family& family, const FrequencyGrid<Dim>& grid, std::uint64_t first,
                              std::uint64_t count) {
  using F = std::decay_t<decltype(family(std::uint64_t{}))>;
  detail::check_realizations(first, count, "family_power");
  FamilyPower<Dim> out{PowerSpectrum<Dim>(grid), 0.0};
  for (std::uint64_t r = first; r - first < count; ++r) {
    try {
      const F f = family(r);
      const PowerSpectrum<Dim> p = integrand_power(f, grid);
      for (std::size_t a = 0; a < grid.size(); ++a) out.power[a] += p[a] / static_cast<double>(count);
      if constexpr (has_squared_norm_v<F>) {
        const double norm = static_cast<double>(f.squared_norm());
        if (!(norm >= 0.0 && std::isfinite(norm)))
          detail::fail("squared_norm() is ", norm, ": ∫f² must be finite and ≥ 0");
        out.squared_norm += norm / static_cast<double>(count);
      }
    } catch (const invalid_argument& e) {
      detail::rethrow_with(e, "family_power: member ", r);
    }
  }
  if constexpr (!has_squared_norm_v<F>) out.squared_norm = -1;
  return out;
}

/// The predicted mean squared error of a stationary sampler of N points: the band's
/// part Σ_{0<‖k‖∞≤K} F(k)·E P(k)/N, its standard error from the expected power's
/// (realizations independent of those it is compared with), and the white tail.
struct SpectralPrediction {
  /// Σ_{0<‖k‖∞≤K} F(k)·E P(k)/N.
  double band = 0;           // over the grid
  /// The standard error of `band` from E P's estimate, √(2 Σ_{0<‖k‖∞≤K} (F(k)·SE_k/N)²)
  /// with SE_k the standard error of E P(k) (the 2 for the correlated ± pairs); +∞ from
  /// one realization.
  double band_error = 0;     // standard error of `band` from E P's estimate (+∞ from one realization)
  /// The white tail max(0, ‖f‖² − Σ_{‖k‖∞≤K} F(k))/N; 0 when ‖f‖² is unknown.
  double tail = 0;           // (‖f‖² − Σ F)/N, 0 when ‖f‖² is unknown
  /// @return the predicted mean squared error, band + tail.
  double mse() const noexcept { return band + tail; }
};
/// Refuses N = 0, an expected power without realizations, grids that differ, a NaN
/// squared norm (< 0 means unknown) and integrand powers that are not finite and ≥ 0.
/// @tparam Dim the dimension.
/// @param pattern the sampler's expected power spectrum E P(k).
/// @param N the number of points of the sampler's patterns.
/// @param integrand F(k): |f̂(k)|² (integrand_power) or its mean over a family
///        (family_power).
/// @param squared_norm ‖f‖² = ∫f² for the tail, or < 0 when unknown (then no tail).
/// @pre pattern and integrand on the same grid, N ≥ 1, pattern.realizations() ≥ 1,
///      squared_norm neither NaN nor +∞, and every F(k) finite and ≥ 0 (throws
///      freqmc::invalid_argument).
/// @return band = Σ_{0<‖k‖∞≤K} F(k)·m_k/N, band_error = √(2 Σ_{0<‖k‖∞≤K} (F(k)·s_k/N)²)
///         (+∞ from one realization) and tail = max(0, squared_norm − Σ_{‖k‖∞≤K} F(k))/N
///         (0 for squared_norm < 0), m_k = pattern.mean(k) and s_k =
///         pattern.standard_error(k).
template <int Dim>
SpectralPrediction spectral_mse(const ExpectedPower<Dim>& pattern, std::size_t N, const PowerSpectrum<Dim>& integrand,
                                double squared_norm = -1) {
  if (pattern.grid() != integrand.grid())
    detail::fail("spectral_mse: the pattern's grid (K = ", pattern.grid().bound(), ") and the integrand's (K = ",
                 integrand.grid().bound(), ") differ");
  if (N == 0) detail::fail("spectral_mse: N = 0 points");
  if (pattern.realizations() == 0) detail::fail("spectral_mse: the expected power spectrum has no realizations");
  if (std::isnan(squared_norm) || squared_norm == HUGE_VAL)
    detail::fail("spectral_mse: squared_norm = ", squared_norm, " (a finite ∫f², or < 0 for unknown)");
  const auto& grid = pattern.grid();
  CompensatedSum band, variance, inside;
  for (std::size_t a = 0; a < grid.size(); ++a) {
    if (!(integrand[a] >= 0.0 && std::isfinite(integrand[a])))
      detail::fail("spectral_mse: the integrand's power at k = ", detail::text<Dim>(grid.frequency(a)), " is ",
                   integrand[a], ": it must be finite and ≥ 0");
    inside.add(integrand[a]);
    if (max_norm<Dim>(grid.frequency(a)) == 0) continue;
    const RunningMoments& m = pattern.moments(a);
    band.add(integrand[a] * m.mean() / static_cast<double>(N));
    if (pattern.realizations() < 2) continue;  // no standard error from one realization
    const double se = integrand[a] * m.standard_error() / static_cast<double>(N);
    variance.add(se * se);
  }
  SpectralPrediction out;
  out.band = band.value();
  // The frequencies' estimates are correlated (k and −k are equal for real patterns):
  // summing variances of the 2 members of each ± pair as independent would undercount
  // by up to 2, so the sum is doubled.
  out.band_error = pattern.realizations() < 2 ? HUGE_VAL : std::sqrt(2 * variance.value());
  if (squared_norm >= 0) out.tail = std::max(0.0, squared_norm - inside.value()) / static_cast<double>(N);
  return out;
}

}  // namespace freqmc
