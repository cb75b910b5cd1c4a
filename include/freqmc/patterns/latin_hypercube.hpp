// SPDX-License-Identifier: MIT
// freqmc/patterns/latin_hypercube.hpp — Latin hypercube sampling (McKay, Beckman &
// Conover 1979): on every axis, each of the N strata [m/N, (m+1)/N) holds exactly one
// point; the strata are matched across axes by independent random permutations.
#pragma once

#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/patterns/detail.hpp"

namespace freqmc {
namespace patterns {

/// Axis j: a Fisher–Yates permutation drawn from stream (seed, realization, Dim + j)
/// and in-stratum offsets from stream (seed, realization, j).
template <int Dim>
struct LatinHypercube {
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// Names the streams of the permutations and the offsets.
  std::uint64_t seed = 0;

  /// @param N the number of points (and of strata per axis).
  /// @param realization the realization r.
  /// @pre 1 ≤ N ≤ 2^40 (a stream's values), and N·(Dim + 1) doubles and N indices fit in
  ///      the address space and in this machine's memory (throws freqmc::invalid_argument).
  /// @pre realization ≤ RandomStream::max_realization (throws freqmc::invalid_argument).
  /// @return N points, one in each stratum [m/N, (m+1)/N) of every axis, weights 1/N.
  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t realization = 0) const {
    detail::check_stream_count(N, "Latin hypercube sampling");
    detail::check_pattern_size(N, Dim, sizeof(std::size_t), "Latin hypercube sampling");
    PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(N));
    std::vector<std::size_t> stratum(N);
    for (int j = 0; j < Dim; ++j) {
      std::iota(stratum.begin(), stratum.end(), std::size_t{0});
      RandomSequence shuffle(RandomStream(seed, realization, static_cast<std::uint32_t>(Dim + j)));
      for (std::size_t i = N; i > 1; --i) std::swap(stratum[i - 1], stratum[shuffle.below(i)]);
      const RandomStream jitter(seed, realization, static_cast<std::uint32_t>(j));
      for (std::size_t i = 0; i < N; ++i)
        points(j, static_cast<Eigen::Index>(i)) = detail::inside_stratum(stratum[i], jitter.uniform(i), N);
    }
    return SamplingPattern<Dim>(std::move(points));
  }
};

}  // namespace patterns
}  // namespace freqmc
