// SPDX-License-Identifier: MIT
// The bad-input battery of the pattern generators (patterns/): sizes (N = 0, 1, past a
// table, past memory), counts a structure needs (perfect powers, Fibonacci numbers,
// divisors), dimensions past a table, randomizations and seeds at their extremes,
// unbounded parameters (candidates, radii, quadrature orders), densities that are not
// densities, and points exactly on cell boundaries (x = m/n) — the class of bug that
// -ffp-contract=fast exposes. A legal extreme is checked by a structural property
// (points in [0, 1), one point per stratum or elementary interval, determinism, a
// closed form), counted with an exact floor in __float128, independent of the library.
#include <freqmc/core/summation.hpp>
#include <freqmc/patterns/blue_noise.hpp>
#include <freqmc/patterns/halton.hpp>
#include <freqmc/patterns/importance.hpp>
#include <freqmc/patterns/jittered.hpp>
#include <freqmc/patterns/latin_hypercube.hpp>
#include <freqmc/patterns/lattice.hpp>
#include <freqmc/patterns/multi_jittered.hpp>
#include <freqmc/patterns/pmj.hpp>
#include <freqmc/patterns/poisson.hpp>
#include <freqmc/patterns/product.hpp>
#include <freqmc/patterns/quadrature.hpp>
#include <freqmc/patterns/randomize.hpp>
#include <freqmc/patterns/regular.hpp>
#include <freqmc/patterns/sobol.hpp>
#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>

#include "battery/battery.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

using namespace freqmc;

namespace {

__extension__ typedef __float128 quad;
__extension__ typedef unsigned __int128 u128;

constexpr std::uint64_t kU64Max = std::numeric_limits<std::uint64_t>::max();
constexpr std::size_t kSizeMax = std::numeric_limits<std::size_t>::max();
constexpr std::uint64_t kLastRealization = RandomStream::max_realization;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
constexpr double kBelowOne = 1.0 - 0x1.0p-53;

/// ⌊x·n⌋ exactly: x has 53 significant bits and n < 2^60, so the product is exact in
/// __float128's 113.
std::uint64_t exact_floor(double x, std::uint64_t n) {
  return static_cast<std::uint64_t>(static_cast<quad>(x) * static_cast<quad>(n));
}

/// Every coordinate finite and in [0, 1), every weight finite.
template <int Dim>
bool in_unit_cube(const SamplingPattern<Dim>& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p.weight(i))) return false;
    for (int j = 0; j < Dim; ++j)
      if (!(p.coordinate(j, i) >= 0.0 && p.coordinate(j, i) < 1.0)) return false;
  }
  return true;
}

/// Σ w_i = 1 within `tolerance`.
template <int Dim>
bool mass_is_one(const SamplingPattern<Dim>& p, double tolerance) {
  CompensatedSum s;
  for (std::size_t i = 0; i < p.size(); ++i) s.add(p.weight(i));
  return std::abs(s.value() - 1.0) <= tolerance;
}

/// The same points and weights, bit for bit.
template <int Dim>
bool same(const SamplingPattern<Dim>& a, const SamplingPattern<Dim>& b) {
  return a.size() == b.size() && a.points() == b.points() && a.weights() == b.weights();
}

/// One point in each of the n^Dim cells of side 1/n (points counted by exact floors).
template <int Dim>
bool one_per_cell(const SamplingPattern<Dim>& p, std::uint64_t n) {
  std::uint64_t cells = 1;
  for (int j = 0; j < Dim; ++j) cells *= n;
  if (p.size() != cells) return false;
  std::vector<char> seen(cells, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::uint64_t cell = 0;
    for (int j = Dim - 1; j >= 0; --j) {
      const std::uint64_t c = exact_floor(p.coordinate(j, i), n);
      if (c >= n) return false;
      cell = cell * n + c;
    }
    if (seen[cell]) return false;
    seen[cell] = 1;
  }
  return true;
}

/// Axis j of the first N points: one point in each of N strata of width 1/N.
template <int Dim>
bool latin(const SamplingPattern<Dim>& p, int j) {
  std::vector<char> seen(p.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::uint64_t s = exact_floor(p.coordinate(j, i), p.size());
    if (s >= p.size() || seen[s]) return false;
    seen[s] = 1;
  }
  return true;
}

/// Axis j of a rank-1 lattice of N points: the values m/N (correctly rounded), each once.
template <int Dim>
bool lattice_axis(const SamplingPattern<Dim>& p, int j) {
  const std::size_t N = p.size();
  std::vector<char> seen(N, 0);
  for (std::size_t i = 0; i < N; ++i) {
    const double x = p.coordinate(j, i);
    const auto m = static_cast<std::size_t>(std::llround(x * static_cast<double>(N)));
    if (m >= N || x != static_cast<double>(m) / static_cast<double>(N) || seen[m]) return false;
    seen[m] = 1;
  }
  return true;
}

/// Axes (a, b) of points [first, first + 2^m): a (0, m, 2)-net in base 2, one point in
/// every elementary interval 2^-k × 2^-(m−k) (x·2^k is exact: a power of two).
template <int Dim>
bool is_net(const SamplingPattern<Dim>& p, std::size_t first, int m, int a = 0, int b = 1) {
  const std::size_t count = std::size_t{1} << m;
  if (first + count > p.size()) return false;
  for (int k = 0; k <= m; ++k) {
    std::vector<char> seen(count, 0);
    for (std::size_t i = first; i < first + count; ++i) {
      const auto cx = static_cast<std::size_t>(std::ldexp(p.coordinate(a, i), k));
      const auto cy = static_cast<std::size_t>(std::ldexp(p.coordinate(b, i), m - k));
      const std::size_t cell = (cy << k) | cx;
      if (seen[cell]) return false;
      seen[cell] = 1;
    }
  }
  return true;
}

/// The smallest toroidal distance between two points (brute force, long double).
template <int Dim>
long double min_torus_distance(const SamplingPattern<Dim>& p) {
  long double best = HUGE_VALL;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = i + 1; k < p.size(); ++k) {
      long double s = 0;
      for (int j = 0; j < Dim; ++j) {
        long double d = std::fabs(static_cast<long double>(p.coordinate(j, i)) - p.coordinate(j, k));
        d = std::min(d, 1 - d);
        s += d * d;
      }
      best = std::min(best, std::sqrt(s));
    }
  return best;
}

/// A density given by two functions, for densities that are not densities.
template <class Pdf, class Quantile>
struct FunctionDensity {
  Pdf p;
  Quantile q;
  double pdf(double x) const { return p(x); }
  double quantile(double u) const { return q(u); }
};
template <class Pdf, class Quantile>
FunctionDensity<Pdf, Quantile> density(Pdf p, Quantile q) {
  return {p, q};
}
const auto identity = [](double u) { return u; };

