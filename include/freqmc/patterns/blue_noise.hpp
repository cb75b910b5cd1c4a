// SPDX-License-Identifier: MIT
// freqmc/patterns/blue_noise.hpp — blue-noise patterns on the torus: Poisson-disk
// sampling by Bridson's method (R. Bridson, "Fast Poisson disk sampling in arbitrary
// dimensions", SIGGRAPH 2007 sketches) and best-candidate sampling (D. P. Mitchell,
// "Spectrally optimal sampling for distributed ray tracing", SIGGRAPH 1991).
//
// Both live on the unit torus [0,1)^Dim: every distance is toroidal (wrap-around), so
// the patterns have no boundary and their laws are invariant under toroidal shifts
// (stationary, DESIGN §3). Their expected power spectra are "blue": low inside a ring
// at |k| ≈ √N, flat at 1 (white) far outside it.
//
// Poisson disk (Bridson). A background grid of n = ⌈√Dim / r⌉ cells per axis (side
// 1/n ≤ r/√Dim: a cell holds at most one point) and an active list. From a uniform
// first point, repeat: pick an active point p uniformly, try up to k candidates
// uniform in its annulus r ≤ |x − p| ≤ 2r, keep the first at toroidal distance ≥ r from
// every point, or retire p when all k fail. O(N) time and memory. Candidates are polar
// in 2-D (radius r·√(1 + 3u), angle 2πv) and rejection samples from the cube in 3-D.
// The points within 3r of p (the only ones a candidate can conflict with) are gathered
// once per pick, and candidates are tested four at a time; the first acceptable one
// is kept and the stream rewound to just after it, so the result is that of testing
// them one by one.
//   Guarantees. Every pair is at toroidal distance ≥ r, exactly as evaluated
// (patterns::blue_noise_detail::torus_distance2 is the same expression). Bridson's set is
// maximal only as k → ∞. With k candidates, a point x with no sample within 2r would
// need every sample q at distance d ∈ (2r, 3r) of x to have missed, with all its k
// candidates, the free part B(x, d − r) of its annulus: at least 1.40 r² of 3π r² (the
// lens at d = 2r), probability < (1 − 0.149)^k < 0.008 per such q at k = 30, and all
// of them must miss. So the covering radius is below 2r with overwhelming probability.
//   A target count N. Bridson's method does not choose its count. A maximal set with
// k = 30 has about C·r^−Dim points, C = 0.6150 (2-D) or 0.5755 (3-D) (measured to
// ±0.0003 over 10^6 points; the count's spread is 0.27√N). For N points the radius is
// r = (C/T)^{1/Dim} with T = N + 0.6√N + 1, i.e. r = ρ·r_pack with the relative radius
// ρ = (C/C_pack)^{1/Dim} → 0.730 (2-D), 0.741 (3-D) against the densest packing's
// spacing r_pack = (2/(√3 N))^{1/2} (hexagonal) or (√2/N)^{1/3} (face-centred cubic).
// Should the set have fewer than N points (rarely: about 2 standard deviations of
// margin), r is shrunk by max(count/T, 1/4)^{1/Dim}·0.99 and the set drawn again from
// a fresh stream, at most 64 times; a third set below T/4 refuses N (with k = 1 the
// front dies out after some tens of points whatever r: N is out of reach). The excess
// (about 0.6√N points) is removed uniformly at random and the N others are kept in the
// order generated: dropping the last ones instead would leave a hole, since Bridson's
// set grows as a front from its first point. Not progressive, for the same reason.
//
// Best candidate (Mitchell). Point 0 is uniform; point i ≥ 1 is, among m·i independent
// uniform candidates, the one farthest (toroidally) from points 0 … i−1. Progressive:
// point i depends on points 0 … i−1 and the stream only. Drawing all m·i candidates
// costs Θ(m N²), whatever the nearest-neighbour structure; this implementation draws
// only the candidates that can win, with exactly the same law. A grid of 16 to 64 cells
// per point keeps per cell a valid upper bound on the nearest-point distance D over it (D
// only decreases as points are added; bounds near a new point are lowered at once and
// tightened by branch and bound when they matter). The m·i candidates are distributed
// over the cells by their multinomial law, group by group in decreasing bound (cells
// binned by bound): a group's count is binomial given the candidates not yet placed,
// each of them in a cell of the group chosen uniformly and uniform in it. Groups whose
// bounds are below the best candidate so far cannot hold the winner and are not drawn
// (bounds carry a relative margin of 2^-40 against rounding).
// About 25 µs per point at N = 2^16 (m = 1), growing slowly with N and with m.
//
// Reproducibility. Randomness only from RandomStream (seed, realization, ·,
// StreamDomain::pattern), value i of a stream read in order as RandomSequence would.
// Squared distances and candidate coordinates use explicit std::fma, and no other
// product feeds a sum, so a compiler's contraction of a·b + c cannot change a rounding:
// a realization is the same bits with or without FMA instructions (std::fma is a
// library call where the target lacks them). No transcendental function is used:
// cos/sin by fixed polynomials, cube roots by Newton steps, binomial probabilities by
// products.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/patterns/detail.hpp"

