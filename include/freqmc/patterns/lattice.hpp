// SPDX-License-Identifier: MIT
// freqmc/patterns/lattice.hpp — rank-1 lattice rules and an extensible lattice sequence
// (I. H. Sloan and S. Joe, "Lattice Methods for Multiple Integration", Oxford, 1994).
//
// A rank-1 lattice of N points with generating vector g ∈ Z^Dim is
//   x_i = frac(i·g/N + Δ),  i = 0 … N − 1,
// with an optional toroidal (Cranley–Patterson) shift Δ. Unshifted it is a group
// under addition mod 1 (x_i + x_j ≡ x_{(i+j) mod N}), and its spectrum is the
// indicator of its dual lattice L^⊥ = {k ∈ Z^Dim : k·g ≡ 0 mod N}:
//   Ŝ(k) = (1/N) Σ_i e^{−2πi k·g i/N} = 1 if k·g ≡ 0 (mod N), else 0,
// and |Ŝ| is unchanged by the shift (which multiplies Ŝ(k) by e^{−2πi k·Δ}). So a
// lattice integrates exactly every trigonometric polynomial whose frequencies avoid
// L^⊥ \ {0} (Durand 2011's aliasing at DC, made explicit), and a uniform random shift
// makes the rule unbiased for any integrand.
//
// Generators:
// - FibonacciLattice (2-D): N = F_m, g = (1, F_{m−1}); its Zaremba index
//   ρ = min_{0≠k∈L^⊥} Π_j max(1, |k_j|) is F_{m−2} (S. K. Zaremba, 1966; Sloan & Joe §5).
// - Korobov<Dim>: g = (1, a, a², …, a^{Dim−1}) mod N (N. M. Korobov, 1959). By default a
//   is chosen per N: the a ∈ [1, N/2] coprime with N that minimizes the worst-case
//   error figure P_2 (Sloan & Joe §5.2):
//     P_2(g, N) = −1 + (1/N) Σ_i Π_j (1 + 2π² B_2({i g_j/N})),  B_2(x) = x² − x + 1/6,
//   (a and N − a give the same P_2; ties within a relative 1e-12 keep the smaller a, so
//   that the choice does not depend on the last bits of the arithmetic). The search
//   costs N²·Dim/2 operations: up to N = 65 536 in 2-D; beyond, pass a multiplier.
// - RankOneLattice<Dim>: a caller's generating vector.
// - LatticeSequence<Dim>: the extensible (embedded) lattice sequence of the published
//   generating vector z of lattice_vectors.hpp (Cools, Kuo & Nuyens 2006, 3600
//   dimensions, constructed for 2^10 ≤ N ≤ 2^20): point i is x_i = frac(φ_2(i)·z + Δ),
//   φ_2 the base-2 radical inverse (van der Corput), so it is progressive and its first
//   2^m points are exactly the rank-1 lattice of N = 2^m points with g = z mod 2^m
//   (F. J. Hickernell, H. S. Hong, P. L'Écuyer, C. Lemieux, "Extensible lattice
//   sequences for quasi-Monte Carlo quadrature", SIAM J. Sci. Comput. 22, 2000). It
//   continues past 2^20 points (to 2^64), where the vector has no quality guarantee.
//
// Exact arithmetic: (i·g_j mod N)/N is computed in integers and divided once (N ≤ 2^32,
// so i·g_j < 2^64); the sequence computes frac(φ_2(i)·z_j + Δ) as the 64-bit wrapping
// product rev(i)·z_j + Δ·2^64, exact, and keeps its top 53 bits — never i·g/N in
// floating point. Shifts: the fixed-N generators draw Δ_j exactly as CranleyPatterson
// does (value 0 of stream (seed, r, j) of StreamDomain::shift, x + Δ reduced mod 1), so
// Korobov<Dim>{seed, true} is CranleyPatterson<Korobov<Dim>>{{}, seed} bit for bit; the
// sequence adds a 64-bit fixed-point shift from the seeding function (as the lattice
// sampler does), exactly.
//
// Per-value API (namespace freqmc::detail), constant time, no allocation, thread-safe:
//   double rank1_lattice_value(std::uint64_t index, std::uint64_t g, std::uint64_t N);
//   double rank1_lattice_value(std::uint64_t index, std::uint64_t g, std::uint64_t N, double shift);
//       (index·g mod N)/N, N ≤ 2^32, then + shift ∈ [0, 1) mod 1 as cranley_patterson
//   std::uint64_t korobov_component(std::uint64_t a, std::uint32_t j, std::uint64_t N);  // a^j mod N
//   double lattice_sequence_value(std::uint64_t index, std::uint32_t dimension);          // unshifted
//   double lattice_sequence_value(std::uint64_t index, std::uint32_t dimension, std::uint64_t seed);
//       shifted by a 64-bit hash of (seed, dimension)
//   double lattice_sequence_shifted(std::uint64_t index, std::uint32_t dimension, std::uint64_t shift);
//       shifted by the fixed-point Δ = shift·2^-64; dimension < 3600
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/patterns/detail.hpp"
#include "freqmc/sequences/lattice.hpp"
#include "freqmc/sequences/seeding.hpp"