/// N points of importance sampling of d (uniform random base points).
template <class Density>
SamplingPattern<1> importance(const Density& d, std::size_t N,
                              patterns::ImportanceWeights form = patterns::ImportanceWeights::unnormalized) {
  return patterns::Importance<Density>{d, form}(N);
}

}  // namespace

TEST_CASE("battery patterns: sizes N = 0, N = 1 and past every limit", "[battery]") {
  battery::Run run("patterns/sizes");
  // N = 0: no pattern has no points.
  run.refuses("Poisson N = 0", [] { patterns::Poisson<2>{}(0); }, {"N = 0"});
  run.refuses("Jittered N = 0", [] { patterns::Jittered<2>{}(0); }, {"N > 0"});
  run.refuses("LatinHypercube N = 0", [] { patterns::LatinHypercube<2>{}(0); }, {"N = 0"});
  run.refuses("Regular N = 0", [] { patterns::Regular<2>{}(0); }, {"N > 0"});
  run.refuses("regular n = 0", [] { patterns::regular_grid<2>(0); }, {"n > 0"});
  run.refuses("Sobol N = 0", [] { patterns::Sobol<2>{}(0); }, {"N = 0"});
  run.refuses("Halton N = 0", [] { patterns::Halton<2>{}(0); }, {"N = 0"});
  run.refuses("FibonacciLattice N = 0", [] { patterns::FibonacciLattice{}(0); }, {"N = 0"});
  run.refuses("Korobov N = 0", [] { patterns::Korobov<2>{}(0); }, {"N = 0"});
  run.refuses("RankOneLattice N = 0", [] { patterns::RankOneLattice<2>{}(0); }, {"N = 0"});
  run.refuses("LatticeSequence N = 0", [] { patterns::LatticeSequence<2>{}(0); }, {"N = 0"});
  run.refuses("MultiJittered N = 0", [] { patterns::MultiJittered{}(0); }, {"N > 0"});
  run.refuses("CorrelatedMultiJittered N = 0", [] { patterns::CorrelatedMultiJittered{}(0); }, {"N > 0"});
  run.refuses("PMJ N = 0", [] { patterns::Pmj<2>{}(0); }, {"N = 0"});
  run.refuses("PMJ02 N = 0", [] { patterns::Pmj02<2>{}(0); }, {"N = 0"});
  run.refuses("PoissonDisk N = 0", [] { patterns::PoissonDisk<2>{}(0); }, {"N = 0"});
  run.refuses("BestCandidate N = 0", [] { patterns::BestCandidate<2>{}(0); }, {"N = 0"});
  run.refuses("Simpson N = 0", [] { patterns::Simpson{}(0); }, {"n = 0"});
  run.refuses("GaussLegendre N = 0", [] { patterns::GaussLegendre{}(0); }, {"n = 0"});
  run.refuses("Importance N = 0", [] { patterns::Importance<patterns::LinearDensity>{patterns::LinearDensity(0.5)}(0); },
              {"N = 0"});
  run.refuses("CranleyPatterson N = 0", [] { patterns::CranleyPatterson<patterns::Sobol<2>>{}(0); }, {"N = 0"});

  // N = 1: one point in [0, 1)^Dim of weight 1; the deterministic sequences start at the origin.
  const auto single = [](const auto& p) { return p.size() == 1 && in_unit_cube(p) && p.weight(0) == 1.0; };
  const auto origin = [&](const auto& p) { return single(p) && p.points().isZero(); };
  run.holds("Poisson N = 1", [&] { return single(patterns::Poisson<3>{}(1)); });
  run.holds("Jittered N = 1", [&] { return single(patterns::Jittered<3>{}(1)); });
  run.holds("LatinHypercube N = 1", [&] { return single(patterns::LatinHypercube<3>{}(1)); });
  run.holds("regular n = 1 sits at the offset", [&] {
    const auto p = patterns::regular_grid<2>(1, 0.25);
    return single(p) && p.coordinate(0, 0) == 0.25 && p.coordinate(1, 0) == 0.25;
  });
  run.holds("Sobol none N = 1 is the origin", [&] {
    return origin(patterns::Sobol<2>{0, patterns::SobolRandomization::none}(1));
  });
  run.holds("Halton none N = 1 is the origin", [&] {
    return origin(patterns::Halton<2>{0, patterns::HaltonRandomization::none}(1));
  });
  run.holds("FibonacciLattice N = 1 is the origin", [&] { return origin(patterns::FibonacciLattice{}(1)); });
  run.holds("Korobov N = 1 is the origin", [&] { return origin(patterns::Korobov<3>{}(1)); });
  run.holds("LatticeSequence N = 1 is the origin", [&] { return origin(patterns::LatticeSequence<4>{}(1)); });
  run.holds("MultiJittered N = 1", [&] { return single(patterns::MultiJittered{}(1)); });
  run.holds("CorrelatedMultiJittered N = 1", [&] { return single(patterns::CorrelatedMultiJittered{}(1)); });
  run.holds("PMJ N = 1", [&] { return single(patterns::Pmj<2>{}(1)); });
  run.holds("PMJ02 N = 1", [&] { return single(patterns::Pmj02<2>{}(1)); });
  run.holds("PoissonDisk N = 1", [&] { return single(patterns::PoissonDisk<2>{}(1)); });
  run.holds("PoissonDisk<3> N = 1", [&] { return single(patterns::PoissonDisk<3>{}(1)); });
  run.holds("BestCandidate N = 1", [&] { return single(patterns::BestCandidate<2>{}(1)); });
  run.holds("BestCandidate N = 2: the second point is the best of one candidate", [&] {
    const auto p = patterns::BestCandidate<2>{3}(2);
    return p.size() == 2 && in_unit_cube(p) && min_torus_distance(p) > 0;
  });
  run.holds("GaussLegendre N = 1 is the midpoint rule", [&] {
    const auto p = patterns::gauss_legendre(1);
    return p.size() == 1 && p.coordinate(0, 0) == 0.5 && p.weight(0) == 1.0;
  });
  run.holds("GaussLegendre N = 2: nodes 1/2 ± 1/(2√3), weights 1/2", [&] {
    const auto p = patterns::gauss_legendre(2);
    const double h = 0.5 / std::sqrt(3.0);
    return std::abs(p.coordinate(0, 0) - (0.5 - h)) <= 1e-16 && std::abs(p.coordinate(0, 1) - (0.5 + h)) <= 1e-16 &&
           std::abs(p.weight(0) - 0.5) <= 1e-16 && std::abs(p.weight(1) - 0.5) <= 1e-16;
  });
  run.holds("Simpson n = 2: points 0 and 1/2 with weights 1/3 and 2/3", [&] {
    const auto p = patterns::simpson(2);
    return p.coordinate(0, 0) == 0.0 && p.coordinate(0, 1) == 0.5 && std::abs(p.weight(0) - 1.0 / 3) <= 1e-16 &&
           std::abs(p.weight(1) - 2.0 / 3) <= 1e-16;
  });

  // Past a table or a stream: refused before anything is allocated.
  run.refuses("Poisson past the 2^40 values of a stream", [] { patterns::Poisson<1>{}((std::size_t{1} << 40) + 1); },
              {"2^40", "1099511627777"});
  run.refuses("LatinHypercube past the 2^40 values of a stream",
              [] { patterns::LatinHypercube<1>{}((std::size_t{1} << 40) + 1); }, {"2^40"});
  run.refuses("Jittered past the 2^40 values of a stream", [] { patterns::Jittered<1>{}((std::size_t{1} << 40) + 1); },
              {"2^40"});
  run.refuses("Sobol past 2^32 points", [] { patterns::Sobol<2>{}((std::size_t{1} << 32) + 1); }, {"2^32", "4294967297"});
  run.refuses("Korobov past 2^32 points", [] { patterns::Korobov<2>{0, false, 3}((std::size_t{1} << 32) + 1); },
              {"2^32", "4294967297"});
  run.refuses("RankOneLattice past 2^32 points", [] { patterns::RankOneLattice<2>{}((std::size_t{1} << 32) + 1); },
              {"2^32"});
  run.refuses("FibonacciLattice past 2^32 points", [] { patterns::FibonacciLattice{}(kSizeMax); }, {"2^32"});
  run.refuses("MultiJittered past 2^32 points", [] { patterns::MultiJittered{}((std::size_t{1} << 32) + 1); },
              {"2^32", "4294967297"});
  run.refuses("MultiJittered of a huge prime-like N (no divisor search)", [] { patterns::MultiJittered{}(kSizeMax); },
              {"2^32"});
  run.refuses("PMJ past 2^32 points", [] { patterns::Pmj<2>{}((std::size_t{1} << 32) + 1); }, {"2^32"});
  run.refuses("PMJ02 past 2^32 points", [] { patterns::Pmj02<2>{}(kSizeMax); }, {"2^32"});
  run.refuses("PoissonDisk past 2^28 points (target-N rule)",
              [] { patterns::PoissonDisk<2>{}((std::size_t{1} << 28) + 1); }, {"2^28", "268435457"});
  run.refuses("PoissonDisk<3> past 2^28 points", [] { patterns::PoissonDisk<3>{}(std::size_t{1} << 40); }, {"2^28"});
  run.refuses("BestCandidate past 2^28 points", [] { patterns::BestCandidate<2>{}((std::size_t{1} << 28) + 1); },
              {"2^28"});
  run.refuses("GaussLegendre n = 10^9 (refused before allocating)", [] { patterns::gauss_legendre(1000000000); },
              {"n = 1000000000"});
  run.refuses("GaussLegendre n = 10^6 + 1", [] { patterns::gauss_legendre(1000001); }, {"n = 1000001"});
  run.refuses("GaussLegendre n = SIZE_MAX", [] { patterns::gauss_legendre(kSizeMax); }, {"n = 18446744073709551615"});
  // Past memory: the size overflows, or exceeds any machine's memory.
  run.refuses("regular<3> of (2^22)^3 points overflows", [] { patterns::regular_grid<3>(std::size_t{1} << 22); }, {"too large"});
  run.refuses("regular<2> of (2^31)^2 points exceeds memory", [] { patterns::regular_grid<2>(std::size_t{1} << 31); },
              {"a regular grid"});
  run.refuses("Halton of SIZE_MAX points", [] { patterns::Halton<2>{}(kSizeMax); }, {"a Halton pattern"});
  run.refuses("LatticeSequence of SIZE_MAX points", [] { patterns::LatticeSequence<2>{}(kSizeMax); },
              {"a lattice sequence"});
  run.refuses("Simpson of SIZE_MAX − 1 intervals", [] { patterns::simpson(kSizeMax - 1); }, {"composite Simpson"});
  run.refuses("Sobol<64> of 2^32 points exceeds memory", [] { patterns::Sobol<64>{}(std::size_t{1} << 32); },
              {"a Sobol' pattern"});
  run.refuses("product of 2^20 × 2^20 points exceeds memory", [] {
    const auto a = patterns::regular_grid<1>(std::size_t{1} << 20);
    patterns::product(a, a);
  }, {"a product of patterns"});
  run.report();
}

