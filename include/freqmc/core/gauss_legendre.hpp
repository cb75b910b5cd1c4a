// SPDX-License-Identifier: MIT
// freqmc/core/gauss_legendre.hpp — the n-point Gauss–Legendre rule on [0, 1], exact for
// polynomials of degree 2n − 1: the quadrature pattern (patterns/quadrature.hpp) and the
// fast spectrum's kernel transform (spectrum/kernel.hpp) both take it from here.
//
// Nodes by Newton's method in θ (t = cos θ) from asymptotic initial guesses, O(n) in
// all: P_n(cos θ) is evaluated by the Stieltjes asymptotic series (Szegő, Orthogonal
// Polynomials, (8.21.14); N. Hale & A. Townsend, SIAM J. Sci. Comput. 35(2), 2013, eq.
// (3.2)) in long double for interior nodes, and by the three-term recurrence in
// double-double for the kBoundaryNodes nodes nearest each end (where the series does
// not converge). Weights 1/((1 − t²) P_n'(t)²) on [0, 1]. Nodes within a few ulps,
// weights within 1e-14 relative, for n up to 10^6, the largest n accepted
// (kMaxGaussLegendreNodes: the rule costs O(n) time and memory).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "freqmc/core/constants.hpp"
#include "freqmc/core/double_double.hpp"
#include "freqmc/core/error.hpp"