namespace freqmc {
namespace patterns {
namespace blue_noise_detail {

using freqmc::detail::check_allocation;
using freqmc::detail::fail;
using freqmc::detail::inside_stratum;
using freqmc::detail::kBelowOne;
using freqmc::detail::stratum_of;

template <int Dim>
using Coordinates = std::array<double, Dim>;

/// |a − b| on the circle [0, 1), for a, b ∈ [0, 1): min(d, 1 − d) ≤ 1/2 with
/// d = |a − b| (1 − d is exact for d ≥ 1/2). Branch-free, so loops over it vectorize.
inline double torus_gap(double a, double b) noexcept {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

/// Squared toroidal distance, summed with explicit fma (the same bits with or
/// without contraction by the compiler).
template <int Dim>
double torus_distance2(const Coordinates<Dim>& a, const Coordinates<Dim>& b) noexcept {
  double d = torus_gap(a[Dim - 1], b[Dim - 1]);
  double sum = d * d;
  for (int j = Dim - 2; j >= 0; --j) {
    d = torus_gap(a[j], b[j]);
    sum = std::fma(d, d, sum);
  }
  return sum;
}

/// x + step·t wrapped into [0, 1), for x ∈ [0, 1) and |step·t| ≤ 1.
inline double wrap_step(double x, double step, double t) noexcept {
  double y = std::fma(step, t, x);
  if (y < 0.0) {
    y += 1.0;
    if (y >= 1.0) y = kBelowOne;  // −tiny + 1 rounds to 1
  } else if (y >= 1.0) {
    y -= 1.0;  // exact (Sterbenz)
  }
  return y;
}

/// x^{1/Dim} for x > 0, Dim = 2 or 3, by correctly rounded operations only (sqrt, or
/// a fixed number of Newton steps for the cube root), so that it is the same bits on
/// every machine (std::cbrt and std::pow are not correctly rounded).
template <int Dim>
double root(double x) {
  if (Dim == 2) return std::sqrt(x);
  int e = 0;
  const double mantissa = std::frexp(x, &e);  // x = mantissa·2^e exactly
  int rest = e % 3;
  if (rest < 0) rest += 3;
  const double a = std::ldexp(mantissa, rest);  // in [1/2, 4)
  double y = 1.0;
  for (int step = 0; step < 12; ++step) y = y - std::fma(y * y, y, -a) / (3.0 * y * y);
  return std::ldexp(y, (e - rest) / 3);
}

/// Points per r_pack^Dim in the densest packing: 2/√3 (hexagonal lattice, 2-D) and
/// √2 (face-centred cubic, 3-D).
template <int Dim>
double densest_packing() {
  return Dim == 2 ? 2.0 / std::sqrt(3.0) : std::sqrt(2.0);
}

// ---------------------------------------------------------------------------------
// Bridson's Poisson-disk sampling on the torus.

/// sin(2πr) = r Σ_m S[m] r^{2m} and cos(2πr) = Σ_m C[m] r^{2m}: the Taylor
/// coefficients (2π)^n/n! with their signs, correctly rounded to double (computed in
/// 60-digit decimal arithmetic). On |r| ≤ 1/8 the first omitted terms are below 1e-17.
inline constexpr double kSinTurn[9] = {0x1.921fb54442d18p+2,  -0x1.4abbce625be53p+5, 0x1.466bc6775aae2p+6,
                                       -0x1.32d2cce62bd86p+6, 0x1.50783487ee782p+5,  -0x1.e3074fde8871fp+3,
                                       0x1.e8f434d018d63p+1,  -0x1.6fadb9f155744p-1, 0x1.aaec32af93359p-4};
inline constexpr double kCosTurn[9] = {0x1.0000000000000p+0,  -0x1.3bd3cc9be45dep+4, 0x1.03c1f081b5ac4p+6,
                                       -0x1.55d3c7e3cbffap+6, 0x1.e1f506891babbp+5,  -0x1.a6d1f2a204a8cp+4,
                                       0x1.f9d38a3763cc3p+2,  -0x1.b6e24f44b128fp+0, 0x1.20c62c2f2d7f5p-2};

/// (cos 2πt, sin 2πt) for t = j/2^32, by an exact quarter-turn reduction and Horner's
/// rule with explicit fma: the same bits on every machine.
inline std::array<double, 2> turn(std::uint32_t j) noexcept {
  const std::uint32_t quadrant = ((j + (std::uint32_t{1} << 29)) >> 30) & 3u;  // nearest quarter turn
  const auto offset = static_cast<std::int32_t>(j - (quadrant << 30));     // exact, |offset| ≤ 2^29
  const double r = static_cast<double>(offset) * 0x1.0p-32, r2 = r * r;    // |r| ≤ 1/8, exact
  double s = kSinTurn[8], c = kCosTurn[8];
  for (int m = 7; m >= 0; --m) {
    s = std::fma(s, r2, kSinTurn[m]);
    c = std::fma(c, r2, kCosTurn[m]);
  }
  s *= r;
  // Rotate by quadrant quarter turns: exact swaps and sign changes, without branches
  // (the quadrant is random).
  const bool odd = (quadrant & 1u) != 0;
  const double a = odd ? s : c, b = odd ? c : s;
  const double x_sign = quadrant == 1u || quadrant == 2u ? -1.0 : 1.0, y_sign = quadrant >= 2u ? -1.0 : 1.0;
  return {x_sign * a, y_sign * b};
}

/// (cos 2πt, sin 2πt) for t = j/2^32 from a table of 2^10 turns and a short series:
/// t = (h + 1/2)/2^10 + δ/2π with |δ| ≤ π/2^10, cos δ and sin δ to degree 4 and 5
/// (omitted terms below 1e-18), then one rotation. The table comes from turn(), so
/// every value is the same bits on every machine.
class TurnTable {
 public:
  static constexpr int kBits = 10;
  TurnTable() {
    for (std::uint32_t h = 0; h < (1u << kBits); ++h)
      table_[h] = turn((h << (32 - kBits)) + (std::uint32_t{1} << (31 - kBits)));
  }
  std::array<double, 2> operator()(std::uint32_t j) const noexcept {
    constexpr double kTwoPiOver2to32 = 0x1.921fb54442d18p-30;  // 2π/2^32, correctly rounded
    const std::array<double, 2>& base = table_[j >> (32 - kBits)];
    const auto rest = static_cast<std::int32_t>(j & ((1u << (32 - kBits)) - 1)) - (1 << (31 - kBits));
    const double delta = static_cast<double>(rest) * kTwoPiOver2to32, z = delta * delta;
    const double c = std::fma(std::fma(z, 1.0 / 24.0, -0.5), z, 1.0);
    const double s = delta * std::fma(std::fma(z, 1.0 / 120.0, -1.0 / 6.0), z, 1.0);
    return {std::fma(base[0], c, -(base[1] * s)), std::fma(base[1], c, base[0] * s)};
  }

 private:
  std::array<std::array<double, 2>, (1u << kBits)> table_;
};

/// A stream read in order, value i being RandomStream::bits(i) as RandomSequence
/// would give it; values 2m and 2m + 1 are taken together, so that the compiler
/// evaluates their shared Philox block once.
class PairedDraws {
 public:
  explicit PairedDraws(RandomStream stream) noexcept : stream_(stream) {}

  std::uint64_t bits() {
    if ((next_ & 1u) != 0 && cached_ == next_) return stream_value(second_);
    const std::uint64_t even = next_ & ~std::uint64_t{1};
    const std::uint64_t first = stream_.bits(even), second = stream_.bits(even | 1u);
    second_ = second;
    cached_ = even | 1u;
    return stream_value(next_ == even ? first : second);
  }
  double uniform() { return static_cast<double>(bits() >> 11) * 0x1.0p-53; }
  /// Uniform on [0, n), n ≥ 1, without bias (Lemire 2019, as RandomSequence::below).
  std::uint64_t below(std::uint64_t n) {
    const std::uint64_t threshold = (0 - n) % n;
    for (;;) {
      std::uint64_t low = 0;
      const std::uint64_t high = freqmc::detail::multiply_high(bits(), n, low);
      if (low >= threshold) return high;
    }
  }
  /// The index of the next value, and a return to an earlier one.
  std::uint64_t position() const noexcept { return next_; }
  void seek(std::uint64_t position) noexcept { next_ = position; }

 private:
  std::uint64_t stream_value(std::uint64_t value) noexcept {
    ++next_;
    return value;
  }
  RandomStream stream_;
  std::uint64_t next_ = 0, second_ = 0, cached_ = ~std::uint64_t{0};
};

/// The most cells of Bridson's background grid (cell and point indices are 32-bit).
inline constexpr std::size_t kMaxBridsonCells = std::numeric_limits<std::uint32_t>::max();

/// Cells per axis n = ⌈√Dim / r⌉ of Bridson's background grid for radius r > 0 (side
/// 1/n ≤ r/√Dim, so a cell's diagonal is ≤ r), or 0 when its n^Dim cells would exceed
/// kMaxBridsonCells.
template <int Dim>
std::int64_t bridson_grid(double r) noexcept {
  const double per_axis = std::ceil(std::sqrt(static_cast<double>(Dim)) / r);
  if (!(per_axis <= 0x1.0p32)) return 0;  // also for r so small that √Dim / r is infinite
  const auto n = static_cast<std::size_t>(per_axis);
  std::size_t cells = 1;
  for (int j = 0; j < Dim; ++j) {
    if (cells > kMaxBridsonCells / n) return 0;
    cells *= n;
  }
  return static_cast<std::int64_t>(n);
}

/// Maximal (up to Bridson's k) Poisson-disk set of radius r ∈ (0, 1/2], in the order
/// generated, from the draws of `stream`.
template <int Dim>
std::vector<Coordinates<Dim>> bridson(double r, unsigned k, RandomStream stream) {
  static_assert(Dim == 2 || Dim == 3, "freqmc: Poisson-disk sampling is implemented in 2 and 3 dimensions");
  using Point = Coordinates<Dim>;
  using Cell = std::array<std::int64_t, Dim>;

  const std::int64_t n = bridson_grid<Dim>(r);
  if (n == 0)
    fail("Poisson-disk radius ", r, " is too small: its background grid of ⌈√", Dim, "/r⌉^", Dim,
         " cells would exceed 2^32 − 1 cells");
  std::size_t cells = 1;
  for (int j = 0; j < Dim; ++j) cells *= static_cast<std::size_t>(n);
  // The grid, and at most one point (with its active-list entry) per cell.
  check_allocation(cells, 2 * sizeof(Point) + sizeof(std::uint32_t), "the Poisson-disk background grid and points");

  // Candidates lie within 2r of their parent and can conflict only with points within
  // r of themselves: all such points lie within 3r of the parent, in cells at most
  // ⌈3r·n⌉ apart on each axis whose gap to the parent's cell is below 3r. They are
  // gathered once per parent, row by row (a row: fixed offsets on axes 1 … Dim−1, a
  // span −w … w on axis 0). Both tests have a relative margin of 1e-9 against
  // rounding (an extra cell is harmless).
  const double cell = 1.0 / static_cast<double>(n), r2 = r * r, reach2 = 9.0 * r2 * (1.0 + 1e-9);
  const auto reach = static_cast<std::int64_t>(std::ceil(3.0 * r * static_cast<double>(n) * (1.0 + 1e-9)));
  const auto gap = [&](std::int64_t o) { return static_cast<double>(std::max<std::int64_t>(std::abs(o) - 1, 0)) * cell; };
  struct Row {
    std::array<std::int64_t, Dim> offset;  // offset[0] is the half-width w
  };
  std::vector<Row> rows;
  {
    std::array<std::int64_t, Dim> o;
    o.fill(-reach);
    for (;;) {
      double gap2 = 0.0;
      for (int j = 1; j < Dim; ++j) gap2 = std::fma(gap(o[j]), gap(o[j]), gap2);
      std::int64_t w = -1;
      while (w < reach && std::fma(gap(w + 1), gap(w + 1), gap2) < reach2) ++w;
      if (w >= 0) {
        Row row;
        row.offset = o;
        row.offset[0] = w;
        rows.push_back(row);
      }
      int j = 1;
      while (j < Dim && ++o[j] > reach) o[j++] = -reach;
      if (j == Dim) break;
    }
  }
  std::size_t most = 0;
  for (const Row& row : rows) most += static_cast<std::size_t>(2 * row.offset[0] + 1);
  FREQMC_ASSERT(2 * reach + 1 < 64);  // 3r·n < 3√Dim + 3r ≤ 6.7: a row's bits fit in a word

  // Each cell stores its point's coordinates, or kEmpty in coordinate 0; a bit per
  // cell says which are taken (the gather reads only those).
  constexpr double kEmpty = 1e30;
  Point empty;
  empty.fill(kEmpty);
  std::vector<Point> grid(cells, empty);
  std::vector<std::uint64_t> taken(cells / 64 + 2, 0);
  std::vector<Point> points;
  std::vector<std::uint32_t> active;
  // The parent's neighbours, one array per axis, and the wrapped index of each offset
  // −reach … reach along each axis.
  std::array<std::vector<double>, Dim> near;
  for (auto& axis : near) axis.resize(most);
  std::array<std::vector<std::int64_t>, Dim> wrapped;
  for (auto& axis : wrapped) axis.resize(static_cast<std::size_t>(2 * reach + 1));

  const auto cell_of = [&](const Point& x) {  // the exact ⌊x_j·n⌋ (patterns/detail.hpp)
    Cell c;
    for (int j = 0; j < Dim; ++j) c[j] = static_cast<std::int64_t>(stratum_of(x[j], static_cast<std::size_t>(n)));
    return c;
  };
  const auto flat = [&](const Cell& c) {
    std::size_t f = 0;
    for (int j = Dim - 1; j >= 0; --j) f = f * static_cast<std::size_t>(n) + static_cast<std::size_t>(c[j]);
    return f;
  };
  const auto insert = [&](const Point& x, std::size_t at) {
    grid[at] = x;
    taken[at >> 6] |= std::uint64_t{1} << (at & 63u);
    active.push_back(static_cast<std::uint32_t>(points.size()));
    points.push_back(x);
  };

  PairedDraws random(stream);
  Point first;
  for (int j = 0; j < Dim; ++j) first[j] = random.uniform();
  insert(first, flat(cell_of(first)));

  // Candidates are tried in batches of kLanes, each batch tested against all the
  // neighbours at once (the loop over the lanes vectorizes); the first acceptable one
  // in order is taken and the stream rewound to just after it, so the outcome is
  // that of trying them one by one.
  constexpr int kLanes = 4;
  const double two_r = 2.0 * r;
  const TurnTable turns;
  while (!active.empty()) {
    const auto slot = static_cast<std::size_t>(random.below(active.size()));
    const Point parent = points[active[slot]];

    // Gather the points within reach of the parent.
    const Cell home = cell_of(parent);
    // Whether the neighbourhood stays clear of the seams by at least one cell: then
    // the parent's neighbours and its candidates (within 3r and 2r of it, 2r < 1/2 of
    // a turn) differ by less than 1/2 on every axis, without wrapping.
    bool inside = 4 * reach + 2 < n;
    for (int j = 0; j < Dim; ++j) inside = inside && home[j] - reach >= 1 && home[j] + reach <= n - 2;
    for (int j = 0; j < Dim; ++j) {
      std::int64_t v = home[j] - reach;
      while (v < 0) v += n;
      for (auto& index : wrapped[j]) {
        index = v;
        if (++v == n) v = 0;
      }
    }
    std::size_t count = 0;
    for (const Row& row : rows) {
      std::size_t base = 0;
      for (int j = Dim - 1; j >= 1; --j)
        base = (base + static_cast<std::size_t>(wrapped[j][static_cast<std::size_t>(row.offset[j] + reach)])) *
               static_cast<std::size_t>(n);
      const std::int64_t w = row.offset[0], from = home[0] - w, to = home[0] + w;
      if (from >= 0 && to < n) {
        // The span's bits (at most 2·reach + 1 < 64 of them, in one or two words).
        const std::size_t f0 = base + static_cast<std::size_t>(from);
        const auto length = static_cast<unsigned>(2 * w + 1), shift = static_cast<unsigned>(f0 & 63u);
        std::uint64_t bits = taken[f0 >> 6] >> shift;
        if (shift + length > 64) bits |= taken[(f0 >> 6) + 1] << (64 - shift);
        bits &= length == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << length) - 1;
        for (; bits != 0; bits &= bits - 1) {
          const Point& q = grid[f0 + static_cast<std::size_t>(freqmc::detail::trailing_zeros64(bits))];
          for (int j = 0; j < Dim; ++j) near[j][count] = q[j];
          count += torus_distance2<Dim>(q, parent) < reach2 ? 1 : 0;  // kept when within 3r
        }
      } else {
        for (std::int64_t a = -w; a <= w; ++a) {
          const Point& q = grid[base + static_cast<std::size_t>(wrapped[0][static_cast<std::size_t>(a + reach)])];
          if (q[0] == kEmpty || !(torus_distance2<Dim>(q, parent) < reach2)) continue;
          for (int j = 0; j < Dim; ++j) near[j][count] = q[j];
          ++count;
        }
      }
    }

    bool placed = false;
    for (unsigned batch = 0; batch < k && !placed; batch += kLanes) {
      const int lanes = static_cast<int>(std::min<unsigned>(kLanes, k - batch));
      std::array<std::array<double, kLanes>, Dim> x;
      for (auto& axis : x) axis.fill(kEmpty);
      std::array<std::uint64_t, kLanes> after{};
      for (int l = 0; l < lanes; ++l) {
        // A candidate uniform in the annulus r ≤ |x − parent| ≤ 2r.
        if (Dim == 2) {
          // Polar: radius r·√(1 + 3u) (uniform in area), angle 2πv; 32 bits each.
          const std::uint64_t bits = random.bits();
          const double u = static_cast<double>(bits >> 32) * 0x1.0p-32;
          const double rho = r * std::sqrt(3.0 * u + 1.0);  // 3u + 1 is exact
          const auto cs = turns(static_cast<std::uint32_t>(bits));
          for (int j = 0; j < Dim; ++j) x[j][l] = wrap_step(parent[j], rho, cs[static_cast<std::size_t>(j)]);
        } else {
          // Rejection from the cube [−1, 1)^3 scaled by 2r: 42 bits per axis from
          // two draws, kept when 1/4 ≤ |t|² ≤ 1.
          std::array<double, Dim> t;
          for (;;) {
            const std::uint64_t a = random.bits(), b = random.bits();
            constexpr std::uint64_t kMask = (std::uint64_t{1} << 42) - 1;
            const std::uint64_t field[3] = {a >> 22, ((a << 20) | (b >> 44)) & kMask, (b >> 2) & kMask};
            for (int j = 0; j < Dim; ++j)
              t[j] = (static_cast<double>(field[j]) - 0x1.0p41) * 0x1.0p-41;  // exact
            double norm2 = t[Dim - 1] * t[Dim - 1];
            for (int j = Dim - 2; j >= 0; --j) norm2 = std::fma(t[j], t[j], norm2);
            if (norm2 >= 0.25 && norm2 <= 1.0) break;
          }
          for (int j = 0; j < Dim; ++j) x[j][l] = wrap_step(parent[j], two_r, t[j]);
        }
        after[static_cast<std::size_t>(l)] = random.position();
      }
      // hit[l] ≠ 0 when a neighbour lies closer than r to candidate l (the same
      // expression as torus_distance2).
      std::array<std::int64_t, kLanes> hit{};
      if (inside) {
        // No seam within reach: every gap |a − b| is below 1/2, torus_gap(a, b) is
        // |a − b|, and its square that of a − b (the same bits, fewer operations).
        for (std::size_t q = 0; q < count; ++q) {
          std::array<double, Dim> y;
          for (int j = 0; j < Dim; ++j) y[j] = near[j][q];
          for (int l = 0; l < kLanes; ++l) {
            double d = x[Dim - 1][l] - y[Dim - 1];
            double sum = d * d;
            for (int j = Dim - 2; j >= 0; --j) {
              d = x[j][l] - y[j];
              sum = std::fma(d, d, sum);
            }
            hit[static_cast<std::size_t>(l)] |= sum < r2 ? 1 : 0;
          }
        }
      } else {
        for (std::size_t q = 0; q < count; ++q) {
          std::array<double, Dim> y;
          for (int j = 0; j < Dim; ++j) y[j] = near[j][q];
          for (int l = 0; l < kLanes; ++l) {
            double d = torus_gap(x[Dim - 1][l], y[Dim - 1]);
            double sum = d * d;
            for (int j = Dim - 2; j >= 0; --j) {
              d = torus_gap(x[j][l], y[j]);
              sum = std::fma(d, d, sum);
            }
            hit[static_cast<std::size_t>(l)] |= sum < r2 ? 1 : 0;
          }
        }
      }
      for (int l = 0; l < lanes && !placed; ++l) {
        if (hit[static_cast<std::size_t>(l)] != 0) continue;
        Point candidate;
        for (int j = 0; j < Dim; ++j) candidate[j] = x[j][l];
        // Refused too when its own cell is taken (a cell holds one point).
        const std::size_t at = flat(cell_of(candidate));
        if (grid[at][0] != kEmpty) continue;
        insert(candidate, at);
        random.seek(after[static_cast<std::size_t>(l)]);
        placed = true;
      }
    }
    if (!placed) {
      active[slot] = active.back();
      active.pop_back();
    }
  }
  return points;
}

/// Measured count constants of Bridson's sets with k = 30: about C_Dim / r^Dim points.
template <int Dim>
constexpr double kBridsonDensity = Dim == 2 ? 0.6150 : 0.5755;

// ---------------------------------------------------------------------------------
// Best-candidate sampling, candidates that cannot win left undrawn.

/// Binomial(n, a/A), 0 ≤ a ≤ A, A ≥ 1, by inversion from one uniform; the
/// probabilities by products only, (1 − p)^n by squaring. p > 1/2 is drawn as the
/// complement, and means above 16 are split into halves (a sum of independent
/// binomials with the same p), so that (1 − p)^n ≥ 2^-32 never underflows.
template <class Random>
std::uint64_t binomial(std::uint64_t n, std::uint64_t a, std::uint64_t A, Random& random) {
  if (n == 0 || a == 0) return 0;
  if (a >= A) return n;
  if (2 * a > A) return n - binomial(n, A - a, A, random);
  if (n / 16 > A / a) {  // mean n·a/A above 16
    const std::uint64_t half = n / 2;
    const std::uint64_t first = binomial(half, a, A, random);
    return first + binomial(n - half, a, A, random);
  }
  const double q = static_cast<double>(A - a) / static_cast<double>(A);
  const double ratio = static_cast<double>(a) / static_cast<double>(A - a);  // p/(1 − p)
  double p0 = 1.0, base = q;
  for (std::uint64_t e = n; e != 0; e >>= 1) {
    if ((e & 1u) != 0) p0 *= base;
    base *= base;
  }
  const double u = random.uniform();
  std::uint64_t k = 0;
  double p = p0, cdf = p0;
  while (u >= cdf && k < n) {
    p = p * (static_cast<double>(n - k) * ratio) / static_cast<double>(k + 1);
    cdf = cdf + p;
    ++k;
  }
  return k;
}

/// The state of a best-candidate construction.
///
/// Points live in a bucket grid (about one point per bucket) for nearest-neighbour
/// queries. A finer bound grid of g × g cells keeps, per cell c, a valid upper bound
/// U_c on max_{x∈c} D(x), D(x) being the toroidal distance from x to the nearest
/// point, and some point near the cell's centre (D(x) ≤ the distance to it: a quick
/// rejection). D only decreases as points are added, so a bound stays valid; near a
/// new point p it becomes min(U_c, distance from p to the cell's farthest corner), and
/// the cell is marked loose until branch and bound over sub-squares tightens it
/// (lazily, when its bound matters).
///
/// Cells are grouped into bins by their bound (the top bits of its IEEE
/// representation, monotonic in the value: bins 2^-10 wide, relatively). For point i
/// the m·i candidates are distributed over the cells by their multinomial law, bin by
/// bin from the highest: the count in a bin's cells is binomial given the candidates
/// not yet placed, and each such candidate lies in a cell of the bin chosen uniformly
/// (equal areas), uniformly in it. Bins whose bounds lie below the best candidate so
/// far cannot hold the winner and are never drawn: the cost of a point is that of the
/// bins above the best and of the candidates falling in them.
class BestCandidateBuilder {
 public:
  using Point = Coordinates<2>;

