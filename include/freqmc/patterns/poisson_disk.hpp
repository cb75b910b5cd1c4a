// SPDX-License-Identifier: MIT
// freqmc/patterns/poisson_disk.hpp — Poisson-disk sampling on the torus by Bridson's
// method (R. Bridson, "Fast Poisson disk sampling in arbitrary dimensions", SIGGRAPH
// 2007 sketches); what it shares with best candidate is in torus_points.hpp.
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
// (detail::torus_distance2 is the same expression). Bridson's set is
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
#include "freqmc/core/phase.hpp"
#include "freqmc/patterns/torus_points.hpp"

namespace freqmc {
namespace detail {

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
  using Cell = std::array<std::int64_t, std::size_t{Dim}>;

  const std::int64_t n = bridson_grid<Dim>(r);
  if (n == 0)
    fail("Poisson-disk radius ", r, " is too small: its background grid of ⌈√", Dim, "/r⌉^", Dim,
         " cells would exceed 2^32 − 1 cells");
  std::size_t cells = 1;
  for (std::size_t j = 0; j < Dim; ++j) cells *= static_cast<std::size_t>(n);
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
    std::array<std::int64_t, std::size_t{Dim}> offset;  // offset[0] is the half-width w
  };
  std::vector<Row> rows;
  {
    std::array<std::int64_t, std::size_t{Dim}> o;
    o.fill(-reach);
    for (;;) {
      double gap2 = 0.0;
      for (std::size_t j = 1; j < Dim; ++j) gap2 = std::fma(gap(o[j]), gap(o[j]), gap2);
      std::int64_t w = -1;
      while (w < reach && std::fma(gap(w + 1), gap(w + 1), gap2) < reach2) ++w;
      if (w >= 0) {
        Row row;
        row.offset = o;
        row.offset[0] = w;
        rows.push_back(row);
      }
      std::size_t j = 1;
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
  std::array<std::vector<double>, std::size_t{Dim}> near;
  for (auto& axis : near) axis.resize(most);
  std::array<std::vector<std::int64_t>, std::size_t{Dim}> wrapped;
  for (auto& axis : wrapped) axis.resize(static_cast<std::size_t>(2 * reach + 1));

  const auto cell_of = [&](const Point& x) {  // the exact ⌊x_j·n⌋ (patterns/detail.hpp)
    Cell c;
    for (std::size_t j = 0; j < Dim; ++j)
      c[j] = static_cast<std::int64_t>(stratum_of(x[j], static_cast<std::size_t>(n)));
    return c;
  };
  const auto flat = [&](const Cell& c) {
    std::size_t f = 0;
    for (std::size_t j = Dim; j-- > 0;) f = f * static_cast<std::size_t>(n) + static_cast<std::size_t>(c[j]);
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
  for (std::size_t j = 0; j < Dim; ++j) first[j] = random.uniform();
  insert(first, flat(cell_of(first)));

  // Candidates are tried in batches of kLanes, each batch tested against all the
  // neighbours at once (the loop over the lanes vectorizes); the first acceptable one
  // in order is taken and the stream rewound to just after it, so the outcome is
  // that of trying them one by one.
  constexpr unsigned kLanes = 4;
  const double two_r = 2.0 * r;
  const FixedTurnTable turns;
  while (!active.empty()) {
    const auto slot = static_cast<std::size_t>(random.below(active.size()));
    const Point parent = points[active[slot]];

    // Gather the points within reach of the parent.
    const Cell home = cell_of(parent);
    // Whether the neighbourhood stays clear of the seams by at least one cell: then
    // the parent's neighbours and its candidates (within 3r and 2r of it, 2r < 1/2 of
    // a turn) differ by less than 1/2 on every axis, without wrapping.
    bool inside = 4 * reach + 2 < n;
    for (std::size_t j = 0; j < Dim; ++j) inside = inside && home[j] - reach >= 1 && home[j] + reach <= n - 2;
    for (std::size_t j = 0; j < Dim; ++j) {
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
      for (std::size_t j = Dim - 1; j >= 1; --j)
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
          const Point& q = grid[f0 + static_cast<std::size_t>(detail::trailing_zeros64(bits))];
          for (std::size_t j = 0; j < Dim; ++j) near[j][count] = q[j];
          count += torus_distance2<Dim>(q, parent) < reach2 ? 1u : 0u;  // kept when within 3r
        }
      } else {
        for (std::int64_t a = -w; a <= w; ++a) {
          const Point& q = grid[base + static_cast<std::size_t>(wrapped[0][static_cast<std::size_t>(a + reach)])];
          if (q[0] == kEmpty || !(torus_distance2<Dim>(q, parent) < reach2)) continue;
          for (std::size_t j = 0; j < Dim; ++j) near[j][count] = q[j];
          ++count;
        }
      }
    }

    bool placed = false;
    for (unsigned batch = 0; batch < k && !placed; batch += kLanes) {
      const std::size_t lanes = std::min(kLanes, k - batch);
      std::array<std::array<double, kLanes>, std::size_t{Dim}> x;
      for (auto& axis : x) axis.fill(kEmpty);
      std::array<std::uint64_t, kLanes> after{};
      for (std::size_t l = 0; l < lanes; ++l) {
        // A candidate uniform in the annulus r ≤ |x − parent| ≤ 2r.
        if (Dim == 2) {
          // Polar: radius r·√(1 + 3u) (uniform in area), angle 2πv; 32 bits each.
          const std::uint64_t bits = random.bits();
          const double u = static_cast<double>(bits >> 32) * 0x1.0p-32;
          const double rho = r * std::sqrt(3.0 * u + 1.0);  // 3u + 1 is exact
          const auto cs = turns(static_cast<std::uint32_t>(bits));
          for (std::size_t j = 0; j < Dim; ++j) x[j][l] = wrap_step(parent[j], rho, cs[j]);
        } else {
          // Rejection from the cube [−1, 1)^3 scaled by 2r: 42 bits per axis from
          // two draws, kept when 1/4 ≤ |t|² ≤ 1.
          std::array<double, std::size_t{Dim}> t;
          for (;;) {
            const std::uint64_t a = random.bits(), b = random.bits();
            constexpr std::uint64_t kMask = (std::uint64_t{1} << 42) - 1;
            const std::uint64_t field[3] = {a >> 22, ((a << 20) | (b >> 44)) & kMask, (b >> 2) & kMask};
            for (std::size_t j = 0; j < Dim; ++j)
              t[j] = (static_cast<double>(field[j]) - 0x1.0p41) * 0x1.0p-41;  // exact
            double norm2 = t[Dim - 1] * t[Dim - 1];
            for (std::size_t j = Dim - 1; j-- > 0;) norm2 = std::fma(t[j], t[j], norm2);
            if (norm2 >= 0.25 && norm2 <= 1.0) break;
          }
          for (std::size_t j = 0; j < Dim; ++j) x[j][l] = wrap_step(parent[j], two_r, t[j]);
        }
        after[l] = random.position();
      }
      // hit[l] ≠ 0 when a neighbour lies closer than r to candidate l (the same
      // expression as torus_distance2).
      std::array<std::int64_t, kLanes> hit{};
      if (inside) {
        // No seam within reach: every gap |a − b| is below 1/2, torus_gap(a, b) is
        // |a − b|, and its square that of a − b (the same bits, fewer operations).
        for (std::size_t q = 0; q < count; ++q) {
          std::array<double, std::size_t{Dim}> y;
          for (std::size_t j = 0; j < Dim; ++j) y[j] = near[j][q];
          for (std::size_t l = 0; l < kLanes; ++l) {
            double d = x[Dim - 1][l] - y[Dim - 1];
            double sum = d * d;
            for (std::size_t j = Dim - 1; j-- > 0;) {
              d = x[j][l] - y[j];
              sum = std::fma(d, d, sum);
            }
            hit[l] |= sum < r2 ? 1 : 0;
          }
        }
      } else {
        for (std::size_t q = 0; q < count; ++q) {
          std::array<double, std::size_t{Dim}> y;
          for (std::size_t j = 0; j < Dim; ++j) y[j] = near[j][q];
          for (std::size_t l = 0; l < kLanes; ++l) {
            double d = torus_gap(x[Dim - 1][l], y[Dim - 1]);
            double sum = d * d;
            for (std::size_t j = Dim - 1; j-- > 0;) {
              d = torus_gap(x[j][l], y[j]);
              sum = std::fma(d, d, sum);
            }
            hit[l] |= sum < r2 ? 1 : 0;
          }
        }
      }
      for (std::size_t l = 0; l < lanes && !placed; ++l) {
        if (hit[l] != 0) continue;
        Point candidate;
        for (std::size_t j = 0; j < Dim; ++j) candidate[j] = x[j][l];
        // Refused too when its own cell is taken (a cell holds one point).
        const std::size_t at = flat(cell_of(candidate));
        if (grid[at][0] != kEmpty) continue;
        insert(candidate, at);
        random.seek(after[l]);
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

}  // namespace detail

namespace patterns {

/// A Poisson-disk pattern with the radius that made it.
template <int Dim>
struct PoissonDiskSample {
  /// The points, weights 1/N.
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
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// Names the streams (s, q, ·) of realization q.
  std::uint64_t seed = 0;
  /// The exclusion radius r ∈ (0, 1/2]; 0 chooses it from N.
  double radius = 0.0;
  /// Bridson's k: candidates tried around an active point before it retires, 1 to
  /// max_candidates.
  unsigned candidates = 30;

  // Named construction: each returns a copy with one setting changed, as in
  // PoissonDisk<2>::with_radius(0.01).with_candidates(20) (with_radius checks the radius).
  /// @param value the new `seed`.
  /// @return this generator with seed = value.
  constexpr PoissonDisk with_seed(std::uint64_t value) const noexcept { return detail::with_member(*this, &PoissonDisk::seed, value); }
  /// @param value the new `candidates`.
  /// @return this generator with candidates = value.
  constexpr PoissonDisk with_candidates(unsigned value) const noexcept { return detail::with_member(*this, &PoissonDisk::candidates, value); }

  /// The largest k: a point is then missed with probability below (1 − 0.149)^1024 <
  /// 10^-71 (header comment), and each active point costs up to k candidates.
  static constexpr unsigned max_candidates = 1024;
  /// The largest N of the target-N rule: its background grid (about 3.3·N cells in
  /// 2-D, 9·N in 3-D) then keeps below 2^32 cells.
  static constexpr std::size_t max_size = std::size_t{1} << 28;

  /// The relative radius ρ = r / r_pack(N) of the target-N rule at large N, where
  /// r_pack(N) is the densest packing's spacing, (2/(√3 N))^{1/2} or (√2/N)^{1/3}.
  /// @return ρ = (C/C_pack)^{1/Dim}, C the measured count constant (0.6150 in 2-D, 0.5755
  ///         in 3-D) and C_pack = 2/√3 or √2: about 0.730 (2-D), 0.741 (3-D).
  static double relative_radius() { return detail::root<Dim>(detail::kBridsonDensity<Dim> / detail::densest_packing<Dim>()); }

  /// r_pack(N) = (2/(√3 N))^{1/2} (2-D) or (√2/N)^{1/3} (3-D): the spacing of N points
  /// in the densest packing of the unit torus.
  /// @param N the number of points.
  /// @pre N ≥ 1 (throws freqmc::invalid_argument).
  /// @return r_pack(N).
  static double packing_radius(std::size_t N) {
    detail::check_size(N);
    return detail::root<Dim>(detail::densest_packing<Dim>() / static_cast<double>(N));
  }

  /// A generator with a fixed radius r ∈ (0, 1/2].
  /// @param r the exclusion radius.
  /// @param seed the seed.
  /// @pre 0 < r ≤ 1/2 (throws freqmc::invalid_argument; NaN too).
  /// @return the generator {seed, r, 30 candidates}.
  static PoissonDisk with_radius(double r, std::uint64_t seed = 0) {
    check_radius(r);
    PoissonDisk g;
    g.seed = seed;
    g.radius = r;
    return g;
  }

  /// The radius the target-N rule tries first: a Bridson set (k = 30) of that radius
  /// has about N + 0.6√N + 1 points.
  /// @param N the number of points.
  /// @pre N ≥ 1 (throws freqmc::invalid_argument).
  /// @return min(1/2, (C/T)^{1/Dim}), T = N + 0.6√N + 1, C as in relative_radius().
  static double radius_for(std::size_t N) {
    detail::check_size(N);
    return std::min(0.5, detail::root<Dim>(detail::kBridsonDensity<Dim> / target_count(N)));
  }

  /// Bridson's whole set for the fixed radius (its size is random).
  /// @param realization the realization q.
  /// @pre radius ≠ 0 and 0 < radius ≤ 1/2 (throws freqmc::invalid_argument).
  /// @pre 1 ≤ candidates ≤ max_candidates (throws freqmc::invalid_argument).
  /// @pre the background grid, ⌈√Dim / r⌉^Dim cells, has at most 2^32 − 1 cells and fits
  ///      in this machine's memory (throws freqmc::invalid_argument).
  /// @pre realization ≤ RandomStream::max_realization (throws freqmc::invalid_argument).
  /// @return the set, its radius and its size.
  PoissonDiskSample<Dim> maximal(std::uint64_t realization = 0) const {
    if (radius == 0.0) detail::fail("PoissonDisk::maximal needs a fixed radius (use PoissonDisk::with_radius)");
    check_radius(radius);
    check_candidates();
    const auto points = detail::bridson<Dim>(radius, candidates, stream(realization, 0));
    return {SamplingPattern<Dim>(detail::to_matrix<Dim>(points, points.size())), radius, points.size()};
  }

  /// Exactly N points, with the radius used.
  /// @param N the number of points.
  /// @param realization the realization q.
  /// @pre N ≥ 1, 1 ≤ candidates ≤ max_candidates, and 2N·Dim doubles fit in the address
  ///      space and in this machine's memory (throws freqmc::invalid_argument).
  /// @pre with a fixed radius: 0 < radius ≤ 1/2, a background grid as for maximal(), and a
  ///      Bridson set of at least N points (throws freqmc::invalid_argument).
  /// @pre with radius 0: N ≤ max_size = 2^28, and a set of N points reached within 64
  ///      attempts, without a third attempt below a quarter of the target or a grid above
  ///      2^32 − 1 cells (throws freqmc::invalid_argument).
  /// @pre realization ≤ RandomStream::max_realization (throws freqmc::invalid_argument).
  /// @return N points of one Bridson set, in the order generated, its radius and its size.
  PoissonDiskSample<Dim> sample(std::size_t N, std::uint64_t realization = 0) const {
    detail::check_size(N);
    check_candidates();
    if (radius == 0.0 && N > max_size)
      detail::fail("Poisson-disk sampling chooses its radius for N ≤ 2^28 points; N = ", N);
    detail::check_allocation(N, 2 * Dim * sizeof(double), "a Poisson-disk pattern");
    double r = radius;
    std::vector<detail::Coordinates<Dim>> points;
    if (r != 0.0) {
      check_radius(r);
      points = detail::bridson<Dim>(r, candidates, stream(realization, 0));
      if (points.size() < N)
        detail::fail("Poisson-disk sampling with radius ", r, " gave ", points.size(),
                             " points, fewer than the N = ", N, " asked (use a smaller radius, or radius 0 to choose it from N)");
    } else {
      r = radius_for(N);
      const double target = target_count(N);
      int short_sets = 0;  // attempts that gave fewer than a quarter of the target
      for (int attempt = 0;; ++attempt) {
        if (detail::bridson_grid<Dim>(r) == 0)
          detail::fail("Poisson-disk sampling could not reach N = ", N, " points with k = ", candidates,
                               " candidates: the radius it needs, ", r, ", has a background grid above 2^32 − 1 cells");
        points = detail::bridson<Dim>(
            r, candidates, stream(realization, attempt == 0 ? 0 : 1 + static_cast<std::uint32_t>(attempt)));
        if (points.size() >= N) break;
        // With few candidates Bridson's front dies out after a number of points that
        // does not grow as r shrinks (about 40 in 2-D at k = 1): N cannot be reached.
        if (static_cast<double>(points.size()) < 0.25 * target && ++short_sets > 2)
          detail::fail("Poisson-disk sampling cannot reach N = ", N, " points with k = ", candidates,
                               " candidates: its sets stop growing (", points.size(), " points at radius ", r,
                               "); use more candidates");
        if (attempt == 64)
          detail::fail("Poisson-disk sampling could not reach N = ", N, " points in 64 attempts (k = ", candidates,
                               " candidates)");
        // The count scales as r^−Dim: aim again at the target, 1 % lower still, but
        // let the count grow at most 4-fold per attempt (a short set says little about
        // the radius, and a jump would blow up the grid).
        const double ratio = std::max(static_cast<double>(points.size()) / target, 0.25);
        r *= 0.99 * detail::root<Dim>(ratio);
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
    return {SamplingPattern<Dim>(detail::to_matrix<Dim>(points, N)), r, maximal};
  }

  /// @param N the number of points.
  /// @param realization the realization q.
  /// @pre as sample() (throws freqmc::invalid_argument).
  /// @return sample(N, realization).pattern.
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
    if (!(r > 0.0)) detail::fail("Poisson-disk radius ", r, " must be positive");
    // Beyond 1/2 (the torus's injectivity radius) a disk overlaps itself across the
    // torus: at most a handful of points, and the annulus [r, 2r] wraps over itself.
    if (!(r <= 0.5)) detail::fail("Poisson-disk radius ", r, " is too large: it must be at most 1/2 on the unit torus");
  }
  void check_candidates() const {
    if (candidates == 0 || candidates > max_candidates)
      detail::fail("Poisson-disk sampling tries k = 1 to ", max_candidates,
                           " candidates per active point; candidates = ", candidates);
  }
  RandomStream stream(std::uint64_t realization, std::uint32_t which) const {
    return RandomStream(seed, realization, which, StreamDomain::pattern);
  }
};

}  // namespace patterns
}  // namespace freqmc
