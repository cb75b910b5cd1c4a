// SPDX-License-Identifier: MIT
// freqmc/spectrum/fast/bucket_sort.hpp — the fine grid's layout (slabs, buckets, the
// leftmost tap of a point) and the counting sort of a pattern by bucket (see
// spectrum/fast.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

#include <Eigen/Core>

#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/sequences/cell.hpp"
#include "freqmc/sequences/large_pages.hpp"
#include "freqmc/spectrum/fast/cost.hpp"
#include "freqmc/spectrum/weight_scale.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace freqmc {
namespace detail {

/// The pattern sorted by bucket (a block of rows along the last axis): one record of
/// Dim coordinates and the weight per point, so that sorting writes one stream per
/// bucket.
template <int Dim>
struct SortedPoints {
  static constexpr int kRecord = Dim + 1;
  // N × (Dim + 1), on huge pages where the OS gives them: the sort stores each point
  // into one of thousands of buckets, each on a 4 KiB page of its own, more pages than
  // the TLB holds (sequences/large_pages.hpp).
  std::vector<double, LargePageAllocator<double>> records;
  std::vector<std::uint32_t> bucket;      // scratch: each point's bucket
  std::vector<std::size_t> bucket_start;  // points of bucket b: [bucket_start[b], bucket_start[b+1])
  double x(int axis, std::size_t i) const noexcept { return records[i * kRecord + static_cast<std::size_t>(axis)]; }
  double w(std::size_t i) const noexcept { return records[i * kRecord + Dim]; }
};

/// Leftmost tap l = ⌈p − W/2⌉ of a point at grid position t = p + e (p = fl(x·n),
/// e = fma(x, n, −p) exact), and its in-cell offset s = l + W/2 − t ∈ [0, 1] (or half an
/// ulp of p beyond an end when t is that close to a tap's edge: the kernel's polynomials
/// hold there). The bucket sort and the spreading both call this, and p is the rounded
/// product in both (sequences/cell.hpp): a tap fused into an FMA in one place and not in the
/// other put points one row outside their slab.
struct Tap {
  std::int64_t left;
  double offset;
};
FREQMC_ALWAYS_INLINE Tap leftmost_tap(double x, double n, double half_width) noexcept {
  const double p = rounded_product(x, n);
  const double e = std::fma(x, n, -p);
  const double l = std::ceil(p - half_width);
  return {static_cast<std::int64_t>(l), ((l + half_width) - p) - e};
}

/// The layout of the fine grid and of the slab buffers.
template <int Dim>
struct SpreadLayout {
  std::int64_t n = 0;            // cells per axis
  int width = 0, lanes = 0;      // W and the SIMD width it is padded to
  std::int64_t halo = 0;         // H: padded coordinate = l + H on the axes < Dim − 1
  std::int64_t padded = 0;       // n + 2H + lanes: the padded extent of those axes
  std::int64_t groups = 0, buckets = 0, slabs = 0;
  /// A bucket is `rows_per_bucket` rows of the last axis (a row group) and, in 2-D and
  /// 3-D, `columns_per_bucket` cells of each other axis (a tile or a cube): consecutive
  /// points then overlap in the buffer, whose part a bucket touches (≈ (8 + W) × (64 + W
  /// + lanes) cells in 2-D, (8 + W)³ in 3-D) stays in the L1 cache.
  static constexpr std::int64_t rows_per_bucket = Dim == 1 ? 512 : 8;
  static constexpr std::int64_t columns_per_bucket = Dim == 2 ? 64 : 8;
  std::int64_t cube_side = 1;    // 2-D and 3-D: tiles per axis of the padded coordinates
  std::int64_t sub_buckets = 1;  // buckets per row group
  std::vector<std::int64_t> slab_bucket;  // slab s: buckets [slab_bucket[s], slab_bucket[s + 1])
  std::vector<double> slab_work;         // balance()'s estimate of each slab's work (empty before)