  BestCandidateBuilder(std::uint64_t per_point, RandomStream stream) : m_(per_point), random_(stream) {}

  /// Appends points until there are `count`.
  void grow_to(std::size_t count) {
    points_.reserve(count);
    next_.reserve(count);
    if (points_.empty() && count > 0) {
      const double x = random_.uniform(), y = random_.uniform();
      points_.push_back({x, y});
      next_.push_back(kNone);
    }
    while (points_.size() < count) add_point();
  }

  const std::vector<Point>& points() const noexcept { return points_; }

 private:
  static constexpr std::uint32_t kNone = 0;  // bucket lists hold index + 1
  /// Buckets: gb × gb, gb the least power of two with gb² ≥ i; bound cells: g = 4·gb
  /// per axis, 16 to 64 per point.
  static constexpr std::size_t kCellsPerBucketAxis = 4;
  /// Branch and bound stops when the bound is within kTightness·(cell half-diagonal)
  /// of the largest D found, or after kMaxSplits splits (the bound is valid anyway).
  static constexpr double kTightness = 1.0 / 16.0;
  static constexpr int kMaxSplits = 32;
  /// A relative margin on every bound against rounding.
  static constexpr double kMargin = 1.0 + 0x1.0p-40;
  /// Bins: a bound's IEEE bits shifted right by kBinShift (10 mantissa bits kept),
  /// counted from those of 2^-40 (smaller bounds share bin 0); bounds ≥ 2 share the top
  /// bin.
  static constexpr int kBinShift = 42;
  static constexpr std::uint64_t kLowKey = std::uint64_t{0x3D70000000000000} >> kBinShift;   // 2^-40
  static constexpr std::uint64_t kHighKey = std::uint64_t{0x4000000000000000} >> kBinShift;  // 2
  static constexpr std::size_t kBins = static_cast<std::size_t>(kHighKey - kLowKey) + 1;