namespace freqmc {
namespace detail {

/// The Fibonacci numbers around N ≥ 1: the smallest F_m ≥ N (F_1 = F_2 = 1, F_3 = 2, …;
/// m = 2 for N = 1) and the one before it, F_{m−1} — the Fibonacci lattice's second
/// generator when F_m = N.
struct FibonacciBracket {
  std::uint64_t previous, at_least;
};
inline FibonacciBracket fibonacci_bracket(std::uint64_t N) noexcept {
  std::uint64_t a = 1, b = 1;  // F_{m−1}, F_m with m = 2
  while (b < N) {
    const std::uint64_t next = a + b;
    a = b;
    b = next;
  }
  return {a, b};
}

inline void check_lattice_size(std::size_t N, const char* what) {
  check_size(N);
  if (static_cast<std::uint64_t>(N) > kMaxLatticePoints)
    fail(what, " has at most 2^32 points (its residues i·g mod N are exact in 64 bits); N = ", N);
}

/// The points of the rank-1 lattice (N, g), each coordinate shifted by shift[j] if any.
template <int Dim>
SamplingPattern<Dim> rank1_lattice_points(std::size_t N, const std::array<std::uint64_t, std::size_t{Dim}>& g,
                                          const double* shift) {
  check_pattern_size(N, Dim, 0, "a rank-1 lattice");
  PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(N));
  const auto n = static_cast<std::uint64_t>(N);
  for (int j = 0; j < Dim; ++j) {
    // Residues r_i = i·g_j mod N by repeated addition: exact, no division per point.
    const std::uint64_t step = g[static_cast<std::size_t>(j)] % n;
    std::uint64_t r = 0;
    const double size = static_cast<double>(n);
    for (std::size_t i = 0; i < N; ++i) {
      double x = static_cast<double>(r) / size;
      if (shift != nullptr) {
        x += shift[j];
        if (x >= 1.0) x -= 1.0;
      }
      points(j, static_cast<Eigen::Index>(i)) = x;
      r += step;  // < 2N ≤ 2^33
      if (r >= n) r -= n;
    }
  }
  return SamplingPattern<Dim>(std::move(points));
}

/// Δ_j for realization r: value 0 of stream (seed, r, j) of the shift domain, as
/// CranleyPatterson draws it.
template <int Dim>
std::array<double, std::size_t{Dim}> lattice_shift(std::uint64_t seed, std::uint64_t realization) {
  std::array<double, std::size_t{Dim}> shift{};
  for (int j = 0; j < Dim; ++j)
    shift[static_cast<std::size_t>(j)] =
        RandomStream(seed, realization, static_cast<std::uint32_t>(j), StreamDomain::shift).uniform(0);
  return shift;
}

}  // namespace detail