TEST_CASE("battery patterns: counts a structure needs", "[battery]") {
  battery::Run run("patterns/counts");
  // Perfect powers, computed in integers: 1000 = 10^3 although pow(1000, 1/3) < 10.
  for (const auto& count : std::vector<std::pair<std::size_t, std::uint64_t>>{{1000, 10}, {1331, 11}, {1000000, 100}}) {
    const std::size_t N = count.first;
    const std::uint64_t n = count.second;
    run.holds("Jittered<3> N = " + std::to_string(N) + " = n^3 has one point per cell",
              [&] { return one_per_cell(patterns::Jittered<3>{7}(N), n); });
  }
  run.holds("Jittered<4> N = 6561 = 9^4 has one point per cell", [] { return one_per_cell(patterns::Jittered<4>{}(6561), 9); });
  run.holds("Jittered<2> N = 4096 has one point per cell", [] { return one_per_cell(patterns::Jittered<2>{kU64Max}(4096), 64); });
  run.holds("Regular<3> N = 64000 (40^3) has one point per cell", [] {
    return one_per_cell(patterns::Regular<3>{}(64000), 40);
  });
  run.refuses("Jittered<3> N = 999", [] { patterns::Jittered<3>{}(999); }, {"N = 999", "n^3"});
  run.refuses("Jittered<3> N = 1001", [] { patterns::Jittered<3>{}(1001); }, {"N = 1001"});
  run.refuses("Jittered<2> N = 4097", [] { patterns::Jittered<2>{}(4097); }, {"N = 4097"});
  run.refuses("Regular<2> N = 17", [] { patterns::Regular<2>{}(17); }, {"N = 17"});
  run.refuses("Jittered<2> N = SIZE_MAX (not a square)", [] { patterns::Jittered<2>{}(kSizeMax); }, {"N = 18446744073709551615"});
  run.refuses("Jittered<2> N = (2^32 − 1)^2 (a square past the stream)", [] {
    patterns::Jittered<2>{}(std::size_t{0xFFFFFFFFu} * 0xFFFFFFFFu);
  }, {"2^40"});
  run.refuses("FibonacciLattice N = 4", [] { patterns::FibonacciLattice{}(4); }, {"N = 4", "3", "5"});
  run.holds("FibonacciLattice N = 89: each axis takes every residue m/89 once", [] {
    const auto p = patterns::FibonacciLattice{}(89);
    return lattice_axis(p, 0) && lattice_axis(p, 1);
  });
  run.refuses("Korobov multiplier not coprime with N", [] { patterns::Korobov<2>{0, false, 6}(64); }, {"a = 6", "N = 64"});
  run.refuses("Korobov search past its cost bound", [] { patterns::Korobov<2>{}(65537); }, {"N = 65537"});
  run.refuses("korobov_multiplier of dimension 0", [] { patterns::korobov_multiplier(64, 0); }, {"dimension", "0"});
  run.refuses("korobov_multiplier of N = 1", [] { patterns::korobov_multiplier(1, 2); }, {"N = 1"});
  run.holds("Korobov<3> N = 1009 (searched): every axis a permutation of the residues", [] {
    const auto p = patterns::Korobov<3>{}(1009);
    return lattice_axis(p, 0) && lattice_axis(p, 1) && lattice_axis(p, 2);
  });
  run.holds("RankOneLattice with g = (0, UINT64_MAX): axis 0 is 0, axis 1 is i·(2^64 − 1 mod N)/N", [] {
    const std::size_t N = 1000;
    const auto p = patterns::RankOneLattice<2>{0, false, {0, kU64Max}}(N);
    const u128 g = kU64Max % N;
    for (std::size_t i = 0; i < N; ++i) {
      const auto r = static_cast<std::uint64_t>((static_cast<u128>(i) * g) % N);
      if (p.coordinate(0, i) != 0.0 || p.coordinate(1, i) != static_cast<double>(r) / static_cast<double>(N)) return false;
    }
    return true;
  });
  run.refuses("MultiJittered columns not dividing N", [] { patterns::MultiJittered{0, 7}(24); }, {"m = 7", "N = 24"});
  run.refuses("MultiJittered columns above N", [] { patterns::MultiJittered{0, 25}(24); }, {"m = 25"});
  run.refuses("CorrelatedMultiJittered columns SIZE_MAX", [] { patterns::CorrelatedMultiJittered{0, kSizeMax}(24); },
              {"m = 18446744073709551615"});
  run.holds("MultiJittered columns = N: a Latin hypercube in N columns of one row", [] {
    const auto p = patterns::MultiJittered{1, 37}(37);
    return latin(p, 0) && latin(p, 1);
  });
  run.holds("MultiJittered prime N = 1009 (m = 1): both axes Latin", [] {
    const auto p = patterns::MultiJittered{}(1009);
    return latin(p, 0) && latin(p, 1);
  });
  run.holds("CorrelatedMultiJittered N = 4096: Latin on both axes and one per 64 × 64 cell", [] {
    const auto p = patterns::CorrelatedMultiJittered{kU64Max}(4096, kLastRealization);
    return latin(p, 0) && latin(p, 1) && one_per_cell(p, 64);
  });
  run.refuses("Simpson n = 1", [] { patterns::simpson(1); }, {"n = 1"});
  run.refuses("Simpson n = 3", [] { patterns::simpson(3); }, {"n = 3"});
  run.refuses("Simpson n = SIZE_MAX (odd)", [] { patterns::simpson(kSizeMax); }, {"n = 18446744073709551615"});
  run.report();
}