  static std::size_t bin_of(double bound) noexcept {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &bound, sizeof bits);
    const std::uint64_t key = bits >> kBinShift;
    return key <= kLowKey ? 0 : static_cast<std::size_t>(std::min(key, kHighKey) - kLowKey);
  }
  /// The smallest bound of bin b ≥ 1.
  static double bin_floor(std::size_t b) noexcept {
    const std::uint64_t bits = (kLowKey + b) << kBinShift;
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  /// Every bound in bin b is below this.
  static double bin_ceiling(std::size_t b) noexcept {
    return b + 1 < kBins ? bin_floor(b + 1) : std::numeric_limits<double>::infinity();
  }

  // --- the bucket grid -----------------------------------------------------------
  std::int64_t bucket_axis(double v) const noexcept { return static_cast<std::int64_t>(stratum_of(v, gb_)); }
  std::size_t bucket(std::int64_t x, std::int64_t y) const noexcept {
    const auto mask = static_cast<std::int64_t>(gb_ - 1);
    return static_cast<std::size_t>((y & mask) * static_cast<std::int64_t>(gb_) + (x & mask));
  }
  void add_to_bucket(std::size_t p) {
    const std::size_t b = bucket(bucket_axis(points_[p][0]), bucket_axis(points_[p][1]));
    next_[p] = head_[b];
    head_[b] = static_cast<std::uint32_t>(p + 1);
  }
  /// The squared distance d2 from q to its nearest point and that point's index, by
  /// rings of buckets, starting from an upper bound d2 (a distance to point `who`);
  /// returns early, with some value ≤ floor2, once d2 ≤ floor2.
  double nearest2(const Point& q, double d2, std::uint32_t& who, double floor2) const {
    const auto gd = static_cast<double>(gb_);
    const std::int64_t cx = bucket_axis(q[0]), cy = bucket_axis(q[1]);
    for (std::int64_t ring = 0;; ++ring) {
      if (ring > 0) {
        const double gap = static_cast<double>(ring - 1) / gd;
        if (gap * gap >= d2 || static_cast<std::size_t>(2 * ring - 1) >= gb_) break;
      }
      for (std::int64_t dy = -ring; dy <= ring; ++dy) {
        const std::int64_t step = (dy == -ring || dy == ring) ? 1 : std::max<std::int64_t>(2 * ring, 1);
        for (std::int64_t dx = -ring; dx <= ring; dx += step)
          for (std::uint32_t p = head_[bucket(cx + dx, cy + dy)]; p != kNone; p = next_[p - 1]) {
            const double e = torus_distance2<2>(q, points_[p - 1]);
            if (e < d2) {
              d2 = e;
              who = p - 1;
            }
          }
      }
      if (d2 <= floor2) return d2;
    }
    return d2;
  }
  /// The points within `radius` of q, into local_x/y_ (with a relative margin).
  void gather(const Point& q, double radius) {
    local_x_.clear();
    local_y_.clear();
    const double reach = radius * kMargin, reach2 = reach * reach;
    const auto w = static_cast<std::int64_t>(std::ceil(reach * static_cast<double>(gb_))) + 1;
    const auto scan = [&](std::size_t b) {
      for (std::uint32_t p = head_[b]; p != kNone; p = next_[p - 1]) {
        if (torus_distance2<2>(q, points_[p - 1]) > reach2) continue;
        local_x_.push_back(points_[p - 1][0]);
        local_y_.push_back(points_[p - 1][1]);
      }
    };
    if (static_cast<std::size_t>(2 * w + 1) >= gb_) {
      for (std::size_t b = 0; b < gb_ * gb_; ++b) scan(b);
    } else {
      const std::int64_t cx = bucket_axis(q[0]), cy = bucket_axis(q[1]);
      for (std::int64_t dy = -w; dy <= w; ++dy)
        for (std::int64_t dx = -w; dx <= w; ++dx) scan(bucket(cx + dx, cy + dy));
    }
  }
  /// Squared distance from q to the nearest gathered point (the loop vectorizes).
  double local_nearest2(const Point& q) const noexcept {
    double d2 = std::numeric_limits<double>::infinity();
    const std::size_t count = local_x_.size();
    for (std::size_t p = 0; p < count; ++p) {
      const double dy = torus_gap(q[1], local_y_[p]), dx = torus_gap(q[0], local_x_[p]);
      d2 = std::min(d2, std::fma(dx, dx, dy * dy));
    }
    return d2;
  }

  // --- the bound grid and its bins -----------------------------------------------
  Point centre(std::size_t c) const noexcept {
    const auto gd = static_cast<double>(g_);
    return {(static_cast<double>(c % g_) + 0.5) / gd, (static_cast<double>(c / g_) + 0.5) / gd};
  }
  void bin_insert(std::size_t c) {
    const std::size_t b = bin_of(bound_[c]);
    bin_[c] = static_cast<std::uint32_t>(b);
    slot_[c] = static_cast<std::uint32_t>(bins_[b].size());
    bins_[b].push_back(static_cast<std::uint32_t>(c));
    filled_[b >> 6] |= std::uint64_t{1} << (b & 63u);
  }
  void bin_remove(std::size_t c) {
    std::vector<std::uint32_t>& list = bins_[bin_[c]];
    const std::uint32_t moved = list.back();
    list[slot_[c]] = moved;
    slot_[moved] = slot_[c];
    list.pop_back();
    if (list.empty()) filled_[bin_[c] >> 6] &= ~(std::uint64_t{1} << (bin_[c] & 63u));
  }
  /// Lowers the bound of cell c (a larger value is ignored: both are valid).
  void lower_bound(std::size_t c, double bound) {
    if (!(bound < bound_[c])) return;
    const bool moves = bin_of(bound) != bin_[c];
    if (moves) bin_remove(c);
    bound_[c] = bound;
    if (moves) {
      bin_insert(c);
      if (loose_[c] != 0) loose_in_[bin_[c]].push_back(static_cast<std::uint32_t>(c));
    }
  }
  /// Marks cell c loose (its bound may be far above the maximum of D).
  void loosen(std::size_t c) {
    if (loose_[c] != 0) return;
    loose_[c] = 1;
    loose_in_[bin_[c]].push_back(static_cast<std::uint32_t>(c));
  }
  /// The highest non-empty bin ≤ b into b; false when there is none.
  bool highest_bin(std::size_t& b) const noexcept {
    std::size_t word = b >> 6;
    std::uint64_t bits = filled_[word];
    if ((b & 63u) != 63u) bits &= (std::uint64_t{2} << (b & 63u)) - 1;
    for (;;) {
      if (bits != 0) {
        b = word * 64 + 63 - static_cast<std::size_t>(freqmc::detail::leading_zeros64(bits));
        return true;
      }
      if (word == 0) return false;
      bits = filled_[--word];
    }
  }

  /// Tightens cell c's bound by branch and bound: a sub-square of centre x and
  /// half-side a has D ≤ D(x) + a√2 (D is 1-Lipschitz); the largest such bound is
  /// split until it exceeds the largest D(x) found by at most kTightness of the cell's
  /// half-diagonal. The gathered points include the nearest of every x in the cell,
  /// which lies within U_c of x.
  void tighten(std::size_t c) {
    const Point o = centre(c);
    gather(o, bound_[c] + half_diagonal_);
    squares_.clear();
    double found = std::sqrt(local_nearest2(o));
    squares_.push_back({(found + half_diagonal_) * kMargin, o[0], o[1], 0.5 / static_cast<double>(g_)});
    const double slack = kTightness * half_diagonal_;
    for (int split = 0;; ++split) {
      std::size_t top = 0;
      for (std::size_t s = 1; s < squares_.size(); ++s)
        if (squares_[s].upper > squares_[top].upper) top = s;
      const Square square = squares_[top];
      if (square.upper <= found + slack || split == kMaxSplits) {
        loose_[c] = 0;
        lower_bound(c, square.upper);
        return;
      }
      squares_[top] = squares_.back();
      squares_.pop_back();
      const double half = 0.5 * square.half, reach = half * std::sqrt(2.0);
      for (int corner = 0; corner < 4; ++corner) {
        // Sub-square centres stay inside the cell: in [0, 1), without wrapping.
        const Point q = {(corner & 1) != 0 ? square.x + half : square.x - half,
                         (corner & 2) != 0 ? square.y + half : square.y - half};
        const double d = std::sqrt(local_nearest2(q));
        found = std::max(found, d);
        squares_.push_back({(d + reach) * kMargin, q[0], q[1], half});
      }
    }
  }

  /// Grids for i points: buckets (gb² ≥ i) and g = 4·gb bound cells per axis, with the
  /// cheap bounds D(centre) + half-diagonal, all loose.
  void rebuild(std::size_t i) {
    gb_ = 1;
    while (gb_ * gb_ < i) gb_ *= 2;
    g_ = kCellsPerBucketAxis * gb_;
    const std::size_t cells = g_ * g_;
    check_allocation(cells, sizeof(double) + 4 * sizeof(std::uint32_t) + 1, "the best-candidate bound grid");
    head_.assign(gb_ * gb_, kNone);
    for (std::size_t p = 0; p < points_.size(); ++p) add_to_bucket(p);
    half_diagonal_ = std::sqrt(0.5) / static_cast<double>(g_);
    bound_.assign(cells, 0.0);
    nearest_.assign(cells, 0);
    loose_.assign(cells, 1);
    bin_.assign(cells, 0);
    slot_.assign(cells, 0);
    bins_.assign(kBins, {});
    loose_in_.assign(kBins, {});
    filled_.assign(kBins / 64 + 1, 0);
    for (std::size_t c = 0; c < cells; ++c) {
      const Point o = centre(c);
      std::uint32_t who = 0;
      const double d2 = nearest2(o, torus_distance2<2>(o, points_[0]), who, -1.0);
      nearest_[c] = who;
      bound_[c] = (std::sqrt(d2) + half_diagonal_) * kMargin;
      bin_insert(c);
      loose_in_[bin_[c]].push_back(static_cast<std::uint32_t>(c));
    }
  }

  /// Point i = points_.size(): the best of m·i candidates.
  void add_point() {
    const std::size_t i = points_.size();
    if (gb_ * gb_ < i) rebuild(i);

    std::uint64_t left = m_ * static_cast<std::uint64_t>(i), cells_left = static_cast<std::uint64_t>(g_) * g_;
    double best2 = -1.0, best = -1.0;
    Point winner{0.0, 0.0};
    for (std::size_t b = kBins - 1; left > 0 && highest_bin(b); --b) {
      if (bin_ceiling(b) <= best) break;  // no bound below can beat the best
      // Tighten the bin's loose cells first: they may move to lower bins.
      if (!loose_in_[b].empty()) {
        pending_.swap(loose_in_[b]);
        for (const std::uint32_t c : pending_)
          if (loose_[c] != 0 && bin_[c] == b) tighten(c);
        pending_.clear();
      }
      const std::vector<std::uint32_t>& cells = bins_[b];
      const auto size = static_cast<std::uint64_t>(cells.size());
      if (size > 0) {
        const std::uint64_t here = binomial(left, size, cells_left, random_);
        left -= here;
        cells_left -= size;
        for (std::uint64_t a = 0; a < here; ++a) {
          const std::uint32_t c = cells[static_cast<std::size_t>(random_.below(size))];
          if (bound_[c] <= best) continue;  // this candidate cannot win: no need to place it
          // Uniform in the cell: 32 bits per axis from one 64-bit draw.
          const std::uint64_t bits = random_.bits();
          const Point q = {
              inside_stratum(c % g_, static_cast<double>(bits >> 32) * 0x1.0p-32, g_),
              inside_stratum(c / g_, static_cast<double>(bits & 0xFFFFFFFFu) * 0x1.0p-32, g_)};
          std::uint32_t who = nearest_[c];
          double d2 = torus_distance2<2>(q, points_[who]);
          if (d2 <= best2) continue;
          d2 = nearest2(q, d2, who, best2);
          if (d2 > best2) {
            best2 = d2;
            best = std::sqrt(d2);
            winner = q;
          }
        }
      }
      if (b == 0) break;
    }
    insert(winner);
  }

  /// Adds the winner: to its bucket; and for every cell it may now be nearest to (at
  /// distance below the cell's bound): the bound min(U_c, distance to the farthest
  /// corner), the point near the centre, the loose mark.
  void insert(const Point& winner) {
    const std::size_t i = points_.size();
    points_.push_back(winner);
    next_.push_back(kNone);
    add_to_bucket(i);
    std::size_t top = kBins - 1;
    const double highest = highest_bin(top) ? std::min(bin_ceiling(top), 1.0) : 1.0;
    const auto gd = static_cast<double>(g_);
    const double half = 0.5 / gd;
    const auto window = static_cast<std::int64_t>(std::ceil(highest * gd)) + 1;
    const auto mask = static_cast<std::int64_t>(g_ - 1);
    const auto wx = static_cast<std::int64_t>(stratum_of(winner[0], g_));
    const auto wy = static_cast<std::int64_t>(stratum_of(winner[1], g_));
    const auto touch = [&](std::size_t c) {
      const Point o = centre(c);
      const double ax = torus_gap(o[0], winner[0]), ay = torus_gap(o[1], winner[1]);
      const double nx = std::max(ax - half, 0.0), ny = std::max(ay - half, 0.0);  // nearest point of the cell
      if (!(std::fma(nx, nx, ny * ny) < bound_[c] * bound_[c] * kMargin)) return;
      if (std::fma(ax, ax, ay * ay) < torus_distance2<2>(o, points_[nearest_[c]])) nearest_[c] = static_cast<std::uint32_t>(i);
      loosen(c);
      const double fx = ax + half, fy = ay + half;  // the farthest corner (an upper bound on the torus)
      lower_bound(c, std::sqrt(std::fma(fx, fx, fy * fy)) * kMargin);
    };
    if (static_cast<std::size_t>(2 * window + 1) >= g_) {
      for (std::size_t c = 0; c < g_ * g_; ++c) touch(c);
    } else {
      for (std::int64_t dy = -window; dy <= window; ++dy)
        for (std::int64_t dx = -window; dx <= window; ++dx)
          touch(static_cast<std::size_t>(((wy + dy) & mask) * static_cast<std::int64_t>(g_) + ((wx + dx) & mask)));
    }
  }

  struct Square {
    double upper, x, y, half;
  };

  std::uint64_t m_;
  PairedDraws random_;
  std::vector<Point> points_;
  std::vector<std::uint32_t> next_, head_;  // buckets: first / next point index + 1
  std::size_t gb_ = 0, g_ = 0;
  double half_diagonal_ = 0.0;
  std::vector<double> bound_;
  std::vector<std::uint32_t> nearest_, bin_, slot_;
  std::vector<std::uint8_t> loose_;
  std::vector<std::vector<std::uint32_t>> bins_, loose_in_;  // cells by bin; loose ones (some stale)
  std::vector<std::uint32_t> pending_;
  std::vector<std::uint64_t> filled_;
  std::vector<double> local_x_, local_y_;
  std::vector<Square> squares_;
};

template <int Dim>
PointMatrix<Dim> to_matrix(const std::vector<Coordinates<Dim>>& points, std::size_t count) {
  PointMatrix<Dim> m(Dim, static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i)
    for (int j = 0; j < Dim; ++j) m(j, static_cast<Eigen::Index>(i)) = points[i][j];
  return m;
}

}  // namespace blue_noise_detail

/// A Poisson-disk pattern with the radius that made it.
template <int Dim>
struct PoissonDiskSample {
  SamplingPattern<Dim> pattern;
  /// The exclusion radius used: every pair of points is at toroidal distance ≥ radius.
  double radius;
  /// The size of Bridson's (maximal) set before thinning to the requested N.
  std::size_t maximal_size;
};

/// Poisson-disk sampling on the torus [0,1)^Dim by Bridson's method (Dim = 2 or 3):
/// points at toroidal distance ≥ r from each other, with (almost surely) no empty
/// disk of radius 2r. `PoissonDisk<2>{seed}` chooses r from N (see the header
/// comment); `PoissonDisk<2>::with_radius(r, seed)` fixes it, and then `maximal()` is
/// Bridson's whole set while `(N, realization)` thins it to N points (and refuses an N
/// above its size). `sample()` also reports the radius used. Realization q of seed s
/// draws from stream (s, q, 0) (Bridson) and (s, q, 1) (thinning to N); should the
/// target-N rule draw again, attempt a ≥ 1 draws from stream (s, q, 1 + a) (the same
/// draws at a smaller radius would repeat the same geometry, scaled).
template <int Dim>
struct PoissonDisk {
  static_assert(Dim == 2 || Dim == 3, "freqmc: Poisson-disk sampling is implemented in 2 and 3 dimensions");
  static constexpr int dimension = Dim;
  std::uint64_t seed = 0;
  /// The exclusion radius r ∈ (0, 1/2]; 0 chooses it from N.
  double radius = 0.0;
  /// Bridson's k: candidates tried around an active point before it retires, 1 to
  /// max_candidates.
  unsigned candidates = 30;

