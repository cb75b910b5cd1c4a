// SPDX-License-Identifier: MIT
// freqmc/patterns/poisson.hpp — independent uniform points ("Poisson" sampling,
// plain Monte Carlo): E|Ŝ(k)|² = 1/N for every k ≠ 0, a flat expected power
// spectrum, hence Var[I_N] = σ²/N (Durand 2011 §2.4).
#pragma once

#include <cstddef>
#include <cstdint>

#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/patterns/detail.hpp"

namespace freqmc {
namespace patterns {

/// Coordinate j of point i is value i of the stream (seed, realization, j): a
/// pattern's first M points do not depend on N (the sequence is progressive).
template <int Dim>
struct Poisson {
  static constexpr int dimension = Dim;
  std::uint64_t seed = 0;

  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t realization = 0) const {
    detail::check_stream_count(N, "Poisson sampling");
    detail::check_pattern_size(N, Dim, 0, "Poisson sampling");
    PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(N));
    for (int j = 0; j < Dim; ++j) {
      const RandomStream stream(seed, realization, static_cast<std::uint32_t>(j));
      for (std::size_t i = 0; i < N; ++i) points(j, static_cast<Eigen::Index>(i)) = stream.uniform(i);
    }
    return SamplingPattern<Dim>(std::move(points));
  }
};

}  // namespace patterns
}  // namespace freqmc