TEST_CASE("battery patterns: dimensions past a table", "[battery]") {
  battery::Run run("patterns/dimensions");
  run.refuses("Sobol<2> first_dimension 1023", [] { patterns::Sobol<2>{0, patterns::SobolRandomization::owen, 1023}(4); },
              {"1024 dimensions", "1023 … 1024"});
  run.refuses("Sobol<1> first_dimension UINT_MAX (no wrap)", [] {
    patterns::Sobol<1>{0, patterns::SobolRandomization::none, UINT_MAX}(4);
  }, {"4294967295"});
  run.holds("Sobol<1> first_dimension 1023: the 1-D projection is stratified", [] {
    const auto p = patterns::Sobol<1>{0, patterns::SobolRandomization::none, 1023}(1024);
    return latin(p, 0);
  });
  run.holds("Sobol<1024>: every dimension stratified in 1-D at N = 64", [] {
    const auto p = patterns::Sobol<1024>{5, patterns::SobolRandomization::owen_fast}(64);
    for (int j = 0; j < 1024; ++j)
      if (!latin(p, j)) return false;
    return in_unit_cube(p);
  });
  run.refuses("Halton<2> first_dimension 1023", [] { patterns::Halton<2>{0, patterns::HaltonRandomization::owen, 1023}(4); },
              {"1024 dimensions", "1023 … 1024"});
  run.refuses("Halton<1> first_dimension UINT_MAX", [] { patterns::Halton<1>{0, patterns::HaltonRandomization::none, UINT_MAX}(4); },
              {"4294967295"});
  run.holds("Halton<1> first_dimension 1023 is the radical inverse in base 8161", [] {
    const auto p = patterns::Halton<1>{0, patterns::HaltonRandomization::none, 1023}(20000);
    for (std::size_t i = 0; i < p.size(); ++i) {
      // φ_8161(i) for i < 8161² from its two digits, in __float128; the library rounds up.
      const quad b = 8161, expected = static_cast<quad>(i % 8161) / b + static_cast<quad>(i / 8161) / (b * b);
      const double x = p.coordinate(0, i);
      if (!(static_cast<quad>(x) >= expected && static_cast<quad>(std::nextafter(x, 0.0)) < expected) && !(x == 0 && i == 0))
        return false;
    }
    return true;
  });
  run.holds("Halton<1024> at N = 3: in [0, 1), dimension d of point 1 is 1/p_d rounded up", [] {
    const auto p = patterns::Halton<1024>{0, patterns::HaltonRandomization::none}(3);
    return in_unit_cube(p) && p.coordinate(0, 1) == 0.5 && p.coordinate(1, 1) >= 1.0 / 3 && p.coordinate(1023, 1) * 8161 >= 1.0;
  });
  run.refuses("LatticeSequence<2> first_dimension 3599", [] { patterns::LatticeSequence<2>{0, false, 3599}(4); },
              {"3600 dimensions", "3599 … 3600"});
  run.refuses("LatticeSequence<1> first_dimension UINT_MAX", [] { patterns::LatticeSequence<1>{0, true, UINT_MAX}(4); },
              {"4294967295"});
  run.holds("LatticeSequence<1> first_dimension 3599: 2^10 points are the grid m/2^10", [] {
    const auto p = patterns::LatticeSequence<1>{0, false, 3599}(1024);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::ldexp(p.coordinate(0, i), 10) != std::floor(std::ldexp(p.coordinate(0, i), 10))) return false;
    return latin(p, 0);
  });
  run.holds("LatticeSequence<3600> at N = 8: the 8-point lattice on every axis", [] {
    const auto p = patterns::LatticeSequence<3600>{}(8);
    for (int j = 0; j < 3600; ++j)
      if (!latin(p, j)) return false;
    return true;
  });
  run.report();
}