  /// The largest k: a point is then missed with probability below (1 − 0.149)^1024 <
  /// 10^-71 (header comment), and each active point costs up to k candidates.
  static constexpr unsigned max_candidates = 1024;
  /// The largest N of the target-N rule: its background grid (about 3.3·N cells in
  /// 2-D, 9·N in 3-D) then keeps below 2^32 cells.
  static constexpr std::size_t max_size = std::size_t{1} << 28;

  /// The relative radius ρ = r / r_pack(N) of the target-N rule at large N, where
  /// r_pack(N) is the densest packing's spacing, (2/(√3 N))^{1/2} or (√2/N)^{1/3}.
  static double relative_radius() { return blue_noise_detail::root<Dim>(blue_noise_detail::kBridsonDensity<Dim> / blue_noise_detail::densest_packing<Dim>()); }

  /// r_pack(N) = (2/(√3 N))^{1/2} (2-D) or (√2/N)^{1/3} (3-D): the spacing of N points
  /// in the densest packing of the unit torus.
  static double packing_radius(std::size_t N) {
    freqmc::detail::check_size(N);
    return blue_noise_detail::root<Dim>(blue_noise_detail::densest_packing<Dim>() / static_cast<double>(N));
  }

  /// A generator with a fixed radius r ∈ (0, 1/2].
  static PoissonDisk with_radius(double r, std::uint64_t seed = 0) {
    check_radius(r);
    PoissonDisk g;
    g.seed = seed;
    g.radius = r;
    return g;
  }