  SpreadLayout(std::int64_t n_, int width_, int lanes_) : n(n_), width(width_), lanes(lanes_) {
    halo = width / 2 + 1;
    padded = n + 2 * halo + lanes;
    groups = (n + rows_per_bucket - 1) / rows_per_bucket;
    if constexpr (Dim >= 2) {
      cube_side = (padded + columns_per_bucket - 1) / columns_per_bucket;
      sub_buckets = Dim == 3 ? cube_side * cube_side : cube_side;
    }
    buckets = groups * sub_buckets;
    // A fixed number of slabs (a function of the sizes only): equal shares of the row
    // groups until balance() has seen the points.
    slabs = std::max<std::int64_t>(1, std::min<std::int64_t>({16, groups, n / (2 * (width + 4))}));
    slab_bucket.resize(static_cast<std::size_t>(slabs) + 1);
    for (std::int64_t s = 0; s <= slabs; ++s) slab_bucket[static_cast<std::size_t>(s)] = s * groups / slabs * sub_buckets;
  }
  /// Moves the slabs' boundaries so that each holds about an equal share of the work:
  /// a point's taps (W^{D−1} rows of ⌈W/4⌉ quads) and each cell's zeroing and fold (an
  /// eighth of that unit per cell). Boundaries fall between row groups, or, where one
  /// group holds more than 1.5 shares (points within a few rows, as at the seam in
  /// 3-D), between buckets: a slab then holds a group's rows (8 + W) while holding part
  /// of its buckets, the rows the memory model adds per boundary. Points that crowd a
  /// few rows then spread on every thread, where equal rows left one thread most of
  /// them. The boundaries are a function of the points, not of the threads.
  /// @param bucket_start the sorted points' bucket offsets (SortedPoints::bucket_start).
  void balance(const std::vector<std::size_t>& bucket_start) {
    double quads = std::ceil(width / 4.0);
    for (int j = 1; j < Dim; ++j) quads *= width;
    const double bucket_cells = static_cast<double>(rows_per_bucket * row_cells()) / 8.0 / static_cast<double>(sub_buckets);
    std::vector<double> before(static_cast<std::size_t>(buckets) + 1, 0.0);  // the work of buckets [0, b)
    for (std::size_t b = 0; b < static_cast<std::size_t>(buckets); ++b)
      before[b + 1] = before[b] + static_cast<double>(bucket_start[b + 1] - bucket_start[b]) * quads + bucket_cells;
    const double share = before.back() / static_cast<double>(slabs);
    // The cut at a granularity (whole groups, then single buckets): slab s starts at the
    // boundary nearest to where the work so far is s shares (so each slab holds at most
    // a share and one step's work), at least one step after the last and leaving a
    // step for each slab after it.
    auto cut = [&](std::int64_t step) {
      const std::int64_t steps = buckets / step;
      std::int64_t g = 0;
      for (std::int64_t s = 1; s < slabs; ++s) {
        const double target = share * static_cast<double>(s);
        while (g < steps && before[static_cast<std::size_t>(g * step)] < target) ++g;
        const bool lower = g > 0 && target - before[static_cast<std::size_t>((g - 1) * step)] < before[static_cast<std::size_t>(g * step)] - target;
        g = std::clamp(g - (lower ? 1 : 0), slab_bucket[static_cast<std::size_t>(s) - 1] / step + 1, steps - (slabs - s));
        slab_bucket[static_cast<std::size_t>(s)] = g * step;
      }
      slab_work.resize(static_cast<std::size_t>(slabs));
      double most = 0.0;
      for (std::size_t s = 0; s < slab_work.size(); ++s) {
        slab_work[s] = before[static_cast<std::size_t>(slab_bucket[s + 1])] - before[static_cast<std::size_t>(slab_bucket[s])];
        most = std::max(most, slab_work[s]);
      }
      return most;
    };
    if (cut(sub_buckets) > 1.5 * share && sub_buckets > 1 && buckets >= slabs) cut(1);
  }
  std::int64_t slab_first_bucket(std::int64_t s) const noexcept { return slab_bucket[static_cast<std::size_t>(s)]; }
  /// The bucket of a point from its (wrapped) last-axis row and, in 3-D, its padded
  /// coordinates on axes 1 and 0.
  std::int64_t bucket_of(std::int64_t row, std::int64_t padded1, std::int64_t padded0) const noexcept {
    std::int64_t b = row / rows_per_bucket * sub_buckets;
    if constexpr (Dim == 2) b += padded0 / columns_per_bucket;
    if constexpr (Dim == 3) b += padded1 / columns_per_bucket * cube_side + padded0 / columns_per_bucket;
    return b;
  }
  /// The row of the last axis where a point's taps start: its leftmost tap l ∈
  /// [−W/2, n] wrapped into [0, n).
  std::int64_t wrap_row(std::int64_t l) const noexcept { return l < 0 ? l + n : l >= n ? l - n : l; }
  std::int64_t bucket_row(std::int64_t b) const noexcept { return std::min(n, b / sub_buckets * rows_per_bucket); }
  /// Cells of one row of the last axis in a slab buffer (the other axes, padded).
  std::int64_t row_cells() const noexcept {
    std::int64_t c = 1;
    for (int j = 0; j + 1 < Dim; ++j) c *= padded;
    return Dim == 1 ? 1 : c;
  }
  /// Rows a slab buffer holds: its own, plus the W − 1 its last points reach
  /// (plus `lanes` in 1-D, where the rows are the SIMD axis).
  std::int64_t slab_rows(std::int64_t s) const noexcept {
    // Through the end of the group of its last bucket (its next slab's first bucket may
    // lie inside that group).
    const std::int64_t end = std::min(n, (slab_first_bucket(s + 1) - 1) / sub_buckets * rows_per_bucket + rows_per_bucket);
    return end - bucket_row(slab_first_bucket(s)) + width + (Dim == 1 ? lanes : 0);
  }
};

/// Counting sort of the pattern into `out` (whose vectors are reused across calls), the
/// weights scaled by `weights`.
/// Within a bucket, points keep their index order whatever the number of threads: from
/// 2^16 points on, the points are cut into contiguous ranges (four per thread), each
/// range counted, the offsets laid out bucket by bucket with the ranges in index order,
/// and each range scattered into its own slots — the same records as the serial sort.
template <int Dim, class View>
void sort_by_bucket(const View& pattern, const WeightScale& weights, const SpreadLayout<Dim>& layout,
                    SortedPoints<Dim>& out) {
  const std::size_t N = pattern.size();
  const double n = static_cast<double>(layout.n), half = 0.5 * layout.width;
  const auto buckets = static_cast<std::size_t>(layout.buckets);
  out.bucket.resize(N);
  out.bucket_start.assign(buckets + 1, 0);
  out.records.resize(N * SortedPoints<Dim>::kRecord);
  auto bucket_of = [&](std::size_t i) {
    const Tap t = leftmost_tap(pattern.coordinate(Dim - 1, i), n, half);
    std::int64_t c1 = 0, c0 = 0;
    if constexpr (Dim == 3) c1 = leftmost_tap(pattern.coordinate(1, i), n, half).left + layout.halo;
    if constexpr (Dim >= 2) c0 = leftmost_tap(pattern.coordinate(0, i), n, half).left + layout.halo;
    return static_cast<std::uint32_t>(layout.bucket_of(layout.wrap_row(t.left), c1, c0));
  };
  double* const records = out.records.data();
  auto place = [&](std::size_t i, std::size_t* next) {
    double* const r = records + next[out.bucket[i]]++ * SortedPoints<Dim>::kRecord;
    for (int j = 0; j < Dim; ++j) r[j] = pattern.coordinate(j, i);
    r[Dim] = weights.scale(pattern.weight(i));
  };
  if (N < (std::size_t{1} << 16)) {
    for (std::size_t i = 0; i < N; ++i) ++out.bucket_start[(out.bucket[i] = bucket_of(i)) + 1];
    for (std::size_t b = 1; b <= buckets; ++b) out.bucket_start[b] += out.bucket_start[b - 1];
    std::vector<std::size_t> next(out.bucket_start.begin(), out.bucket_start.end() - 1);
    for (std::size_t i = 0; i < N; ++i) place(i, next.data());
    return;
  }
  // Each part (one per thread) is kInterleave consecutive ranges, visited a point of
  // each at a time with counters of their own: where points crowd a few buckets (the
  // seam), consecutive points hit the same counter, and one range's increments were a
  // chain through memory (load, add, store, the next load waiting on the store); four
  // ranges are four chains that overlap.
  constexpr int kInterleave = 4;
  int parts = 1;
#if defined(_OPENMP)
  parts = std::max(1, std::min(omp_get_max_threads(), 64));
#endif
  const int ranges = parts * kInterleave;
  // next[r·B + b]: the next slot of range r in bucket b. Work-shared loops over the
  // parts (not one part per thread of a team, which may be smaller than asked for:
  // nested regions, OMP_DYNAMIC), with the offsets laid out in between.
  std::vector<std::size_t> next(static_cast<std::size_t>(ranges) * buckets, 0);
  auto range_first = [&](int r) { return N * static_cast<std::size_t>(r) / static_cast<std::size_t>(ranges); };
  // f(i, slots of i's range) for every point of part t: the ranges' points in turn while
  // each has one, then the rest of each (the lengths differ by at most one). The ends
  // are taken before the loops: the counters are size_t, as N is, so a compiler must
  // assume that an increment may change N and recompute them (a 64-bit division).
  auto for_part = [&](int t, auto&& f) {
    std::size_t at[kInterleave], end[kInterleave];
    std::size_t* slots[kInterleave];
    std::size_t common = N;
    for (int u = 0; u < kInterleave; ++u) {
      const int r = t * kInterleave + u;
      at[u] = range_first(r);
      end[u] = range_first(r + 1);
      slots[u] = next.data() + static_cast<std::size_t>(r) * buckets;
      common = std::min(common, end[u] - at[u]);
    }
    for (std::size_t k = 0; k < common; ++k)
      for (int u = 0; u < kInterleave; ++u) f(at[u] + k, slots[u]);
    for (int u = 0; u < kInterleave; ++u)
      for (std::size_t i = at[u] + common; i < end[u]; ++i) f(i, slots[u]);
  };
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (int t = 0; t < parts; ++t)
    for_part(t, [&](std::size_t i, std::size_t* count) { ++count[out.bucket[i] = bucket_of(i)]; });
  std::size_t running = 0;
  for (std::size_t b = 0; b < buckets; ++b) {
    out.bucket_start[b] = running;
    for (std::size_t r = 0; r < static_cast<std::size_t>(ranges); ++r) {
      const std::size_t count = next[r * buckets + b];
      next[r * buckets + b] = running;
      running += count;
    }
  }
  out.bucket_start[buckets] = running;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (int t = 0; t < parts; ++t) for_part(t, place);
}

}  // namespace detail
}  // namespace freqmc