TEST_CASE("battery patterns: randomizations, seeds and realizations at their extremes", "[battery]") {
  battery::Run run("patterns/randomization");
  using SR = patterns::SobolRandomization;
  using HR = patterns::HaltonRandomization;
  // Enumerators that are none of the listed values.
  run.refuses("Sobol randomization 9", [] { patterns::Sobol<2>{0, static_cast<SR>(9)}(4); }, {"Sobol' randomization", "9"});
  run.refuses("Halton randomization 5", [] { patterns::Halton<2>{0, static_cast<HR>(5)}(4); }, {"Halton randomization", "5"});
  run.refuses("Importance weights form 7", [] {
    patterns::Importance<patterns::LinearDensity>{patterns::LinearDensity(0.2), static_cast<patterns::ImportanceWeights>(7)}(4);
  }, {"form", "7"});
  // Each randomization of Sobol' keeps every aligned block of 2^m points a (0, m, 2)-net.
  for (const auto& randomization : std::vector<std::pair<const char*, SR>>{
           {"none", SR::none}, {"digital_shift", SR::digital_shift}, {"owen", SR::owen}, {"owen_fast", SR::owen_fast}}) {
    const char* const name = randomization.first;
    const SR r = randomization.second;  // a variable, not a binding: lambdas capture it (C++17)
    for (const std::uint64_t seed : {std::uint64_t{0}, kU64Max}) {
      run.holds(std::string("Sobol ") + name + ", seed " + std::to_string(seed) + ", last realization: nets", [&] {
        const auto p = patterns::Sobol<2>{seed, r}(2048, kLastRealization);
        return in_unit_cube(p) && is_net(p, 0, 11) && is_net(p, 1024, 10) && is_net(p, 512, 9);
      });
    }
  }
  // Halton in bases 2 and 3: the first 2^a 3^b points fill every box 2^-a × 3^-b once.
  for (const auto& randomization : std::vector<std::pair<const char*, HR>>{
           {"none", HR::none}, {"permutation", HR::permutation}, {"owen", HR::owen}}) {
    const char* const name = randomization.first;
    const HR r = randomization.second;
    run.holds(std::string("Halton ") + name + ", seed UINT64_MAX: 72 points fill the 8 × 9 boxes", [&] {
      const auto p = patterns::Halton<2>{kU64Max, r}(72, kLastRealization);
      std::vector<char> seen(72, 0);
      for (std::size_t i = 0; i < 72; ++i) {
        const std::uint64_t cell = exact_floor(p.coordinate(0, i), 8) * 9 + exact_floor(p.coordinate(1, i), 9);
        if (cell >= 72 || seen[cell]) return false;
        seen[cell] = 1;
      }
      return true;
    });
  }
  // The generators keyed by the seeding function take any 64-bit realization: it is a
  // pixel key of their sampler (sequences/seeding.hpp). Realizations 2^48 and
  // UINT64_MAX give that pixel's samples, value() by value(), and differ from
  // realization 0.
  const std::uint64_t past = kLastRealization + 1;
  for (const std::uint64_t r : {past, kU64Max}) {
    const samplers::Pixel pixel = samplers::Pixel::from_key(r);
    const auto is_pixel = [&](const auto& generator, const auto& sampler, std::size_t N) {
      const auto p = generator(N, r), p0 = generator(N, 0);
      bool same = true, moved = false;
      for (std::size_t i = 0; i < N; ++i)
        for (int j = 0; j < 2; ++j) {
          same = same && p.coordinate(j, i) == sampler.value(pixel, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
          moved = moved || p.coordinate(j, i) != p0.coordinate(j, i);
        }
      return same && moved;
    };
    const std::string at = r == past ? " realization 2^48" : " realization UINT64_MAX";
    run.holds("Poisson" + at + " is pixel key r of PoissonSampler",
              [&] { return is_pixel(patterns::Poisson<2>{}, samplers::PoissonSampler(), 64); });
    run.holds("Sobol owen_fast" + at + " is pixel key r of SobolSampler",
              [&] { return is_pixel(patterns::Sobol<2>{}, samplers::SobolSampler(), 64); });
    run.holds("Halton owen" + at + " is pixel key r of HaltonSampler",
              [&] { return is_pixel(patterns::Halton<2>{}, samplers::HaltonSampler(), 64); });
    run.holds("LatticeSequence shifted" + at + " is pixel key r of LatticeSampler",
              [&] { return is_pixel(patterns::LatticeSequence<2>{0, true}, samplers::LatticeSampler(), 64); });
  }
  // Realizations past what a stream names are refused where they are used …
  run.refuses("Jittered realization 2^48", [&] { patterns::Jittered<2>{}(4, past); }, {"realization"});
  run.refuses("LatinHypercube realization UINT64_MAX", [&] { patterns::LatinHypercube<2>{}(4, kU64Max); }, {"realization"});
  run.refuses("Korobov shifted realization 2^48", [&] { patterns::Korobov<2>{0, true}(64, past); }, {"realization"});
  run.refuses("MultiJittered realization 2^48", [&] { patterns::MultiJittered{}(16, past); }, {"realization"});
  run.refuses("PMJ02 realization 2^48", [&] { patterns::Pmj02<2>{}(16, past); }, {"realization"});
  run.refuses("PoissonDisk realization 2^48", [&] { patterns::PoissonDisk<2>{}(16, past); }, {"realization"});
  run.refuses("BestCandidate realization 2^48", [&] { patterns::BestCandidate<2>{}(16, past); }, {"realization"});
  run.refuses("CranleyPatterson realization 2^48", [&] { patterns::CranleyPatterson<patterns::Regular<2>>{}(16, past); },
              {"realization"});
  // … and ignored by deterministic generators: every realization is the same pattern.
  run.holds("Sobol none ignores the realization", [&] {
    const patterns::Sobol<2> g{0, SR::none};
    return same(g(64, kU64Max), g(64, 0));
  });
  run.holds("Halton none ignores the realization", [&] {
    const patterns::Halton<2> g{0, HR::none};
    return same(g(64, kU64Max), g(64, 0));
  });
  run.holds("Korobov unshifted ignores the realization", [&] {
    const patterns::Korobov<2> g{};
    return same(g(89, kU64Max), g(89, 0));
  });
  run.holds("Regular ignores the realization", [&] { return same(patterns::Regular<2>{}(16, kU64Max), patterns::regular_grid<2>(4)); });
  // Seeds 0 and UINT64_MAX with the last realization: legal, structured, deterministic.
  for (const std::uint64_t seed : {std::uint64_t{0}, kU64Max}) {
    const std::string s = ", seed " + std::to_string(seed);
    run.holds("Jittered<2>" + s, [&] {
      const auto p = patterns::Jittered<2>{seed}(1024, kLastRealization);
      return one_per_cell(p, 32) && same(p, patterns::Jittered<2>{seed}(1024, kLastRealization));
    });
    run.holds("LatinHypercube<3>" + s, [&] {
      const auto p = patterns::LatinHypercube<3>{seed}(1000, kLastRealization);
      return latin(p, 0) && latin(p, 1) && latin(p, 2);
    });
    run.holds("Poisson<2>" + s, [&] {
      const auto p = patterns::Poisson<2>{seed}(1000, kLastRealization);
      return in_unit_cube(p) && same(p, patterns::Poisson<2>{seed}(1000, kLastRealization));
    });
    run.holds("PMJ" + s + ": 1-D strata and the 32 × 32 grid", [&] {
      const auto p = patterns::Pmj<2>{seed}(1024, kLastRealization);
      return latin(p, 0) && latin(p, 1) && one_per_cell(p, 32);
    });
    run.holds("PMJ02" + s + ": a (0, 10, 2)-net, progressive", [&] {
      const auto p = patterns::Pmj02<2>{seed}(1024, kLastRealization), q = patterns::Pmj02<2>{seed}(1000, kLastRealization);
      return is_net(p, 0, 10) && q.points() == p.points().leftCols(1000);
    });
    run.holds("CranleyPatterson<Regular<2>>" + s + ": a shifted grid, spacing kept", [&] {
      const auto p = patterns::CranleyPatterson<patterns::Regular<2>>{{}, seed}(64, kLastRealization);
      // Shifted by u and reduced mod 1: x·8 − frac(u·8) is an integer up to rounding.
      for (int j = 0; j < 2; ++j) {
        const double r0 = std::fmod(p.coordinate(j, 0) * 8, 1.0);
        for (std::size_t i = 0; i < 64; ++i)
          if (std::abs(std::fmod(p.coordinate(j, i) * 8, 1.0) - r0) > 1e-13 &&
              std::abs(std::abs(std::fmod(p.coordinate(j, i) * 8, 1.0) - r0) - 1) > 1e-13)
            return false;
      }
      return in_unit_cube(p);
    });
  }
  run.report();
}

TEST_CASE("battery patterns: points exactly on cell boundaries (x = m/n)", "[battery]") {
  // -ffp-contract=fast may fuse x·n − c differently where an index is used twice; the
  // library decides by exact signs. Grid points at m/n and (m + ½)/n for several n.
  battery::Run run("patterns/boundaries");
  for (const std::size_t n : {std::size_t{3}, std::size_t{10}, std::size_t{49}, std::size_t{1000}, std::size_t{999983}}) {
    run.holds("regular_grid<1>(" + std::to_string(n) + ") point m is the least double ≥ m/n", [n] {
      const auto p = patterns::regular_grid<1>(n);
      for (std::size_t m = 0; m < n; ++m) {
        const double x = p.coordinate(0, m);
        const quad exact = static_cast<quad>(m) / static_cast<quad>(n);
        if (!(static_cast<quad>(x) >= exact && (m == 0 || static_cast<quad>(std::nextafter(x, 0.0)) < exact))) return false;
      }
      return true;
    });
  }
  run.holds("regular_grid<1>(7, offset 1 − 2^-53): each point in its own cell", [] {
    return one_per_cell(patterns::regular_grid<1>(7, kBelowOne), 7);
  });
  run.holds("regular_grid<3>(40, offset 1/2): cell centres, one per cell", [] {
    return one_per_cell(patterns::regular_grid<3>(40, 0.5), 40);
  });
  run.holds("regular_grid<2>(3, offset 1 − 2^-53): the last point stays below 1, in its cell", [] {
    return one_per_cell(patterns::regular_grid<2>(3, kBelowOne), 3);
  });
  run.refuses("regular offset 1", [] { patterns::regular_grid<2>(4, 1.0); }, {"offset 1"});
  run.refuses("regular offset −0.25", [] { patterns::regular_grid<2>(4, -0.25); }, {"offset -0.25"});
  run.refuses("regular offset NaN", [] { patterns::regular_grid<2>(4, kNaN); }, {"offset nan"});
  // Densities at their bins' edges fl(b/m): the bin's own value.
  for (const std::size_t m : {std::size_t{3}, std::size_t{10}, std::size_t{49}}) {
    run.holds("PiecewiseConstantDensity of " + std::to_string(m) + " bins at each edge fl(b/m)", [m] {
      std::vector<double> values(m);
      for (std::size_t b = 0; b < m; ++b) values[b] = static_cast<double>(b + 1);
      const patterns::PiecewiseConstantDensity d(values);
      const double scale = static_cast<double>(m) / (static_cast<double>(m) * static_cast<double>(m + 1) / 2);
      for (std::size_t b = 0; b < m; ++b) {
        const double edge = static_cast<double>(b) / static_cast<double>(m);
        if (std::abs(d.pdf(edge) - values[b] * scale) > 1e-15 * values[b] * scale) return false;
        if (b > 0 && std::abs(d.pdf(std::nextafter(edge, 0.0)) - values[b - 1] * scale) > 1e-15 * values[b] * scale)
          return false;
      }
      return true;
    });
  }
  run.report();
}

TEST_CASE("battery patterns: importance densities that are not densities", "[battery]") {
  battery::Run run("patterns/importance");
  using patterns::ImportanceWeights;
  run.refuses("LinearDensity a = 1", [] { (void)patterns::LinearDensity(1.0); }, {"a = 1"});
  run.refuses("LinearDensity a = −1.5", [] { (void)patterns::LinearDensity(-1.5); }, {"a = -1.5"});
  run.refuses("LinearDensity a = NaN", [] { (void)patterns::LinearDensity(kNaN); }, {"a = nan"});
  for (const double a : {kBelowOne, -kBelowOne}) {
    run.holds("LinearDensity a = " + std::to_string(a) + ": positive finite weights, self-normalized mass 1", [a] {
      const auto p = importance(patterns::LinearDensity(a), 4096, ImportanceWeights::self_normalized);
      for (std::size_t i = 0; i < p.size(); ++i)
        if (!(p.weight(i) > 0)) return false;
      return in_unit_cube(p) && mass_is_one(p, 1e-14);
    });
  }
  run.holds("LinearDensity quantile at u = 0 and 1 − 2^-53 stays in [0, 1)", [] {
    for (const double a : {0.0, 0.5, kBelowOne, -kBelowOne}) {
      const patterns::LinearDensity d(a);
      for (const double u : {0.0, 0x1.0p-1074, 0.5, kBelowOne}) {
        const double x = d.quantile(u);
        if (!(x >= 0.0 && x < 1.0) || !(d.pdf(x) > 0)) return false;
      }
    }
    return true;
  });
  run.refuses("PiecewiseConstantDensity of no bins", [] { (void)patterns::PiecewiseConstantDensity({}); }, {"at least one bin"});
  run.refuses("PiecewiseConstantDensity all zero", [] { (void)patterns::PiecewiseConstantDensity({0.0, 0.0}); }, {"positive total"});
  run.refuses("PiecewiseConstantDensity negative bin", [] { (void)patterns::PiecewiseConstantDensity({1.0, -1.0}); },
              {"bin 1", "-1"});
  run.refuses("PiecewiseConstantDensity NaN bin", [] { (void)patterns::PiecewiseConstantDensity({kNaN}); }, {"bin 0", "nan"});
  run.refuses("PiecewiseConstantDensity infinite bin", [] { (void)patterns::PiecewiseConstantDensity({1.0, kInf}); },
              {"bin 1", "inf"});
  run.holds("PiecewiseConstantDensity of bins near DBL_MAX (their total overflows): uniform", [] {
    const double big = std::numeric_limits<double>::max();
    const patterns::PiecewiseConstantDensity d({big, big, big});
    const auto p = importance(d, 300);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(p.weight(i) - 1.0 / 300) > 1e-17) return false;
    return std::abs(d.pdf(0.1) - 1.0) <= 1e-15 && std::abs(d.pdf(0.9) - 1.0) <= 1e-15;
  });
  run.holds("PiecewiseConstantDensity of subnormal bins: uniform", [] {
    const patterns::PiecewiseConstantDensity d({5e-324, 5e-324});
    return d.pdf(0.25) == 1.0 && d.pdf(0.75) == 1.0;
  });
  run.holds("PiecewiseConstantDensity {0, 1}: every point in [1/2, 1), pdf 2", [] {
    const auto p = importance(patterns::PiecewiseConstantDensity({0.0, 1.0}), 500);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!(p.coordinate(0, i) >= 0.5) || p.weight(i) != 0.5 / 500) return false;
    return in_unit_cube(p);
  });
  // User densities that are zero, negative, NaN, infinite, or too small to invert.
  const auto refuse_pdf = [&](const std::string& what, double value, const char* mention) {
    run.refuses(what, [value] { importance(density([value](double) { return value; }, identity), 8); }, {"density is", mention});
  };
  refuse_pdf("a density that is 0", 0.0, "0");
  refuse_pdf("a negative density", -1.0, "-1");
  refuse_pdf("a NaN density", kNaN, "nan");
  refuse_pdf("an infinite density", kInf, "inf");
  refuse_pdf("a density whose inverse overflows", 1e-310, "inverse");
  const auto one = [](double) { return 1.0; };
  run.refuses("a quantile that returns 1", [&] { importance(density(one, one), 8); }, {"quantile", "is 1"});
  run.refuses("a quantile that returns NaN", [&] { importance(density(one, [](double) { return kNaN; }), 8); },
              {"quantile", "nan"});
  run.refuses("a quantile that returns −0.1", [&] { importance(density(one, [](double) { return -0.1; }), 8); },
              {"quantile", "-0.1"});
  const auto tiny = [](double) { return 1e-307; };
  run.holds("self-normalized weights whose raw sum overflows (pdf 1e-307, 100 points): 1/100 each", [&] {
    const auto p = importance(density(tiny, identity), 100, ImportanceWeights::self_normalized);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (std::abs(p.weight(i) - 0.01) > 1e-17) return false;
    return true;
  });
  run.holds("unnormalized weights of pdf 1e-307: 1e307/N each, finite", [&] {
    const auto p = importance(density(tiny, identity), 100);
    return std::abs(p.weight(0) / 1e305 - 1.0) <= 1e-15;
  });
  run.report();
}