  /// The radius the target-N rule tries first: a Bridson set (k = 30) of that radius
  /// has about N + 0.6√N + 1 points.
  static double radius_for(std::size_t N) {
    freqmc::detail::check_size(N);
    return std::min(0.5, blue_noise_detail::root<Dim>(blue_noise_detail::kBridsonDensity<Dim> / target_count(N)));
  }

  /// Bridson's whole set for the fixed radius (its size is random).
  PoissonDiskSample<Dim> maximal(std::uint64_t realization = 0) const {
    if (radius == 0.0) freqmc::detail::fail("PoissonDisk::maximal needs a fixed radius (use PoissonDisk::with_radius)");
    check_radius(radius);
    check_candidates();
    const auto points = blue_noise_detail::bridson<Dim>(radius, candidates, stream(realization, 0));
    return {SamplingPattern<Dim>(blue_noise_detail::to_matrix<Dim>(points, points.size())), radius, points.size()};
  }

  /// Exactly N points, with the radius used.
  PoissonDiskSample<Dim> sample(std::size_t N, std::uint64_t realization = 0) const {
    freqmc::detail::check_size(N);
    check_candidates();
    if (radius == 0.0 && N > max_size)
      freqmc::detail::fail("Poisson-disk sampling chooses its radius for N ≤ 2^28 points; N = ", N);
    freqmc::detail::check_allocation(N, 2 * Dim * sizeof(double), "a Poisson-disk pattern");
    double r = radius;
    std::vector<blue_noise_detail::Coordinates<Dim>> points;
    if (r != 0.0) {
      check_radius(r);
      points = blue_noise_detail::bridson<Dim>(r, candidates, stream(realization, 0));
      if (points.size() < N)
        freqmc::detail::fail("Poisson-disk sampling with radius ", r, " gave ", points.size(),
                             " points, fewer than the N = ", N, " asked (use a smaller radius, or radius 0 to choose it from N)");
    } else {
      r = radius_for(N);
      const double target = target_count(N);
      int short_sets = 0;  // attempts that gave fewer than a quarter of the target
      for (int attempt = 0;; ++attempt) {
        if (blue_noise_detail::bridson_grid<Dim>(r) == 0)
          freqmc::detail::fail("Poisson-disk sampling could not reach N = ", N, " points with k = ", candidates,
                               " candidates: the radius it needs, ", r, ", has a background grid above 2^32 − 1 cells");
        points = blue_noise_detail::bridson<Dim>(
            r, candidates, stream(realization, attempt == 0 ? 0 : 1 + static_cast<std::uint32_t>(attempt)));
        if (points.size() >= N) break;
        // With few candidates Bridson's front dies out after a number of points that
        // does not grow as r shrinks (about 40 in 2-D at k = 1): N cannot be reached.
        if (static_cast<double>(points.size()) < 0.25 * target && ++short_sets > 2)
          freqmc::detail::fail("Poisson-disk sampling cannot reach N = ", N, " points with k = ", candidates,
                               " candidates: its sets stop growing (", points.size(), " points at radius ", r,
                               "); use more candidates");
        if (attempt == 64)
          freqmc::detail::fail("Poisson-disk sampling could not reach N = ", N, " points in 64 attempts (k = ", candidates,
                               " candidates)");
        // The count scales as r^−Dim: aim again at the target, 1 % lower still, but
        // let the count grow at most 4-fold per attempt (a short set says little about
        // the radius, and a jump would blow up the grid).
        const double ratio = std::max(static_cast<double>(points.size()) / target, 0.25);
        r *= 0.99 * blue_noise_detail::root<Dim>(ratio);
      }
    }
    const std::size_t maximal = points.size();
    // Remove maximal − N points chosen uniformly (a partial Fisher–Yates shuffle of
    // the indices), keep the rest in the order generated.
    if (maximal > N) {
      std::vector<std::uint32_t> index(maximal);
      for (std::size_t i = 0; i < maximal; ++i) index[i] = static_cast<std::uint32_t>(i);
      RandomSequence thin(stream(realization, 1));
      std::vector<char> removed(maximal, 0);
      for (std::size_t e = 0; e < maximal - N; ++e) {
        const std::size_t pick = e + static_cast<std::size_t>(thin.below(maximal - e));
        std::swap(index[e], index[pick]);
        removed[index[e]] = 1;
      }
      std::size_t kept = 0;
      for (std::size_t i = 0; i < maximal; ++i)
        if (!removed[i]) points[kept++] = points[i];
      points.resize(N);
    }
    return {SamplingPattern<Dim>(blue_noise_detail::to_matrix<Dim>(points, N)), r, maximal};
  }

  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t realization = 0) const {
    return sample(N, realization).pattern;
  }

