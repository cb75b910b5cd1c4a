// SPDX-License-Identifier: MIT
// freqmc/patterns/randomize.hpp — the random toroidal (Cranley–Patterson) shift,
// x_i → (x_i + u) mod 1 (R. Cranley & T. Patterson, SIAM J. Numer. Anal. 13, 1976).
// It multiplies the spectrum by a phase, Ŝ'(k) = e^{−2πi k·u} Ŝ(k), so |Ŝ| is kept,
// and it makes any pattern stationary: with u uniform, E[Ŝ'(k) conj Ŝ'(k')] = 0 for
// k ≠ k', which is what the stationary variance formula needs (DESIGN §3).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "freqmc/core/concepts.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"

namespace freqmc {
namespace detail {

/// Whether G(N, realization) is a SamplingPattern<G::dimension>.
template <class G, class = void>
struct returns_own_dimension : std::false_type {};
template <class G>
struct returns_own_dimension<G, std::void_t<decltype(G::dimension), decltype(std::declval<const G&>()(std::size_t{}, std::uint64_t{}))>>
    : std::is_same<std::decay_t<decltype(std::declval<const G&>()(std::size_t{}, std::uint64_t{}))>,
                   SamplingPattern<static_cast<int>(G::dimension)>> {};

}  // namespace detail

namespace patterns {

/// `pattern` shifted by `shift` (each component in [0, 1)) on the torus:
/// x_i → (x_i + u) mod 1, so Ŝ'(k) = e^{−2πi k·u} Ŝ(k) (Cranley & Patterson 1976).
/// @param pattern the pattern.
/// @param shift the shift u.
/// @pre 0 ≤ u_j < 1 for every j (throws freqmc::invalid_argument).
/// @return the shifted points, with the pattern's weights (uniform if its are).
template <int Dim>
SamplingPattern<Dim> cranley_patterson(const SamplingPattern<Dim>& pattern, const Point<Dim>& shift) {
  for (int j = 0; j < Dim; ++j)
    if (!(shift[j] >= 0.0 && shift[j] < 1.0))
      detail::fail("Cranley–Patterson shift component ", j, " is ", shift[j], ": it must lie in [0, 1)");
  PointMatrix<Dim> points = pattern.points();
  for (int j = 0; j < Dim; ++j)
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const double x = points(j, i) + shift[j];  // < 2, and x − 1 is exact
      points(j, i) = x >= 1.0 ? x - 1.0 : x;
    }
  if (pattern.uniform_weights()) return SamplingPattern<Dim>(std::move(points));
  return SamplingPattern<Dim>(std::move(points), pattern.weights());
}

/// A generator shifted by a fresh uniform u per realization: u_j is value 0 of the
/// stream (seed, realization, j) of the shift domain, independent of every pattern
/// stream whatever the seeds.
template <class Generator>
struct CranleyPatterson {
  /// The dimension, the generator's.
  static constexpr int dimension = Generator::dimension;
  static_assert(is_pattern_generator_v<Generator>, "freqmc: CranleyPatterson wraps a pattern generator");
  static_assert(detail::returns_own_dimension<Generator>::value,
                "freqmc: CranleyPatterson's generator must return a SamplingPattern of its own dimension");

  /// The generator shifted.
  Generator base{};
  /// Names the shifts' streams (StreamDomain::shift).
  std::uint64_t seed = 0;

  /// The shift of a realization.
  /// @param realization the realization r.
  /// @pre realization ≤ RandomStream::max_realization (throws freqmc::invalid_argument).
  /// @return u, u_j = value 0 of stream (seed, r, j, StreamDomain::shift), uniform on [0, 1).
  Point<dimension> shift(std::uint64_t realization) const {
    Point<dimension> u;
    for (int j = 0; j < dimension; ++j) u[j] = RandomStream(seed, realization, static_cast<std::uint32_t>(j), StreamDomain::shift).uniform(0);
    return u;
  }
  /// @param N the number of points.
  /// @param realization the realization r, passed to the generator.
  /// @pre the generator's preconditions, and realization ≤ RandomStream::max_realization
  ///      (throws freqmc::invalid_argument).
  /// @return base(N, r) shifted by shift(r).
  SamplingPattern<dimension> operator()(std::size_t N, std::uint64_t realization = 0) const {
    return cranley_patterson(base(N, realization), shift(realization));
  }
};

}  // namespace patterns
}  // namespace freqmc