TEST_CASE("battery patterns: shifts and products", "[battery]") {
  battery::Run run("patterns/shifts");
  const auto base = patterns::regular_grid<2>(4);
  const auto shift = [](double a, double b) { return Point<2>(a, b); };
  run.refuses("shift component 1", [&] { patterns::cranley_patterson(base, shift(1.0, 0.0)); }, {"component 0", "is 1"});
  run.refuses("shift component −1e-300", [&] { patterns::cranley_patterson(base, shift(0.0, -1e-300)); },
              {"component 1", "-1"});
  run.refuses("shift component NaN", [&] { patterns::cranley_patterson(base, shift(kNaN, 0.0)); }, {"nan"});
  run.refuses("shift component inf", [&] { patterns::cranley_patterson(base, shift(0.0, kInf)); }, {"inf"});
  run.holds("shift −0.0 leaves the pattern", [&] { return same(patterns::cranley_patterson(base, shift(-0.0, -0.0)), base); });
  run.holds("shift 1 − 2^-53: x + s − 1 where x + s ≥ 1, x + s otherwise, in [0, 1)", [&] {
    const auto p = patterns::cranley_patterson(base, shift(kBelowOne, kBelowOne));
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int j = 0; j < 2; ++j) {
        const double x = base.coordinate(j, i) + kBelowOne;
        if (p.coordinate(j, i) != (x >= 1.0 ? x - 1.0 : x)) return false;
      }
    return in_unit_cube(p);
  });
  run.holds("shifting keeps explicit weights", [] {
    const auto g = patterns::gauss_legendre(5);
    const auto p = patterns::cranley_patterson(g, Point<1>(0.75));
    return p.weights() == g.weights() && in_unit_cube(p);
  });
  run.holds("product of regular_grid<1>(3) and gauss_legendre(2): all pairs, weights multiply", [] {
    const auto a = patterns::regular_grid<1>(3), b = patterns::gauss_legendre(2);
    const auto p = patterns::product(a, b);
    if (p.size() != 6) return false;
    for (std::size_t j = 0; j < 2; ++j)
      for (std::size_t i = 0; i < 3; ++i) {
        const std::size_t k = i + 3 * j;
        if (p.coordinate(0, k) != a.coordinate(0, i) || p.coordinate(1, k) != b.coordinate(0, j) ||
            p.weight(k) != a.weight(i) * b.weight(j))
          return false;
      }
    return mass_is_one(p, 1e-15);
  });
  run.holds("product of one-point patterns", [] {
    const auto p = patterns::product(patterns::gauss_legendre(1), patterns::regular_grid<2>(1, 0.5));
    return p.size() == 1 && p.weight(0) == 1.0 && p.coordinate(0, 0) == 0.5 && p.coordinate(2, 0) == 0.5;
  });
  run.report();
}

