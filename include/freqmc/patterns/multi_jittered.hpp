// SPDX-License-Identifier: MIT
// freqmc/patterns/multi_jittered.hpp — multi-jittered sampling (K. Chiu, P. Shirley,
// C. Wang, "Multi-Jittered Sampling", Graphics Gems IV, 1994) and correlated
// multi-jittered sampling (A. Kensler, "Correlated Multi-Jittered Sampling", Pixar
// Technical Memo 13-01, 2013).
//
// N = m·n points: m columns and n rows of cells (each 1/m × 1/n), every cell cut into
// n × m sub-cells of 1/N × 1/N. Point s = j·m + i (i = s mod m, j = s / m) lies in cell
// (i, j) at
//   x = (i·n + σ_i(j) + u_s)/N,   y = (j·m + τ_j(i) + v_s)/N,
// with σ_i a permutation of the n rows, τ_j one of the m columns, and u_s, v_s uniform
// offsets. σ_i = τ_j = identity is Chiu et al.'s canonical arrangement; their shuffles
// (of the x sub-columns within a column of cells, of the y sub-rows within a row)
// permute it, so whatever the permutations:
//   - each of the N columns [k/N, (k+1)/N) × [0, 1) holds exactly one point (cell
//     column i takes the sub-columns i·n … i·n + n − 1, one per row, by σ_i);
//   - each of the N rows [0, 1) × [k/N, (k+1)/N) holds exactly one point;
//   - each of the m × n cells holds exactly one point.
// MultiJittered draws every σ_i and τ_j independently (Chiu et al.). Correlated
// multi-jittered uses one σ for all columns and one τ for all rows (Kensler): the
// sub-cells then form a shuffled, sheared grid, which lowers the variance further.
// The permutations are Fisher–Yates shuffles drawn from RandomSequence (Kensler
// instead hashes, to evaluate one sample without the others).
//
// The shape: `columns` = m when given (it must divide N); otherwise m is the largest
// divisor of N with m² ≤ N, so m ≤ n and the cells are as square as N allows (for a
// prime N, m = 1 and the pattern is a Latin hypercube jittered in N rows).
// Coordinates are rounded so that each lies exactly (in real arithmetic, not only
// after rounding) inside its sub-column and sub-row.
// Not progressive: the strata depend on N.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/patterns/detail.hpp"

namespace freqmc {
namespace patterns {

/// The grid of a multi-jittered pattern: N = columns × rows.
struct MultiJitteredShape {
  std::size_t columns = 1;  ///< m: cells along x, each 1/m wide
  std::size_t rows = 1;     ///< n: cells along y, each 1/n high
};

}  // namespace patterns

namespace detail {

/// The largest multi-jittered pattern: 2^32 points (as PMJ and Sobol').
inline constexpr std::size_t kMaxMultiJitteredPoints = std::size_t{1} << 32;

/// The shape for N points and `columns` (0: the largest divisor m of N with m² ≤ N).
inline patterns::MultiJitteredShape multi_jittered_shape(std::size_t N, std::size_t columns, const char* what) {
  if (N == 0) fail(what, " needs N > 0");
  if (N > kMaxMultiJitteredPoints) fail(what, " is limited to 2^32 points; N = ", N);
  std::size_t m = columns;
  if (m == 0) {
    m = static_cast<std::size_t>(std::sqrt(static_cast<double>(N)));
    while (m > N / m) --m;  // m ≤ N/m ⟺ m² ≤ N, without overflow
    while (m + 1 <= N / (m + 1)) ++m;
    while (N % m != 0) --m;
  } else if (N % m != 0) {
    fail(what, ": columns m = ", m, " must divide N = ", N, " (N = m·n)");
  }
  return {m, N / m};
}

/// A Fisher–Yates permutation of 0 … size−1 into `out`.
inline void shuffled_identity(std::vector<std::size_t>& out, std::size_t size, RandomSequence& random) {
  out.resize(size);
  std::iota(out.begin(), out.end(), std::size_t{0});
  for (std::size_t i = size; i > 1; --i) std::swap(out[i - 1], out[static_cast<std::size_t>(random.below(i))]);
}

/// Multi-jittered points, correlated (one σ, one τ) or not (one per column and row).
/// Streams (seed, realization, d): d = 0, 1 the offsets u_s, v_s (value s); d = 2 the
/// σ's, d = 3 the τ's (Fisher–Yates, in order σ_0, σ_1, … and τ_0, τ_1, …).
inline SamplingPattern<2> multi_jittered(std::uint64_t seed, std::uint64_t realization, std::size_t N,
                                         std::size_t columns, bool correlated) {
  const char* what = correlated ? "correlated multi-jittered sampling" : "multi-jittered sampling";
  const patterns::MultiJitteredShape shape = multi_jittered_shape(N, columns, what);
  const std::size_t m = shape.columns, n = shape.rows;
  // Per point: two coordinates and a weight, and at most two permutation entries.
  check_pattern_size(N, 2, 2 * sizeof(std::size_t), what);
  const RandomStream u(seed, realization, 0), v(seed, realization, 1);
  RandomSequence sigma_random(RandomStream(seed, realization, 2)), tau_random(RandomStream(seed, realization, 3));
  // sigma[i·n + j] = σ_i(j), tau[j·m + i] = τ_j(i); the correlated pattern keeps one of each.
  std::vector<std::size_t> sigma, tau, one;
  for (std::size_t i = 0; i < (correlated ? 1 : m); ++i) {
    shuffled_identity(one, n, sigma_random);
    sigma.insert(sigma.end(), one.begin(), one.end());
  }
  for (std::size_t j = 0; j < (correlated ? 1 : n); ++j) {
    shuffled_identity(one, m, tau_random);
    tau.insert(tau.end(), one.begin(), one.end());
  }
  PointMatrix<2> points(2, static_cast<Eigen::Index>(N));
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < m; ++i) {
      const std::size_t s = j * m + i;
      const std::size_t sx = sigma[(correlated ? 0 : i * n) + j], sy = tau[(correlated ? 0 : j * m) + i];
      points(0, static_cast<Eigen::Index>(s)) = inside_stratum(i * n + sx, u.uniform(s), N);
      points(1, static_cast<Eigen::Index>(s)) = inside_stratum(j * m + sy, v.uniform(s), N);
    }
  return SamplingPattern<2>(std::move(points));
}

}  // namespace detail

