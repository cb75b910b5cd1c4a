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

#include "freqmc/core/error.hpp"

namespace freqmc {

class RunningMoments {
 public:
  void add(double x) noexcept {
    const double n1 = static_cast<double>(n_);
    ++n_;
    const double n = static_cast<double>(n_);
    const double delta = x - mean_, delta_n = delta / n, delta_n2 = delta_n * delta_n;
    const double term = delta * delta_n * n1;
    mean_ += delta_n;
    m4_ += term * delta_n2 * (n * n - 3 * n + 3) + 6 * delta_n2 * m2_ - 4 * delta_n * m3_;
    m3_ += term * delta_n * (n - 2) - 3 * delta_n * m2_;
    m2_ += term;
  }

  /// This accumulator becomes the one of both samples (Pébay 2008, eqs. 2.1–2.4 for p ≤ 4).
  void merge(const RunningMoments& o) noexcept {
    if (o.n_ == 0) return;
    if (n_ == 0) {
      *this = o;
      return;
    }
    const double na = static_cast<double>(n_), nb = static_cast<double>(o.n_), n = na + nb;
    const double delta = o.mean_ - mean_, d2 = delta * delta, d3 = d2 * delta, d4 = d2 * d2;
    const double m2 = m2_ + o.m2_ + d2 * na * nb / n;
    const double m3 = m3_ + o.m3_ + d3 * na * nb * (na - nb) / (n * n) + 3.0 * delta * (na * o.m2_ - nb * m2_) / n;
    const double m4 = m4_ + o.m4_ + d4 * na * nb * (na * na - na * nb + nb * nb) / (n * n * n) +
                      6.0 * d2 * (na * na * o.m2_ + nb * nb * m2_) / (n * n) + 4.0 * delta * (na * o.m3_ - nb * m3_) / n;
    mean_ += delta * nb / n;
    m2_ = m2;
    m3_ = m3;
    m4_ = m4;
    n_ += o.n_;
  }

  std::uint64_t count() const noexcept { return n_; }
  double mean() const noexcept { return mean_; }
  /// The unbiased sample variance (0 for fewer than two values).
  double variance() const noexcept { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : 0.0; }
  /// The standard error of the mean, √(variance/n).
  double standard_error() const noexcept { return n_ > 1 ? std::sqrt(variance() / static_cast<double>(n_)) : 0.0; }
  /// The third central moment μ3 (biased estimate M3/n).
  double third_moment() const noexcept { return n_ > 0 ? m3_ / static_cast<double>(n_) : 0.0; }
  /// The fourth central moment μ4 (biased estimate M4/n).
  double fourth_moment() const noexcept { return n_ > 0 ? m4_ / static_cast<double>(n_) : 0.0; }
  /// The standard error of the sample variance, from its asymptotic variance
  /// (μ4 − σ⁴(n−3)/(n−1))/n.
  double variance_standard_error() const noexcept {
    if (n_ < 4) return HUGE_VAL;
    const double n = static_cast<double>(n_), s2 = variance();
    const double v = (fourth_moment() - s2 * s2 * (n - 3.0) / (n - 1.0)) / n;
    return std::sqrt(std::max(v, 0.0));
  }

  /// The raw sums, for serialization: (n, mean, M2, M3, M4).
  struct State {
    std::uint64_t n;
    double mean, m2, m3, m4;
  };
  State state() const noexcept { return {n_, mean_, m2_, m3_, m4_}; }
  static RunningMoments from_state(const State& s) noexcept {
    RunningMoments r;
    r.n_ = s.n;
    r.mean_ = s.mean;
    r.m2_ = s.m2;
    r.m3_ = s.m3;
    r.m4_ = s.m4;
    return r;
  }

 private:
  std::uint64_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, m3_ = 0.0, m4_ = 0.0;
};

/// A two-sided normal quantile z with P(|Z| > z) = alpha, for alpha in [1e-300, 1):
/// the root of g(z) = log erfc(z/√2) − log alpha by Newton's method (erfc is in
/// <cmath>; g is nearly linear in z², so a dozen steps reach u where Newton on erfc
/// itself would crawl at small alpha). Relative error of P(|Z| > z): ~10^-14 at 1e-300.
inline double normal_quantile(double alpha) {
  if (!(alpha >= 1e-300 && alpha < 1.0))
    detail::fail("significance level alpha = ", alpha, " must lie in [1e-300, 1)");
  const double log_alpha = std::log(alpha), root_half = std::sqrt(0.5);
  double z = std::sqrt(-2.0 * std::log(alpha / 2.0));  // above the root
  for (int i = 0; i < 100; ++i) {
    const double tail = std::erfc(z * root_half);
    const double g = std::log(tail) - log_alpha;
    const double dg = -std::sqrt(2.0 / 3.14159265358979323846) * std::exp(-0.5 * z * z) / tail;
    const double step = g / dg;
    z -= step;  // g is concave and decreasing: from above the root, steps stay above it
    if (std::abs(step) <= 1e-15 * z) break;
  }
  return z;
}

}  // namespace freqmc