namespace patterns {

/// The multiplier a of the Korobov lattice of N points in `dimension` dimensions that
/// minimizes P_2 over a ∈ [1, N/2] with gcd(a, N) = 1 (see the file comment). N ≥ 2,
/// N²·dimension/2 ≤ 2^32 (a search of at most a few seconds).
/// P_2(g, N) = −1 + (1/N) Σ_i Π_j (1 + 2π² B_2({i g_j/N})), B_2(x) = x² − x + 1/6
/// (Sloan & Joe §5.2).
/// @param N the number of points.
/// @param dimension the lattice's dimension.
/// @pre dimension ≥ 1, 2 ≤ N ≤ 65 536 and N·⌊N/2⌋·dimension ≤ 2^32 (throws
///      freqmc::invalid_argument).
/// @return the a that minimizes P_2 (the smallest a among values within a relative 1e-12).
inline std::uint64_t korobov_multiplier(std::size_t N, int dimension) {
  if (dimension < 1) detail::fail("a Korobov lattice needs a positive dimension; got ", dimension);
  if (N < 2) detail::fail("the Korobov search needs N ≥ 2 points; N = ", N);
  const auto n = static_cast<std::uint64_t>(N);
  if (n > 65536 || n * (n / 2) * static_cast<std::uint64_t>(dimension) > (std::uint64_t{1} << 32))
    detail::fail("the Korobov search for N = ", N, " in ", dimension, " dimensions costs N²·Dim/2 = ",
                 static_cast<double>(n) * static_cast<double>(n / 2) * dimension,
                 " operations, more than 2^32: pass a multiplier");
  // t[r] = 1 + 2π² B_2(r/N), B_2(x) = x² − x + 1/6, with explicit fma: the choice of a
  // (an integer from floating point) is then the same with or without contraction.
  constexpr double kTwoPiSquared = 19.739208802178717;  // 2π²
  std::vector<double> t(N);
  for (std::uint64_t r = 0; r < n; ++r) {
    const double x = static_cast<double>(r) / static_cast<double>(n);
    t[r] = std::fma(kTwoPiSquared, std::fma(x, x, -x) + 1.0 / 6.0, 1.0);
  }
  detail::check_allocation(static_cast<std::size_t>(dimension), 2 * sizeof(std::uint64_t), "the Korobov search's vectors");
  std::vector<std::uint64_t> g(static_cast<std::size_t>(dimension)), r(static_cast<std::size_t>(dimension));
  std::uint64_t best = 1;
  double best_value = HUGE_VAL;
  for (std::uint64_t a = 1; a <= n / 2; ++a) {
    if (std::gcd(a, n) != 1) continue;
    g[0] = 1;
    for (std::size_t j = 1; j < g.size(); ++j) g[j] = g[j - 1] * a % n;
    std::fill(r.begin(), r.end(), 0);
    double sum = 0;  // Σ_i Π_j t[i g_j mod N]; the point i = 0 contributes t[0]^Dim
    for (std::uint64_t i = 0; i < n; ++i) {
      double product = 1;
      for (std::size_t j = 0; j < g.size(); ++j) {
        product *= t[r[j]];
        r[j] += g[j];
        if (r[j] >= n) r[j] -= n;
      }
      sum += product;
    }
    const double value = sum / static_cast<double>(n) - 1.0;
    if (value < best_value * (1.0 - 1e-12)) {
      best_value = value;
      best = a;
    }
  }
  return best;
}

/// The Fibonacci lattice of N = F_m points, g = (1, F_{m−1}), optionally shifted.
/// Not progressive: the points depend on N.
struct FibonacciLattice {
  /// The dimension, 2.
  static constexpr int dimension = 2;
  std::uint64_t seed = 0;     ///< names the shift's streams
  bool random_shift = false;  ///< a uniform Cranley–Patterson shift per realization

  // Named construction: each returns a copy with one setting changed, as in
  // FibonacciLattice{}.with_random_shift(…).
  /// @param value the new `seed`.
  /// @return this generator with seed = value.
  constexpr FibonacciLattice with_seed(std::uint64_t value) const noexcept { return detail::with_member(*this, &FibonacciLattice::seed, value); }
  /// @param value the new `random_shift`.
  /// @return this generator with random_shift = value.
  constexpr FibonacciLattice with_random_shift(bool value) const noexcept { return detail::with_member(*this, &FibonacciLattice::random_shift, value); }

  /// @param N the number of points, a Fibonacci number F_m.
  /// @param realization the realization r: the shift's.
  /// @pre 1 ≤ N ≤ 2^32, N a Fibonacci number (1, 2, 3, 5, 8, …), and 3N doubles fit in
  ///      the address space and in this machine's memory (throws freqmc::invalid_argument).
  /// @pre with random_shift, realization ≤ RandomStream::max_realization (throws
  ///      freqmc::invalid_argument); without, the realization is not used.
  /// @return x_i = frac(i·(1, F_{m−1})/N + Δ), weights 1/N.
  SamplingPattern<2> operator()(std::size_t N, std::uint64_t realization = 0) const {
    detail::check_lattice_size(N, "a Fibonacci lattice");
    const detail::FibonacciBracket f = detail::fibonacci_bracket(N);
    if (f.at_least != N)
      detail::fail("a Fibonacci lattice needs N to be a Fibonacci number (1, 2, 3, 5, 8, 13, …); N = ", N,
                   " is not (the nearest are ", f.previous, " and ", f.at_least, ")");
    const std::array<double, 2> shift = random_shift ? detail::lattice_shift<2>(seed, realization) : std::array<double, 2>{};
    return detail::rank1_lattice_points<2>(N, {1, f.previous}, random_shift ? shift.data() : nullptr);
  }
};

/// The Korobov lattice g = (1, a, a², …) mod N, N ≤ 2^32, optionally shifted. With
/// multiplier 0, a = korobov_multiplier(N, Dim) is searched at every call (cache it
/// for repeated use). Not progressive.
template <int Dim>
struct Korobov {
  static_assert(Dim >= 1, "freqmc: a Korobov lattice needs a positive dimension");
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// Names the shift's streams.
  std::uint64_t seed = 0;
  /// A uniform Cranley–Patterson shift per realization.
  bool random_shift = false;
  std::uint64_t multiplier = 0;  ///< a, coprime with N; 0: the P_2-optimal one

