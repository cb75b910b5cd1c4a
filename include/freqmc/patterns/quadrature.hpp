// SPDX-License-Identifier: MIT
// freqmc/patterns/quadrature.hpp — classical quadrature rules as weighted Diracs.
//
// simpson(n): composite Simpson with n (even) intervals on [0, 1]. On the torus
// the end points 0 and 1 coincide and their weights h/3 add up, so the pattern is
// the n grid points j/n with weights 2h/3 (j even) and 4h/3 (j odd), h = 1/n:
//   Ŝ(k) = (2/3)[n | k] + (1/3) e^{−2πik/n} [n/2 | k],
// a regular comb plus a shifted comb of half the rate: Simpson aliases already at
// frequency n/2 where the trapezoid rule is exact up to n (Durand 2011 §2.5;
// Cruz-Uribe & Neugebauer 2002).
//
// gauss_legendre(n): the n-point Gauss–Legendre rule mapped to [0, 1], exact for
// polynomials of degree 2n − 1 (computed in core/gauss_legendre.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "freqmc/core/pattern.hpp"
#include "freqmc/core/gauss_legendre.hpp"
#include "freqmc/patterns/detail.hpp"

namespace freqmc {
namespace patterns {

/// Composite Simpson's rule with n intervals (n even, ≥ 2), wrapped onto the torus:
/// Ŝ(k) = (2/3)[n | k] + (1/3) e^{−2πik/n} [n/2 | k] (Durand 2011 §2.5).
/// @param n the number of intervals, and of points j/n.
/// @pre n ≥ 2 even, and 2n doubles fit in the address space and in this machine's
///      memory (throws freqmc::invalid_argument).
/// @return the points j/n with weights 2h/3 (j even) and 4h/3 (j odd), h = 1/n.
inline SamplingPattern<1> simpson(std::size_t n) {
  if (n < 2 || n % 2 != 0) detail::fail("composite Simpson needs an even number of intervals n ≥ 2; n = ", n);
  detail::check_pattern_size(n, 1, 0, "composite Simpson");
  PointMatrix<1> points(1, static_cast<Eigen::Index>(n));
  Eigen::VectorXd weights(static_cast<Eigen::Index>(n));
  const double h = 1.0 / static_cast<double>(n);
  for (std::size_t j = 0; j < n; ++j) {
    points(0, static_cast<Eigen::Index>(j)) = static_cast<double>(j) / static_cast<double>(n);
    weights[static_cast<Eigen::Index>(j)] = (j % 2 == 0 ? 2.0 : 4.0) * h / 3.0;
  }
  return SamplingPattern<1>(std::move(points), std::move(weights));
}


/// The n-point Gauss–Legendre rule on [0, 1] (nodes increasing; core/gauss_legendre.hpp).
/// @param n the number of nodes.
/// @pre 1 ≤ n ≤ 10^6 (throws freqmc::invalid_argument).
/// @return the nodes, with the rule's weights.
inline SamplingPattern<1> gauss_legendre(std::size_t n) {
  const detail::GaussLegendreRule rule = detail::gauss_legendre_rule(n);
  PointMatrix<1> points(1, static_cast<Eigen::Index>(n));
  Eigen::VectorXd weights(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    points(0, static_cast<Eigen::Index>(i)) = rule.nodes[i];
    weights[static_cast<Eigen::Index>(i)] = rule.weights[i];
  }
  return SamplingPattern<1>(std::move(points), std::move(weights));
}

/// Composite Simpson as a generator: (N, realization) → simpson(N); deterministic.
struct Simpson {
  /// The dimension, 1.
  static constexpr int dimension = 1;
  /// @param N the number of intervals, even.
  /// @pre as simpson(N) (throws freqmc::invalid_argument).
  /// @return simpson(N), whatever the realization.
  SamplingPattern<1> operator()(std::size_t N, std::uint64_t /*realization*/ = 0) const { return simpson(N); }
};

/// Gauss–Legendre as a generator: (N, realization) → gauss_legendre(N); deterministic.
struct GaussLegendre {
  /// The dimension, 1.
  static constexpr int dimension = 1;
  /// @param N the number of nodes.
  /// @pre 1 ≤ N ≤ 10^6 (throws freqmc::invalid_argument).
  /// @return gauss_legendre(N), whatever the realization.
  SamplingPattern<1> operator()(std::size_t N, std::uint64_t /*realization*/ = 0) const {
    return gauss_legendre(N);
  }
};

}  // namespace patterns
}  // namespace freqmc