namespace freqmc {
namespace detail {

inline constexpr std::size_t kBoundaryNodes = 10;
/// The largest Gauss–Legendre rule: the accuracy stated above is that of n ≤ 10^6.
inline constexpr std::size_t kMaxGaussLegendreNodes = 1000000;

/// P_n(t) and P_{n−1}(t) at t = 1 − 2u, by the three-term recurrence in double-double.
/// In long double the recurrence's rounding grows like n^{3/2}·2^-64 near t = ±1
/// (10^-12 relative in the node at n = 10^5); t·P_j = P_j − 2u·P_j keeps u's relative
/// precision, which t = 1 − 2u itself would lose.
inline void legendre_near_end(std::size_t n, long double u, long double& pn, long double& pn1) noexcept {
  const DoubleDouble two_u = dd_from(2.0L * u);
  DoubleDouble previous{1.0, 0.0}, current = dd_sum({1.0, 0.0}, {-two_u.hi, -two_u.lo});
  for (std::size_t j = 1; j < n; ++j) {
    const DoubleDouble shrink = dd_product(two_u, current);
    const DoubleDouble t_current = dd_sum(current, {-shrink.hi, -shrink.lo});
    const DoubleDouble a = dd_product(t_current, 2.0 * static_cast<double>(j) + 1.0);
    const DoubleDouble b = dd_product(previous, -static_cast<double>(j));
    previous = current;
    current = dd_quotient(dd_sum(a, b), static_cast<double>(j) + 1.0);
  }
  pn = dd_to_long(current);
  pn1 = n == 1 ? 1.0L : dd_to_long(previous);
}

/// (P_n(cos θ)/C_n, d/dθ of it) by the Stieltjes series, C_n = (4/π) Π_{j≤n} j/(j+½).
/// Valid in the interior, n sin θ ≫ 1.
inline void legendre_by_asymptotics(std::size_t n, long double theta, long double& p, long double& dp) {
  const long double s = std::sin(theta), c = std::cos(theta);
  const long double nn = static_cast<long double>(n);
  // α_m = (n + m + ½)θ − (m + ½)π/2, stepped by θ − π/2: cos α_{m+1} = cos α_m sin θ + sin α_m cos θ.
  long double alpha0 = (nn + 0.5L) * theta - kPi / 4.0L;
  long double ca = std::cos(alpha0), sa = std::sin(alpha0);
  long double h = 1.0L, scale = 1.0L / std::sqrt(2.0L * s);  // h_m / (2 sin θ)^{m+½}
  p = 0.0L;
  dp = 0.0L;
  long double previous = HUGE_VALL;
  for (int m = 0; m < 60; ++m) {
    const long double term = h * scale;
    if (term >= previous) break;  // the series is asymptotic: stop at its smallest term
    previous = term;
    p += term * ca;
    dp += -term * ((nn + m + 0.5L) * sa + (m + 0.5L) * ca * c / s);
    if (term < 1e-21L * std::abs(dp) / (nn + m + 0.5L)) break;
    const long double mm = m + 1.0L;
    h *= (mm - 0.5L) * (mm - 0.5L) / (mm * (nn + mm + 0.5L));
    scale /= 2.0L * s;
    const long double nc = ca * s + sa * c, ns = sa * s - ca * c;
    ca = nc;
    sa = ns;
  }
}

/// θ of the k-th node from t = 1 (k = 1 … n), initial guess: from the zeros of J_0
/// (McMahon's expansion) near the end, from Tricomi's formula inside.
inline long double legendre_initial_theta(std::size_t n, std::size_t k) {
  const long double nn = static_cast<long double>(n);
  if (k <= kBoundaryNodes) {
    const long double beta = (k - 0.25L) * kPi;
    const long double j0 = beta + 1.0L / (8.0L * beta) - 31.0L / (384.0L * beta * beta * beta);
    return j0 / std::sqrt((nn + 0.5L) * (nn + 0.5L) + (1.0L - 4.0L / (kPi * kPi)) / 12.0L);
  }
  const long double phi = (4.0L * k - 1.0L) * kPi / (4.0L * nn + 2.0L);
  const long double t = (1.0L - 1.0L / (8.0L * nn * nn) + 1.0L / (8.0L * nn * nn * nn)) * std::cos(phi);
  return std::acos(t);
}

/// The nodes (increasing, inside [0, 1)) and weights of a rule.
struct GaussLegendreRule {
  std::vector<double> nodes, weights;
};

/// The n-point Gauss–Legendre rule on [0, 1], 1 ≤ n ≤ kMaxGaussLegendreNodes.
inline GaussLegendreRule gauss_legendre_rule(std::size_t n) {
  if (n == 0) fail("Gauss–Legendre needs n ≥ 1 nodes; n = 0");
  if (n > kMaxGaussLegendreNodes)
    fail("Gauss–Legendre with n = ", n, " nodes: at most ", kMaxGaussLegendreNodes,
                 " are computed (to the accuracy stated)");
  GaussLegendreRule rule{std::vector<double>(n), std::vector<double>(n)};
  long double cn = 4.0L / kPi;  // C_n, for the asymptotic branch
  for (std::size_t j = 1; j <= n; ++j) cn *= static_cast<long double>(j) / (j + 0.5L);

  const std::size_t half = (n + 1) / 2;
  for (std::size_t k = 1; k <= half; ++k) {
    const std::size_t lo = k - 1, hi = n - k;
    const long double theta0 = 2 * k - 1 == n ? kPi / 2.0L : legendre_initial_theta(n, k);
    long double lower = 0.0L, weight = 0.0L;
    if (k <= kBoundaryNodes || n <= 2 * kBoundaryNodes) {
      // Newton in the node itself, x = u = (1 − t)/2 ∈ (0, 1/2]: dP_n/du = −2 P_n'(t),
      // (1 − t²) P_n'(t) = n (P_{n−1} − t P_n), 1 − t² = 4u(1 − u).
      const long double h = std::sin(theta0 / 2.0L);
      long double u = h * h, pn = 0, pn1 = 0, derivative = 0;
      for (int iteration = 0; iteration < 20; ++iteration) {
        legendre_near_end(n, u, pn, pn1);
        derivative = static_cast<long double>(n) * (pn1 - (1.0L - 2.0L * u) * pn) / (4.0L * u * (1.0L - u));
        const long double step = pn / (-2.0L * derivative);
        u -= step;
        if (std::abs(step) <= 1e-19L * u) break;
      }
      legendre_near_end(n, u, pn, pn1);
      derivative = static_cast<long double>(n) * (pn1 - (1.0L - 2.0L * u) * pn) / (4.0L * u * (1.0L - u));
      lower = u;
      weight = 1.0L / (4.0L * u * (1.0L - u) * derivative * derivative);  // 2/((1−t²)P'²), halved
    } else {
      // Newton in θ (t = cos θ) on the asymptotic series; weight 1/(dP_n/dθ)² on [0, 1].
      long double theta = theta0, p = 0, dp = 0;
      for (int iteration = 0; iteration < 20; ++iteration) {
        legendre_by_asymptotics(n, theta, p, dp);
        const long double step = p / dp;
        theta -= step;
        if (std::abs(step) <= 1e-19L * theta) break;
      }
      legendre_by_asymptotics(n, theta, p, dp);
      dp *= cn;
      const long double h = std::sin(theta / 2.0L);
      lower = h * h;  // (1 − cos θ)/2 with full relative accuracy
      weight = 1.0L / (dp * dp);
    }
    rule.nodes[lo] = static_cast<double>(lower);
    rule.nodes[hi] = std::min(static_cast<double>(1.0L - lower), 1.0 - 0x1.0p-53);  // inside [0, 1)
    rule.weights[lo] = static_cast<double>(weight);
    rule.weights[hi] = static_cast<double>(weight);
  }
  return rule;
}

}  // namespace detail
}  // namespace freqmc