 private:
  /// The count a maximal set should reach for N: N + 0.6√N + 1, about 2 standard
  /// deviations of the count (0.27√N, measured) above N (fma: no contraction can
  /// change it).
  static double target_count(std::size_t N) {
    const double n = static_cast<double>(N);
    return std::fma(0.6, std::sqrt(n), n + 1.0);
  }
  static void check_radius(double r) {
    if (!(r > 0.0)) freqmc::detail::fail("Poisson-disk radius ", r, " must be positive");
    // Beyond 1/2 (the torus's injectivity radius) a disk overlaps itself across the
    // torus: at most a handful of points, and the annulus [r, 2r] wraps over itself.
    if (!(r <= 0.5)) freqmc::detail::fail("Poisson-disk radius ", r, " is too large: it must be at most 1/2 on the unit torus");
  }
  void check_candidates() const {
    if (candidates == 0 || candidates > max_candidates)
      freqmc::detail::fail("Poisson-disk sampling tries k = 1 to ", max_candidates,
                           " candidates per active point; candidates = ", candidates);
  }
  RandomStream stream(std::uint64_t realization, std::uint32_t which) const {
    return RandomStream(seed, realization, which, StreamDomain::pattern);
  }
};

/// Mitchell's best-candidate sampling on the 2-D torus: point 0 uniform, point i the
/// farthest (toroidally) from points 0 … i−1 among m·i uniform candidates.
/// Progressive: the first M points of a pattern of N are the pattern of M. Realization
/// r of seed s draws from stream (s, r, 0).
template <int Dim = 2>
struct BestCandidate {
  static_assert(Dim == 2, "freqmc: best-candidate sampling is implemented in 2 dimensions");
  static constexpr int dimension = Dim;
  std::uint64_t seed = 0;
  /// m: candidates per point already placed (point i is the best of m·i). Mitchell's
  /// rule makes the number of candidates grow with the number of points, so that the
  /// pattern keeps its quality as it grows. The default m = 1 (as many candidates as
  /// points) gives a minimum distance ≈ 0.72 r_pack at N = 4096 (r_pack the densest
  /// packing's spacing, (2/(√3 N))^{1/2}); a larger m raises it a little (mean 0.61 →
  /// 0.68 r_pack at N = 40 for m = 1 → 4), at a cost growing with m.
  unsigned candidates_per_point = 1;

