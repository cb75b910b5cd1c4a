// SPDX-License-Identifier: MIT
// freqmc/core/statistics.hpp — running moments that merge exactly across shards.
//
// RunningMoments keeps n, the mean and the central sums M2, M3, M4 by the one-pass
// update of Welford (1962) extended to higher moments (T. B. Terriberry, 2007), and
// merges two accumulators by the pairwise formulas of Chan, Golub & LeVeque (1979)
// and P. Pébay ("Formulas for robust, one-pass parallel computation of covariances
// and arbitrary-order statistical moments", Sandia SAND2008-6212). Never E[X²] − E[X]².
// The variance's confidence interval uses the asymptotic variance of the sample
// variance, (μ4 − σ⁴(n−3)/(n−1))/n, valid for any distribution with four moments.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "freqmc/core/constants.hpp"
#include "freqmc/core/error.hpp"

namespace freqmc {

/// Moments of a stream of finite values. Every update is computed before it is kept:
/// a value that is not finite, or one whose update would overflow a moment (|x − mean|
/// beyond about 1e77 makes M4 overflow) is refused and leaves the accumulator as it was.
class RunningMoments {
 public:
  /// Adds one value (Welford's update, with Terriberry's for M3 and M4).
  /// @param x the value.
  /// @pre x is finite, fewer than 2^64 − 1 values were added, and the update keeps every
  ///      moment finite (throws freqmc::invalid_argument, the accumulator unchanged).
  void add(double x) {
    if (!std::isfinite(x)) detail::fail("RunningMoments: value ", x, " is not finite");
    if (n_ == ~std::uint64_t{0}) detail::fail("RunningMoments: the count would pass 2^64 − 1");
    if (n_ == 0) {  // the update below gives the same, but its x·x may overflow for one value
      commit(1, mean_ + x, 0.0, 0.0, 0.0);
      return;
    }
    const double n1 = static_cast<double>(n_);
    const double n = static_cast<double>(n_ + 1);
    const double delta = x - mean_, delta_n = delta / n, delta_n2 = delta_n * delta_n;
    const double term = delta * delta_n * n1;
    const double mean = mean_ + delta_n;
    const double m4 = m4_ + (term * delta_n2 * (n * n - 3 * n + 3) + 6 * delta_n2 * m2_ - 4 * delta_n * m3_);
    const double m3 = m3_ + (term * delta_n * (n - 2) - 3 * delta_n * m2_);
    const double m2 = m2_ + term;
    if (!(std::isfinite(delta) && std::isfinite(m2) && std::isfinite(m3) && std::isfinite(m4)))
      detail::fail("RunningMoments: adding ", x, " to ", n_, " values of mean ", mean_,
                   " overflows the central moments (|x − mean| is beyond about 1e77)");
    commit(n_ + 1, mean, m2, m3, m4);
  }

  /// This accumulator becomes the one of both samples (Pébay 2008, eqs. 2.1–2.4 for p ≤ 4).
  /// @param o the other sample's accumulator.
  /// @pre the counts sum to at most 2^64 − 1 and the merged moments are finite (throws
  ///      freqmc::invalid_argument, the accumulator unchanged).
  void merge(const RunningMoments& o) {
    if (o.n_ == 0) return;
    if (n_ == 0) {
      *this = o;
      return;
    }
    if (o.n_ > ~std::uint64_t{0} - n_) detail::fail("RunningMoments: merging ", n_, " and ", o.n_, " values passes 2^64 − 1");
    const double na = static_cast<double>(n_), nb = static_cast<double>(o.n_), n = na + nb;
    const double delta = o.mean_ - mean_, d2 = delta * delta, d3 = d2 * delta, d4 = d2 * d2;
    const double m2 = m2_ + o.m2_ + d2 * na * nb / n;
    const double m3 = m3_ + o.m3_ + d3 * na * nb * (na - nb) / (n * n) + 3.0 * delta * (na * o.m2_ - nb * m2_) / n;
    const double m4 = m4_ + o.m4_ + d4 * na * nb * (na * na - na * nb + nb * nb) / (n * n * n) +
                      6.0 * d2 * (na * na * o.m2_ + nb * nb * m2_) / (n * n) + 4.0 * delta * (na * o.m3_ - nb * m3_) / n;
    const double mean = mean_ + delta * nb / n;
    if (!(std::isfinite(delta) && std::isfinite(m2) && std::isfinite(m3) && std::isfinite(m4)))
      detail::fail("RunningMoments: merging samples of means ", mean_, " and ", o.mean_,
                   " overflows the central moments");
    commit(n_ + o.n_, mean, m2, m3, m4);
  }

