// SPDX-License-Identifier: MIT
// freqmc/patterns/regular.hpp — the regular grid: n points per axis at (i + offset)/n,
// weights 1/N. Offset 0 is the trapezoid rule on the torus, offset 1/2 the midpoint
// rule. Its spectrum is a Dirac comb: Ŝ(k) = e^{−2πi offset·Σk_j/n} when n divides
// every k_j, else 0; so it integrates exactly every integrand whose frequencies
// lie below n on each axis (the revised sampling theorem, Durand 2011 §2.3).
#pragma once

#include <cstddef>
#include <cstdint>

#include "freqmc/core/pattern.hpp"
#include "freqmc/patterns/detail.hpp"

namespace freqmc {
/// Pattern generators: (N, realization) → SamplingPattern, deterministic, grids, random,
/// stratified, low-discrepancy, lattice, blue-noise, quadrature and importance patterns.
namespace patterns {

/// n^Dim points on the regular grid, coordinates (i + offset)/n, offset ∈ [0, 1),
/// each rounded into its own cell [i/n, (i+1)/n).
/// Ŝ(k) = e^{−2πi offset·Σ_j k_j/n} when n divides every k_j, else 0 (Durand 2011 §2.3).
/// @param n the points per axis.
/// @param offset the points' offset in their cells, in cells.
/// @pre n ≥ 1 and 0 ≤ offset < 1 (throws freqmc::invalid_argument).
/// @pre n^Dim fits in Eigen::Index, and n^Dim·(Dim + 1) doubles in the address space and
///      in this machine's memory (throws freqmc::invalid_argument).
/// @return the n^Dim points, axis 0 fastest, weights 1/n^Dim.
template <int Dim>
SamplingPattern<Dim> regular_grid(std::size_t n, double offset = 0.0) {
  if (n == 0) detail::fail("a regular grid needs n > 0 points per axis");
  if (!(offset >= 0.0 && offset < 1.0)) detail::fail("regular grid offset ", offset, " must lie in [0, 1)");
  std::size_t count = 1;
  for (int j = 0; j < Dim; ++j) {
    if (count > static_cast<std::size_t>(Eigen::NumTraits<Eigen::Index>::highest()) / n)
      detail::fail("a regular grid of ", n, "^", Dim, " points is too large");
    count *= n;
  }
  detail::check_pattern_size(count, Dim, 0, "a regular grid");
  PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t rest = i;
    for (int j = 0; j < Dim; ++j) {
      // Inside [m/n, (m+1)/n) exactly, whatever the rounding of (m + offset)/n.
      points(j, static_cast<Eigen::Index>(i)) = detail::inside_stratum(rest % n, offset, n);
      rest /= n;
    }
  }
  return SamplingPattern<Dim>(std::move(points));
}

/// The former name of regular_grid: n is points per axis, where a generator's N
/// (Regular<Dim>{}(N)) is the total.
/// @param n the points per axis.
/// @param offset the points' offset in their cells, in cells.
/// @return regular_grid<Dim>(n, offset).
template <int Dim>
[[deprecated("freqmc: regular<Dim>(n) is regular_grid<Dim>(n), n points per axis")]] SamplingPattern<Dim> regular(
    std::size_t n, double offset = 0.0) {
  return regular_grid<Dim>(n, offset);
}

/// The regular grid as a generator: (N, realization) → regular_grid<Dim>(N^{1/Dim}, offset).
/// Deterministic: every realization is the same grid (shift it with CranleyPatterson).
template <int Dim>
struct Regular {
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// The points' offset in their cells, in [0, 1): 0 the trapezoid rule, 1/2 the midpoint.
  double offset = 0.0;

  /// @param N the number of points, n^Dim.
  /// @pre N = n^Dim for an integer n ≥ 1 (throws freqmc::invalid_argument).
  /// @pre 0 ≤ offset < 1, and the pattern fits in memory as for regular() (throws
  ///      freqmc::invalid_argument).
  /// @return regular<Dim>(n, offset), whatever the realization.
  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t /*realization*/ = 0) const {
    return regular_grid<Dim>(detail::exact_root(N, Dim, "a regular grid"), offset);
  }
};

}  // namespace patterns
}  // namespace freqmc
