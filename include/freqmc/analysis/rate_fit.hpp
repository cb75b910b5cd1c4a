// SPDX-License-Identifier: MIT
// freqmc/analysis/rate_fit.hpp — convergence rates: a power law Var ≈ c·N^−α fitted on
// log–log axes.
//
// Var ∝ N^−α fitted by weighted least squares of log v̂ on log N over the
// asymptotic range. The weights are the delta-method variances of log v̂,
// (SE(v̂)/v̂)², SE from the sample's fourth moment (RunningMoments); α's confidence
// interval is ±z·SE(α̂), z the two-sided normal quantile, SE(α̂) widened by
// √(χ²/dof) when the points scatter more than their errors allow (a curve that is not
// yet a power law shows as a wide interval, not as a false precision).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/statistics.hpp"

namespace freqmc {

/// A power law Var ≈ c·N^−α fitted on log–log axes.
struct RateFit {
  /// The rate α: minus the fitted slope of log v on log N.
  double alpha = 0;            // the rate
  /// The half-width z·SE(α̂) of α's confidence interval (fit_rate).
  double alpha_error = 0;      // half-width of its confidence interval
  /// The natural log of the prefactor c: the fitted line's intercept.
  double log_c = 0;            // log of the prefactor c (natural log)
  /// χ²/dof, dof = points − 2: the scatter about the line relative to the points' errors.
  double chi2_per_dof = 0;     // scatter about the line relative to the points' errors
  /// The confidence level of the interval.
  double confidence = 0.95;
  /// The number of points the fit used.
  std::size_t points = 0;
  /// Whether a rate lies in the confidence interval.
  /// @param a a rate.
  /// @return |a − alpha| ≤ alpha_error.
  bool contains(double a) const noexcept { return std::abs(a - alpha) <= alpha_error; }
};

/// Fits v_i ≈ c·N_i^−α by weighted least squares on (log N_i, log v_i), weights
/// (v_i/se_i)². Every N_i must be finite and > 0, every v_i finite and ≥ 0, every se_i
/// ≥ 0 (+∞ allowed); the fit uses the points with v_i > 0 and finite se_i > 0 (a cell
/// integrated exactly, or with too few realizations for an error, carries no weight),
/// and needs at least 3 of them.
/// @param N the numbers of points N_i.
/// @param v the values v_i (variances).
/// @param se their standard errors se_i.
/// @param confidence the confidence level of α's interval.
/// @pre N, v and se of the same length (throws freqmc::invalid_argument).
/// @pre 0 < confidence < 1 and 1 − confidence ≥ 1e-300 (throws freqmc::invalid_argument).
/// @pre every N_i finite and > 0, every v_i finite and ≥ 0, every se_i ≥ 0 (throws
///      freqmc::invalid_argument, naming i).
/// @pre at least 3 points with v_i > 0 and se_i/v_i finite and > 0, not all of the same N
///      (throws freqmc::invalid_argument).
/// @return the fit over those points, x_i = log N_i, y_i = log v_i, σ_i = se_i/v_i:
///         alpha = −slope and log_c = intercept of the weighted line, chi2_per_dof =
///         Σ_i (r_i/σ_i)²/(points − 2) for the residuals r_i, and alpha_error = z·SE(α̂),
///         z = normal_quantile(1 − confidence), SE(α̂)² = max(1, χ²/dof)/Σ_i (x_i − x̄)²/σ_i²
///         (x̄ the weighted mean).
inline RateFit fit_rate(const std::vector<double>& N, const std::vector<double>& v, const std::vector<double>& se,
                        double confidence = 0.95) {
  if (N.size() != v.size() || N.size() != se.size())
    detail::fail("fit_rate: N, values and errors differ in length (", N.size(), ", ", v.size(), ", ", se.size(), ")");
  const double alpha_level = 1 - confidence;
  if (!(confidence > 0 && confidence < 1 && alpha_level >= 1e-300))
    detail::fail("fit_rate: confidence ", confidence, " must lie in (0, 1), with 1 − confidence ≥ 1e-300");
  std::vector<double> x, y, sigma;
  for (std::size_t i = 0; i < N.size(); ++i) {
    if (!(N[i] > 0 && std::isfinite(N[i]))) detail::fail("fit_rate: N[", i, "] = ", N[i], " must be finite and > 0");
    if (!(v[i] >= 0 && std::isfinite(v[i]))) detail::fail("fit_rate: values[", i, "] = ", v[i], " must be finite and ≥ 0");
    if (!(se[i] >= 0)) detail::fail("fit_rate: errors[", i, "] = ", se[i], " must be ≥ 0");
    const double s = se[i] / v[i];  // SD of log v̂ (delta method)
    if (!(v[i] > 0 && s > 0 && std::isfinite(s))) continue;
    x.push_back(std::log(N[i]));
    y.push_back(std::log(v[i]));
    sigma.push_back(s);
  }
  if (x.size() < 3) detail::fail("fit_rate needs 3 points with positive values and finite errors; it has ", x.size());
  // Weights 1/σ_i² relative to the smallest σ (the fit does not change when they are all
  // scaled), so that none overflows: w_i = (σ_min/σ_i)² ∈ (0, 1].
  const double smallest = *std::min_element(sigma.begin(), sigma.end());
  std::vector<double> w;
  for (const double s : sigma) w.push_back((smallest / s) * (smallest / s));
  double sw = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sw += w[i], sx += w[i] * x[i], sy += w[i] * y[i];
  const double mx = sx / sw, my = sy / sw;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxx += w[i] * (x[i] - mx) * (x[i] - mx), sxy += w[i] * (x[i] - mx) * (y[i] - my);
  if (!(sxx > 0)) detail::fail("fit_rate needs at least two distinct N");
  RateFit fit;
  const double slope = sxy / sxx;
  fit.alpha = -slope;
  fit.log_c = my - slope * mx;
  double chi2 = 0;  // relative to σ_min²: the true χ² is chi2/σ_min²
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (fit.log_c + slope * x[i]);
    chi2 += w[i] * r * r;
  }
  const double dof = static_cast<double>(x.size()) - 2;
  const double spread = chi2 / dof;
  fit.chi2_per_dof = spread / smallest / smallest;
  fit.points = x.size();
  fit.confidence = confidence;
  // SE(α̂)² = max(1, χ²/dof)/Σ_i (x_i − x̄)²/σ_i², which in the relative weights is
  // max(σ_min², spread)/sxx (σ_min² may underflow where spread does not).
  fit.alpha_error = normal_quantile(alpha_level) *
                    (spread > smallest * smallest ? std::sqrt(spread / sxx) : smallest / std::sqrt(sxx));
  return fit;
}

}  // namespace freqmc