  // Named construction: each returns a copy with one setting changed, as in
  // Korobov{}.with_multiplier(…).
  /// @param value the new `seed`.
  /// @return this generator with seed = value.
  constexpr Korobov with_seed(std::uint64_t value) const noexcept { return detail::with_member(*this, &Korobov::seed, value); }
  /// @param value the new `random_shift`.
  /// @return this generator with random_shift = value.
  constexpr Korobov with_random_shift(bool value) const noexcept { return detail::with_member(*this, &Korobov::random_shift, value); }
  /// @param value the new `multiplier`.
  /// @return this generator with multiplier = value.
  constexpr Korobov with_multiplier(std::uint64_t value) const noexcept { return detail::with_member(*this, &Korobov::multiplier, value); }

  /// @param N the number of points.
  /// @param realization the realization r: the shift's.
  /// @pre 1 ≤ N ≤ 2^32, and N·(Dim + 1) doubles fit in the address space and in this machine's memory
  ///      (throws freqmc::invalid_argument).
  /// @pre multiplier coprime with N; or multiplier = 0 and N within korobov_multiplier()'s
  ///      search (N = 1, or N ≤ 65 536 and N·⌊N/2⌋·Dim ≤ 2^32) (throws freqmc::invalid_argument).
  /// @pre with random_shift, realization ≤ RandomStream::max_realization (throws
  ///      freqmc::invalid_argument); without, the realization is not used.
  /// @return x_i = frac(i·g/N + Δ), g = (1, a, a², …) mod N, weights 1/N.
  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t realization = 0) const {
    detail::check_lattice_size(N, "a Korobov lattice");
    const auto n = static_cast<std::uint64_t>(N);
    std::uint64_t a = multiplier;
    if (a == 0) {
      a = n == 1 ? 1 : korobov_multiplier(N, Dim);
    } else if (std::gcd(a, n) != 1) {
      detail::fail("a Korobov multiplier must be coprime with N; a = ", a, " and N = ", N, " share the factor ",
                   std::gcd(a, n));
    }
    std::array<std::uint64_t, std::size_t{Dim}> g{};
    for (int j = 0; j < Dim; ++j) g[static_cast<std::size_t>(j)] = detail::korobov_component(a, static_cast<std::uint32_t>(j), n);
    std::array<double, std::size_t{Dim}> shift{};
    if (random_shift) shift = detail::lattice_shift<Dim>(seed, realization);
    return detail::rank1_lattice_points<Dim>(N, g, random_shift ? shift.data() : nullptr);
  }
};

/// The rank-1 lattice of a caller's generating vector (reduced mod N), N ≤ 2^32,
/// optionally shifted. Not progressive.
template <int Dim>
struct RankOneLattice {
  static_assert(Dim >= 1, "freqmc: a rank-1 lattice needs a positive dimension");
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// Names the shift's streams.
  std::uint64_t seed = 0;
  /// A uniform Cranley–Patterson shift per realization.
  bool random_shift = false;

  // Named construction: each returns a copy with one setting changed, as in
  // RankOneLattice{}.with_random_shift(…).
  /// @param value the new `seed`.
  /// @return this generator with seed = value.
  constexpr RankOneLattice with_seed(std::uint64_t value) const noexcept { return detail::with_member(*this, &RankOneLattice::seed, value); }
  /// @param value the new `random_shift`.
  /// @return this generator with random_shift = value.
  constexpr RankOneLattice with_random_shift(bool value) const noexcept { return detail::with_member(*this, &RankOneLattice::random_shift, value); }
  /// g, reduced mod N.
  std::array<std::uint64_t, std::size_t{Dim}> generating_vector{};