namespace patterns {

/// Multi-jittered sampling (Chiu, Shirley & Wang 1994): N = m·n points, one in each of
/// the m × n cells and one in each of the N columns and N rows of width 1/N, with
/// independent shuffles per column and per row.
struct MultiJittered {
  /// The dimension, 2.
  static constexpr int dimension = 2;
  /// Names the streams of the offsets and the shuffles.
  std::uint64_t seed = 0;
  std::size_t columns = 0;  ///< m, a divisor of N; 0: the largest divisor with m² ≤ N

  // Named construction: each returns a copy with one setting changed, as in
  // MultiJittered{}.with_columns(…).
  /// @param value the new `seed`.
  /// @return this generator with seed = value.
  constexpr MultiJittered with_seed(std::uint64_t value) const noexcept { return detail::with_member(*this, &MultiJittered::seed, value); }
  /// @param value the new `columns`.
  /// @return this generator with columns = value.
  constexpr MultiJittered with_columns(std::size_t value) const noexcept { return detail::with_member(*this, &MultiJittered::columns, value); }

  /// The m × n grid used for N points.
  /// @param N the number of points.
  /// @pre 1 ≤ N ≤ 2^32, and columns divides N when it is not 0 (throws
  ///      freqmc::invalid_argument).
  /// @return m = columns (or the largest divisor of N with m² ≤ N) and n = N/m.
  MultiJitteredShape shape(std::size_t N) const {
    return detail::multi_jittered_shape(N, columns, "multi-jittered sampling");
  }
  /// @param N the number of points.
  /// @param realization the realization r.
  /// @pre as shape(N), and N·3 doubles and 2N indices fit in the address space and in
  ///      this machine's memory (throws freqmc::invalid_argument).
  /// @pre realization ≤ RandomStream::max_realization (throws freqmc::invalid_argument).
  /// @return the N points, weights 1/N.
  SamplingPattern<2> operator()(std::size_t N, std::uint64_t realization = 0) const {
    return detail::multi_jittered(seed, realization, N, columns, false);
  }
};

/// Correlated multi-jittered sampling (Kensler 2013): the same strata as
/// MultiJittered, with one shuffle shared by all columns and one by all rows.
struct CorrelatedMultiJittered {
  /// The dimension, 2.
  static constexpr int dimension = 2;
  /// Names the streams of the offsets and the shuffles.
  std::uint64_t seed = 0;
  std::size_t columns = 0;  ///< m, a divisor of N; 0: the largest divisor with m² ≤ N

  // Named construction: each returns a copy with one setting changed, as in
  // CorrelatedMultiJittered{}.with_columns(…).
  /// @param value the new `seed`.
  /// @return this generator with seed = value.
  constexpr CorrelatedMultiJittered with_seed(std::uint64_t value) const noexcept { return detail::with_member(*this, &CorrelatedMultiJittered::seed, value); }
  /// @param value the new `columns`.
  /// @return this generator with columns = value.
  constexpr CorrelatedMultiJittered with_columns(std::size_t value) const noexcept { return detail::with_member(*this, &CorrelatedMultiJittered::columns, value); }

  /// The m × n grid used for N points.
  /// @param N the number of points.
  /// @pre 1 ≤ N ≤ 2^32, and columns divides N when it is not 0 (throws
  ///      freqmc::invalid_argument).
  /// @return m = columns (or the largest divisor of N with m² ≤ N) and n = N/m.
  MultiJitteredShape shape(std::size_t N) const {
    return detail::multi_jittered_shape(N, columns, "correlated multi-jittered sampling");
  }
  /// @param N the number of points.
  /// @param realization the realization r.
  /// @pre as shape(N), and N·3 doubles and 2N indices fit in the address space and in
  ///      this machine's memory (throws freqmc::invalid_argument).
  /// @pre realization ≤ RandomStream::max_realization (throws freqmc::invalid_argument).
  /// @return the N points, weights 1/N.
  SamplingPattern<2> operator()(std::size_t N, std::uint64_t realization = 0) const {
    return detail::multi_jittered(seed, realization, N, columns, true);
  }
};

}  // namespace patterns
}  // namespace freqmc