  /// The largest N: the cell indices are 32-bit.
  static constexpr std::size_t max_size = std::size_t{1} << 28;
  /// The largest m: point i draws up to m·i candidates (those that can win), so the cost
  /// grows with m; Mitchell's rule needs a few.
  static constexpr unsigned max_candidates_per_point = 1024;

  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t realization = 0) const {
    freqmc::detail::check_size(N);
    if (candidates_per_point == 0 || candidates_per_point > max_candidates_per_point)
      freqmc::detail::fail("best-candidate sampling draws m = 1 to ", max_candidates_per_point,
                           " candidates per point placed; candidates_per_point = ", candidates_per_point);
    if (N > max_size) freqmc::detail::fail("best-candidate sampling supports N ≤ 2^28 points; N = ", N);
    // At most 64 cells of 29 bytes per point (16 per point, up to 4 times more right
    // after the grid grows), and the point itself.
    freqmc::detail::check_allocation(N, 64 * 29 + 24, "a best-candidate pattern");
    blue_noise_detail::BestCandidateBuilder builder(candidates_per_point, RandomStream(seed, realization, 0, StreamDomain::pattern));
    builder.grow_to(N);
    return SamplingPattern<Dim>(blue_noise_detail::to_matrix<2>(builder.points(), N));
  }
};

}  // namespace patterns
}  // namespace freqmc