  /// @param N the number of points.
  /// @param realization the realization r: the shift's.
  /// @pre 1 ≤ N ≤ 2^32, and N·(Dim + 1) doubles fit in the address space and in this machine's memory
  ///      (throws freqmc::invalid_argument).
  /// @pre with random_shift, realization ≤ RandomStream::max_realization (throws
  ///      freqmc::invalid_argument); without, the realization is not used.
  /// @return x_i = frac(i·g/N + Δ), weights 1/N.
  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t realization = 0) const {
    detail::check_lattice_size(N, "a rank-1 lattice");
    std::array<double, std::size_t{Dim}> shift{};
    if (random_shift) shift = detail::lattice_shift<Dim>(seed, realization);
    return detail::rank1_lattice_points<Dim>(N, generating_vector, random_shift ? shift.data() : nullptr);
  }
};

/// Dimensions [first_dimension, first_dimension + Dim) of the extensible lattice
/// sequence (Cools–Kuo–Nuyens vector, 3600 dimensions), points 0 … N − 1: progressive,
/// and a rank-1 lattice whenever N is a power of two (the vector is good for
/// 2^10 ≤ N ≤ 2^20). With random_shift, realization r is keyed by the seeding function
/// (sequences/seeding.hpp) as pixel key r of LatticeSampler(seed): dimension d is
/// shifted by the 64-bit hash of (pixel_seed(seed, r), d), so the pattern is samples
/// 0 … N − 1 of pixel key r of LatticeSampler(seed, Decorrelation::scramble), bit for bit.
template <int Dim>
struct LatticeSequence {
  static_assert(Dim >= 1, "freqmc: a lattice sequence needs a positive dimension");
  static_assert(Dim <= static_cast<int>(detail::kLatticeSequenceDimensions),
                "freqmc: the lattice sequence's generating vector has 3600 dimensions");
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// The sampler seed of the shifts: realization r is pixel key r of LatticeSampler(seed).
  std::uint64_t seed = 0;
  /// A random shift per realization (a 64-bit fixed-point one per dimension).
  bool random_shift = false;
  /// The sequence's dimension of the pattern's axis 0.
  unsigned first_dimension = 0;

  // Named construction: each returns a copy with one setting changed, as in
  // LatticeSequence{}.from_dimension(…).
  /// @param value the new `seed`.
  /// @return this generator with seed = value.
  constexpr LatticeSequence with_seed(std::uint64_t value) const noexcept { return detail::with_member(*this, &LatticeSequence::seed, value); }
  /// @param value the new `random_shift`.
  /// @return this generator with random_shift = value.
  constexpr LatticeSequence with_random_shift(bool value) const noexcept { return detail::with_member(*this, &LatticeSequence::random_shift, value); }
  /// @param value the new `first_dimension`.
  /// @return this generator with first_dimension = value.
  constexpr LatticeSequence from_dimension(unsigned value) const noexcept { return detail::with_member(*this, &LatticeSequence::first_dimension, value); }

  /// @param N the number of points.
  /// @param realization the realization r (any 64-bit value; unused without random_shift).
  /// @pre first_dimension + Dim ≤ 3600 (throws freqmc::invalid_argument).
  /// @pre N ≥ 1, and N·(Dim + 1) doubles fit in the address space and in this machine's memory
  ///      (throws freqmc::invalid_argument).
  /// @return x_i = frac(φ_2(i)·z + Δ), points 0 … N − 1, weights 1/N.
  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t realization = 0) const {
    detail::check_dimension_range(first_dimension, Dim, detail::kLatticeSequenceDimensions, "the lattice sequence");
    detail::check_pattern_size(N, Dim, 0, "a lattice sequence");
    const std::uint64_t base = detail::pixel_seed(seed, realization);
    PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(N));
    for (int j = 0; j < Dim; ++j) {
      const auto d = static_cast<std::uint32_t>(first_dimension + static_cast<unsigned>(j));
      for (std::size_t i = 0; i < N; ++i)
        points(j, static_cast<Eigen::Index>(i)) =
            random_shift ? detail::lattice_sequence_value(i, d, base) : detail::lattice_sequence_value(i, d);
    }
    return SamplingPattern<Dim>(std::move(points));
  }
};

}  // namespace patterns
}  // namespace freqmc