  /// @return the number of values n.
  std::uint64_t count() const noexcept { return n_; }
  /// @return the sample mean (0 for no values).
  double mean() const noexcept { return mean_; }
  /// The unbiased sample variance (0 for fewer than two values).
  /// @return M2/(n − 1).
  double variance() const noexcept { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : 0.0; }
  /// The standard error of the mean, √(variance/n); +∞ for fewer than two values (one
  /// value says nothing of its spread).
  /// @return √(variance()/n).
  double standard_error() const noexcept {
    return n_ > 1 ? std::sqrt(variance() / static_cast<double>(n_)) : HUGE_VAL;
  }
  /// The third central moment μ3 (biased estimate M3/n).
  /// @return M3/n (0 for no values).
  double third_moment() const noexcept { return n_ > 0 ? m3_ / static_cast<double>(n_) : 0.0; }
  /// The fourth central moment μ4 (biased estimate M4/n).
  /// @return M4/n (0 for no values).
  double fourth_moment() const noexcept { return n_ > 0 ? m4_ / static_cast<double>(n_) : 0.0; }
  /// The standard error of the sample variance, from its asymptotic variance
  /// (μ4 − σ⁴(n−3)/(n−1))/n; +∞ for fewer than four values.
  /// @return √max(0, (μ4 − s⁴(n−3)/(n−1))/n), s² = variance(); +∞ where that is not finite.
  double variance_standard_error() const noexcept {
    if (n_ < 4) return HUGE_VAL;
    const double n = static_cast<double>(n_), s2 = variance();
    const double v = (fourth_moment() - s2 * s2 * (n - 3.0) / (n - 1.0)) / n;
    return std::isfinite(v) ? std::sqrt(std::max(v, 0.0)) : HUGE_VAL;  // σ⁴ may overflow where M4 did not
  }

  /// The raw sums, for serialization: (n, mean, M2, M3, M4).
  struct State {
    /// The count n.
    std::uint64_t n;
    /// @{
    /// The mean and the central sums M2 = Σ(x − mean)², M3 = Σ(x − mean)³, M4 = Σ(x − mean)⁴.
    double mean, m2, m3, m4;
    /// @}
  };
  /// @return the raw sums (n, mean, M2, M3, M4).
  State state() const noexcept { return {n_, mean_, m2_, m3_, m4_}; }
  /// Restores a serialized state; refuses one that no sample has: a moment that is not
  /// finite, M2 or M4 negative, or moments without values (n = 0 needs all zero, n = 1
  /// needs M2 = M3 = M4 = 0).
  /// @param s a state that state() gave.
  /// @pre mean, M2, M3, M4 finite, M2 ≥ 0, M4 ≥ 0; n = 0 with all zero, n = 1 with
  ///      M2 = M3 = M4 = 0 (throws freqmc::invalid_argument).
  /// @return the accumulator of that state.
  static RunningMoments from_state(const State& s) {
    const char* names[] = {"mean", "M2", "M3", "M4"};
    const double values[] = {s.mean, s.m2, s.m3, s.m4};
    for (int i = 0; i < 4; ++i)
      if (!std::isfinite(values[i])) detail::fail("RunningMoments state: ", names[i], " = ", values[i], " is not finite");
    if (s.m2 < 0) detail::fail("RunningMoments state: M2 = ", s.m2, " must be ≥ 0 (a sum of squares)");
    if (s.m4 < 0) detail::fail("RunningMoments state: M4 = ", s.m4, " must be ≥ 0 (a sum of fourth powers)");
    if (s.n == 0 && (s.mean != 0 || s.m2 != 0 || s.m3 != 0 || s.m4 != 0))
      detail::fail("RunningMoments state: n = 0 with non-zero moments (mean ", s.mean, ", M2 ", s.m2, ", M3 ", s.m3,
                   ", M4 ", s.m4, ")");
    if (s.n == 1 && (s.m2 != 0 || s.m3 != 0 || s.m4 != 0))
      detail::fail("RunningMoments state: n = 1 with non-zero central sums (M2 ", s.m2, ", M3 ", s.m3, ", M4 ", s.m4, ")");
    RunningMoments r;
    r.commit(s.n, s.mean, s.m2, s.m3, s.m4);
    return r;
  }

 private:
  void commit(std::uint64_t n, double mean, double m2, double m3, double m4) noexcept {
    n_ = n;
    mean_ = mean;
    m2_ = m2;
    m3_ = m3;
    m4_ = m4;
  }

  std::uint64_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, m3_ = 0.0, m4_ = 0.0;
};

/// A two-sided normal quantile z with P(|Z| > z) = alpha, for alpha in [1e-300, 1):
/// the root of g(z) = log erfc(z/√2) − log alpha by Newton's method (erfc is in
/// `<cmath>`; g is nearly linear in z², so a dozen steps reach u where Newton on erfc
/// itself would crawl at small alpha). Relative error of P(|Z| > z): ~10^-14 at 1e-300.
/// @param alpha the two-sided significance level.
/// @pre 1e-300 ≤ alpha < 1 (throws freqmc::invalid_argument).
/// @return z with erfc(z/√2) = alpha.
inline double normal_quantile(double alpha) {
  if (!(alpha >= 1e-300 && alpha < 1.0))
    detail::fail("significance level alpha = ", alpha, " must lie in [1e-300, 1)");
  const double log_alpha = std::log(alpha), root_half = std::sqrt(0.5);
  double z = std::sqrt(-2.0 * std::log(alpha / 2.0));  // above the root
  for (int i = 0; i < 100; ++i) {
    const double tail = std::erfc(z * root_half);
    const double g = std::log(tail) - log_alpha;
    const double dg = -std::sqrt(2.0 / detail::pi) * std::exp(-0.5 * z * z) / tail;
    const double step = g / dg;
    z -= step;  // g is concave and decreasing: from above the root, steps stay above it
    if (std::abs(step) <= 1e-15 * z) break;
  }
  return z;
}

}  // namespace freqmc