TEST_CASE("battery patterns: blue noise parameters that would not end", "[battery]") {
  battery::Run run("patterns/blue_noise");
  using PD2 = patterns::PoissonDisk<2>;
  const auto with_candidates = [](unsigned k) {
    PD2 g{};
    g.candidates = k;
    return g;
  };
  run.refuses("PoissonDisk candidates UINT_MAX", [&] { with_candidates(UINT_MAX)(100); }, {"candidates = 4294967295"});
  run.refuses("PoissonDisk candidates 1025", [&] { with_candidates(1025)(100); }, {"candidates = 1025"});
  run.refuses("PoissonDisk candidates 0", [&] { with_candidates(0)(100); }, {"candidates = 0"});
  run.refuses("PoissonDisk maximal() candidates UINT_MAX", [&] {
    PD2 g = PD2::with_radius(0.1);
    g.candidates = UINT_MAX;
    g.maximal();
  }, {"candidates = 4294967295"});
  run.holds("PoissonDisk candidates 1024 (the largest): exactly N, at distance ≥ r", [&] {
    const auto s = with_candidates(1024).sample(200, kLastRealization);
    return s.pattern.size() == 200 && min_torus_distance(s.pattern) >= s.radius * (1 - 1e-15L);
  });
  // With k = 1 Bridson's front dies out after some tens of points whatever the radius
  // (a subcritical branching): an N it cannot reach is refused, not chased down to a
  // grid that exhausts memory.
  run.refuses("PoissonDisk candidates 1 cannot reach N = 5000", [&] { with_candidates(1)(5000); },
              {"N = 5000", "k = 1"});
  run.holds("PoissonDisk candidates 2 reaches the exact N = 500", [&] {
    const auto s = with_candidates(2).sample(500);
    return s.pattern.size() == 500 && min_torus_distance(s.pattern) >= s.radius * (1 - 1e-15L);
  });
  run.holds("PoissonDisk<3> exact N = 300, seed UINT64_MAX", [] {
    const auto s = patterns::PoissonDisk<3>{kU64Max}.sample(300, kLastRealization);
    return s.pattern.size() == 300 && in_unit_cube(s.pattern) && min_torus_distance(s.pattern) >= s.radius * (1 - 1e-15L);
  });
  run.refuses("PoissonDisk radius 1e-7: the grid would exceed 2^32 cells", [] { PD2::with_radius(1e-7).maximal(); },
              {"Poisson-disk radius", "2^32"});
  run.refuses("PoissonDisk radius 5e-324", [] { PD2::with_radius(5e-324).maximal(); }, {"radius 4.9406564584"});
  run.refuses("PoissonDisk<3> radius 1e-4: 3-D grid past 2^32 cells", [] { patterns::PoissonDisk<3>::with_radius(1e-4).maximal(); },
              {"radius 0.0001"});
  run.refuses("PoissonDisk radius 0.5000001", [] { PD2::with_radius(0.5000001); }, {"radius 0.5000001 ", "1/2"});
  run.refuses("PoissonDisk radius inf", [] { PD2::with_radius(kInf); }, {"inf"});
  run.refuses("PoissonDisk radius NaN (set directly)", [] {
    PD2 g{};
    g.radius = kNaN;
    g(10);
  }, {"radius nan"});
  run.refuses("PoissonDisk radius −0.1 (set directly)", [] {
    PD2 g{};
    g.radius = -0.1;
    g(10);
  }, {"radius -0.1"});
  run.refuses("PoissonDisk maximal() without a radius", [] { PD2{}.maximal(); }, {"fixed radius"});
  run.refuses("PoissonDisk radius 0.2 cannot hold N = 1000", [] { PD2::with_radius(0.2).sample(1000); }, {"N = 1000"});
  run.holds("PoissonDisk radius 1/2: a maximal set at distance ≥ 1/2", [] {
    const auto s = PD2::with_radius(0.5, kU64Max).maximal(kLastRealization);
    return s.pattern.size() >= 1 && in_unit_cube(s.pattern) && (s.pattern.size() == 1 || min_torus_distance(s.pattern) >= 0.5L * (1 - 1e-15L));
  });
  run.holds("PoissonDisk radius 1/2 thinned to N = 1", [] { return PD2::with_radius(0.5).sample(1).pattern.size() == 1; });
  run.refuses("PoissonDisk packing_radius(0)", [] { PD2::packing_radius(0); }, {"N = 0"});
  run.refuses("PoissonDisk radius_for(0)", [] { PD2::radius_for(0); }, {"N = 0"});

  using BC = patterns::BestCandidate<2>;
  run.refuses("BestCandidate m = UINT_MAX", [] { BC{0, UINT_MAX}(100); }, {"candidates_per_point = 4294967295"});
  run.refuses("BestCandidate m = 1025", [] { BC{0, 1025}(100); }, {"candidates_per_point = 1025"});
  run.refuses("BestCandidate m = 0", [] { BC{0, 0}(100); }, {"candidates_per_point = 0"});
  run.holds("BestCandidate m = 1024 (the largest), N = 64: progressive and well spread", [] {
    const auto p = BC{kU64Max, 1024}(64, kLastRealization), q = BC{kU64Max, 1024}(40, kLastRealization);
    // The best of 1024·i candidates: the nearest pair is far above independent points'
    // (about 0.05 at N = 64); half the densest packing's spacing is 0.067.
    return q.points() == p.points().leftCols(40) && min_torus_distance(p) > 0.5 * PD2::packing_radius(64);
  });
  run.report();
}
