// SPDX-License-Identifier: MIT
// freqmc/spectrum/fast.hpp — the fast evaluator: a type-1 non-uniform FFT of a
// weighted-Dirac pattern, Ŝ(k) = Σ_i w_i e^{−2πi k·x_i} on a FrequencyGrid, to a
// requested accuracy
//   |Ŝ_fast(k) − Ŝ(k)| ≤ tol · Σ_i |w_i|  for every k,  tol ∈ [1e-14, 1e-2],
// guaranteed by an a-priori bound; a plan refuses a tolerance its best kernel does not
// reach (below ≈ 10^-13), and spectrum() then uses the exact evaluator.
//
// 1. Spread: b[m] = Σ_i w_i Π_j φ(n x_ij − m_j) on a fine grid of n = σ(2K+1)+ cells per
//    axis, in the torus' own period-1 coordinates (grid position t = x·n, split exactly
//    by an fma: no radians, no lost digits). φ is the kernel of spectrum/kernel.hpp,
//    evaluated by fitted polynomials across its W taps in SIMD; W is a template
//    parameter of the spreading loop.
// 2. FFT: one real-to-complex transform (the weights are real: half the work of the
//    complex transforms general NUFFT libraries run), planned once per size; in 2-D and
//    3-D as batches of rank-1 transforms that threads share with results independent
//    of their number (fftw::BatchedRealTransform).
// 3. Deconvolve: Ŝ(k) = B(k) / Π_j φ̂(k_j/n); negative k_0 from Ŝ(−k) = conj Ŝ(k).
//
// Points are bucket-sorted (blocks of rows along the last axis; cubes of 8³ cells in
// 3-D), so that a bucket's footprint stays in cache, and spread slab by slab into
// private buffers then added in slab order. The slabs are a function of the sizes
// only, so the result is the same for any number of OpenMP threads.
//
// The plan (FastSpectrum) chooses W and σ from the tolerance (the bounds of
// kernel_table.hpp) and the expected number of points (a cost model fitted to
// measurements), and is reused across patterns and threads: making it computes the
// deconvolution factors and the FFT plan once.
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

#include "freqmc/sequences/cell.hpp"
#include "freqmc/core/concepts.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/spectrum/fftw.hpp"
#include "freqmc/spectrum/kernel.hpp"
#include "freqmc/spectrum/kernel_table.hpp"
#include "freqmc/spectrum/weight_scale.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace freqmc {
namespace detail {

/// What a fast plan needs: kernel, fine grid size per axis, a-priori error bound.
struct SpreadParameters {
  SpreadKernel kernel;
  double upsampling = 2.0;   // σ
  std::int64_t fine = 0;     // cells per axis, n ≥ σ(2K+1)
  double error_bound = 1.0;  // ≥ |Ŝ_fast − Ŝ| / Σ|w_i| (a priori, from kernel_table.hpp)
  double cost = 0.0;         // the cost model's estimate, in nanoseconds
};

/// The cost model (nanoseconds), fitted to timings of N = 10^6 points at every
/// tabulated σ (1-D 10^5 modes, 2-D 512², 3-D 64³; an AVX-512 Xeon, -O3 -march=native,
/// one thread): per point, sorting and taps; per Horner step across 4 taps; per kernel
/// row touched (a cache-bound cost: 1 ns in 2-D, 1.35 ns in 3-D); per 4 taps of a row;
/// FFTW's r2c per cell per log2(cells).
struct SpreadCosts {
  double per_point = 15.0, polynomial_step = 0.1, row[3] = {0.0, 1.0, 1.35}, row_quad = 0.25,
         fft_cell_log = 0.3;
};

/// The error bound of width W at upsampling table entry s in `dim` dimensions: per axis
/// the kernel's r_max plus what the polynomial fit adds (both from kernel_table.hpp);
/// (1 + per axis)^dim − 1 in all.
inline double kernel_error_bound(std::size_t s, int W, int dim) noexcept {
  return std::pow(1.0 + kKernelError[s][W - kMinWidth] + kKernelFitError[s][W - kMinWidth], dim) - 1.0;
}

/// The memory (bytes) a plan of fine size n and width W holds per evaluation, beyond
/// the sorted pattern: the fine grid (real) and its transform (complex, n^{D−1}(n/2+1)),
/// and the slab buffers (SpreadLayout's sizes: S slabs of their rows + W (+ lanes in
/// 1-D) rows of padded^{D−1} cells, + lanes cells), three buffers each (sum, chunk,
/// correction) when crowded. In doubles: no overflow.
inline double fast_memory_bytes(int dim, std::int64_t n, int W) noexcept {
  const double nn = static_cast<double>(n), lanes = (W + 3) / 4 * 4;
  const double padded = nn + 2.0 * (W / 2 + 1) + lanes, rows_per_bucket = dim == 1 ? 512.0 : 8.0;
  const double groups = std::ceil(nn / rows_per_bucket);
  const double slabs = std::max(1.0, std::min({16.0, groups, std::floor(nn / (2.0 * (W + 4)))}));
  const double slab_rows = nn + slabs * (W + (dim == 1 ? lanes : 0.0));
  const double grid = std::pow(nn, dim) * 8.0 + std::pow(nn, dim - 1) * (std::floor(nn / 2.0) + 1.0) * 16.0;
  const double buffers = 3.0 * (slab_rows * (dim == 1 ? 1.0 : std::pow(padded, dim - 1)) + slabs * lanes) * 8.0;
  return grid + buffers;
}

/// The parameters for a grid ‖k‖∞ ≤ K in `dim` dimensions, N points, tolerance `tol`
/// (relative to Σ|w_i|): for each tabulated σ the least width whose bound is ≤ tol,
/// then the cheapest of those by the cost model. Returns an error_bound above tol
/// when no width reaches it, and fine = 0 when no σ is feasible: a fine size beyond
/// FFTW's int, or more memory than the machine has.
inline SpreadParameters choose_spread_parameters(int dim, std::int64_t K, std::size_t N, double tol,
                                                 double only_sigma = 0.0, const SpreadCosts& costs = {}) {
  SpreadParameters best, closest;
  best.cost = HUGE_VAL;
  for (std::size_t s = 0; s < std::size(kUpsampling); ++s) {
    const double sigma = kUpsampling[s];
    if (only_sigma != 0.0 && sigma != only_sigma) continue;
    const double wanted = std::ceil(sigma * (2.0 * static_cast<double>(K) + 1.0));
    if (!(wanted <= static_cast<double>(std::numeric_limits<int>::max() / 2))) continue;
    const std::int64_t n = smooth_size(std::max<std::int64_t>(static_cast<std::int64_t>(wanted), 2 * kMaxWidth));
    if (n > std::numeric_limits<int>::max()) continue;
    const std::size_t memory = physical_memory();
    for (int W = kMinWidth; W <= kMaxWidth; ++W) {
      if (memory != 0 && fast_memory_bytes(dim, n, W) > static_cast<double>(memory)) break;
      const double bound = kernel_error_bound(s, W, dim);
      if (closest.fine == 0 || bound < closest.error_bound) closest = {es_kernel(W, sigma), sigma, n, bound, 0.0};
      if (bound > tol) continue;
      const double quads = static_cast<double>((W + 3) / 4);  // SIMD groups of 4 taps
      const double rows = std::pow(static_cast<double>(W), dim - 1);
      const double cells = std::pow(static_cast<double>(n), dim);
      const double cost =
          static_cast<double>(N) * (costs.per_point + dim * (W + 3.0) * quads * costs.polynomial_step +
                                    rows * (costs.row[dim - 1] + quads * costs.row_quad)) +
          costs.fft_cell_log * cells * std::log2(cells);
      if (cost < best.cost) best = {es_kernel(W, sigma), sigma, n, bound, cost};
      break;  // wider kernels at this σ only cost more
    }
  }
  return best.fine != 0 ? best : closest;
}

/// The pattern sorted by bucket (a block of rows along the last axis): one record of
/// Dim coordinates and the weight per point, so that sorting writes one stream per
/// bucket.
template <int Dim>
struct SortedPoints {
  static constexpr int kRecord = Dim + 1;
  std::vector<double> records;            // N × (Dim + 1)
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
inline Tap leftmost_tap(double x, double n, double half_width) noexcept {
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
  /// A bucket is `rows_per_bucket` rows of the last axis (a row group) and, in 3-D, a
  /// cube of that many cells: consecutive points then overlap in the buffer, whose
  /// part a bucket touches (≈ (8 + W)³ cells in 3-D) stays near the L1 cache.
  static constexpr std::int64_t rows_per_bucket = Dim == 1 ? 512 : 8;
  std::int64_t cube_side = 1;    // 3-D: cubes per axis of the padded coordinates
  std::int64_t sub_buckets = 1;  // buckets per row group

  SpreadLayout(std::int64_t n_, int width_, int lanes_) : n(n_), width(width_), lanes(lanes_) {
    halo = width / 2 + 1;
    padded = n + 2 * halo + lanes;
    groups = (n + rows_per_bucket - 1) / rows_per_bucket;
    if constexpr (Dim == 3) {
      cube_side = (padded + rows_per_bucket - 1) / rows_per_bucket;
      sub_buckets = cube_side * cube_side;
    }
    buckets = groups * sub_buckets;
    // A fixed number of slabs (a function of the sizes only), each of whole row groups.
    slabs = std::max<std::int64_t>(1, std::min<std::int64_t>({16, groups, n / (2 * (width + 4))}));
  }
  std::int64_t slab_first_bucket(std::int64_t s) const noexcept { return s * groups / slabs * sub_buckets; }
  /// The bucket of a point from its (wrapped) last-axis row and, in 3-D, its padded
  /// coordinates on axes 1 and 0.
  std::int64_t bucket_of(std::int64_t row, std::int64_t padded1, std::int64_t padded0) const noexcept {
    std::int64_t b = row / rows_per_bucket * sub_buckets;
    if constexpr (Dim == 3) b += padded1 / rows_per_bucket * cube_side + padded0 / rows_per_bucket;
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
    return bucket_row(slab_first_bucket(s + 1)) - bucket_row(slab_first_bucket(s)) + width + (Dim == 1 ? lanes : 0);
  }
};

/// Counting sort of the pattern into `out` (whose vectors are reused across calls), the
/// weights scaled by `weights`.
/// Within a bucket, points keep their index order whatever the number of threads:
/// with OpenMP the points are cut into one contiguous range per thread, each range
/// counted, the offsets laid out bucket by bucket with the ranges in index order, and
/// each range scattered into its own slots — the same records as the serial sort.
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
    if constexpr (Dim == 3) {
      c1 = leftmost_tap(pattern.coordinate(1, i), n, half).left + layout.halo;
      c0 = leftmost_tap(pattern.coordinate(0, i), n, half).left + layout.halo;
    }
    return static_cast<std::uint32_t>(layout.bucket_of(layout.wrap_row(t.left), c1, c0));
  };
  double* const records = out.records.data();
  auto scatter = [&](std::size_t first, std::size_t last, std::size_t* next) {
    for (std::size_t i = first; i < last; ++i) {
      double* const r = records + next[out.bucket[i]]++ * SortedPoints<Dim>::kRecord;
      for (int j = 0; j < Dim; ++j) r[j] = pattern.coordinate(j, i);
      r[Dim] = weights.scale(pattern.weight(i));
    }
  };
  int ranges = 1;
#if defined(_OPENMP)
  if (N >= (std::size_t{1} << 16)) ranges = std::max(1, std::min(omp_get_max_threads(), 64));
#endif
  if (ranges == 1) {
    for (std::size_t i = 0; i < N; ++i) ++out.bucket_start[(out.bucket[i] = bucket_of(i)) + 1];
    for (std::size_t b = 1; b <= buckets; ++b) out.bucket_start[b] += out.bucket_start[b - 1];
    std::vector<std::size_t> next(out.bucket_start.begin(), out.bucket_start.end() - 1);
    scatter(0, N, next.data());
    return;
  }
  // next[t·B + b]: the next slot of range t in bucket b. Work-shared loops over the
  // ranges (not one range per thread of a team, which may be smaller than asked for:
  // nested regions, OMP_DYNAMIC), with the offsets laid out in between.
  std::vector<std::size_t> next(static_cast<std::size_t>(ranges) * buckets, 0);
  auto range_first = [&](int t) { return N * static_cast<std::size_t>(t) / static_cast<std::size_t>(ranges); };
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (int t = 0; t < ranges; ++t) {
    std::size_t* const mine = next.data() + static_cast<std::size_t>(t) * buckets;
    for (std::size_t i = range_first(t); i < range_first(t + 1); ++i) ++mine[out.bucket[i] = bucket_of(i)];
  }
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
  for (int t = 0; t < ranges; ++t) scatter(range_first(t), range_first(t + 1), next.data() + static_cast<std::size_t>(t) * buckets);
}

/// Spreads the points of buckets [first, last) into the slab buffer whose row 0 is
/// row `row0` of the last axis and which holds `rows` rows. W taps per axis, padded to
/// Lanes (zero taps).
/// Kernel values are computed for batches of kBatch points at once, so that the
/// Horner chains of different points overlap instead of waiting on each other.
template <int Dim, int W, int Lanes>
void spread_slab(const SortedPoints<Dim>& pts, std::size_t first, std::size_t last, std::int64_t row0,
                 [[maybe_unused]] std::int64_t rows, const SpreadLayout<Dim>& layout, const KernelPolynomials& poly,
                 double* buffer) {
  using Taps = Eigen::Array<double, Lanes, 1>;
  constexpr int kBatch = 8;
  const double n = static_cast<double>(layout.n), half = 0.5 * W;
  const int degree = poly.degree;
  const double* const c = poly.coefficients.data();
  const std::int64_t P = layout.padded, H = layout.halo, row_cells = layout.row_cells();
  Taps kern[Dim][kBatch];
  for (std::size_t i = first; i < last; i += kBatch) {
    const int m = static_cast<int>(std::min<std::size_t>(kBatch, last - i));
    std::int64_t index[kBatch] = {};
    double offset[Dim][kBatch] = {};
    for (int b = 0; b < m; ++b)
      for (int j = 0; j < Dim; ++j) {
        const Tap t = leftmost_tap(pts.x(j, i + static_cast<std::size_t>(b)), n, half);
        offset[j][b] = t.offset;
        if (j == Dim - 1) {
          const std::int64_t row = layout.wrap_row(t.left) - row0;
          FREQMC_ASSERT(row >= 0 && row + (Dim == 1 ? Lanes : W) <= rows);  // the bucket sort's slab
          index[b] += row * row_cells;
        } else {
          FREQMC_ASSERT(t.left + H >= 0 && t.left + H + (j == 0 ? Lanes : W) <= P);
          index[b] += (t.left + H) * (j == 0 ? 1 : P);
        }
      }
    for (int j = 0; j < Dim; ++j) {
      for (int b = 0; b < kBatch; ++b) kern[j][b] = Eigen::Map<const Taps>(c + degree * Lanes);
      for (int r = degree - 1; r >= 0; --r) {
        const Eigen::Map<const Taps> cr(c + r * Lanes);
        for (int b = 0; b < kBatch; ++b) kern[j][b] = kern[j][b] * offset[j][b] + cr;
      }
    }
    for (int b = 0; b < m; ++b) {
      double* const base = buffer + index[b];
      const double weight = pts.w(i + static_cast<std::size_t>(b));
      if constexpr (Dim == 1) {
        Eigen::Map<Taps>(base) += weight * kern[0][b];
      } else if constexpr (Dim == 2) {
        const Taps k0 = kern[0][b];
        for (int r = 0; r < W; ++r) Eigen::Map<Taps>(base + r * P) += (weight * kern[1][b][r]) * k0;
      } else {
        const Taps k0 = kern[0][b];
        for (int r2 = 0; r2 < W; ++r2) {
          const double a2 = weight * kern[2][b][r2];
          for (int r1 = 0; r1 < W; ++r1)
            Eigen::Map<Taps>(base + (r2 * P + r1) * P) += (a2 * kern[1][b][r1]) * k0;
        }
      }
    }
  }
}

/// Adds a padded row (P = n + 2H + lanes cells, cell c belonging to (c − H) mod n) into
/// a row of n cells: three straight runs, no division.
inline void fold_row(const double* source, std::int64_t P, std::int64_t H, std::int64_t n, double* target) noexcept {
  for (std::int64_t c = 0; c < H; ++c) target[n - H + c] += source[c];
  for (std::int64_t c = 0; c < n; ++c) target[c] += source[H + c];
  for (std::int64_t c = H + n; c < P; ++c) target[c - H - n] += source[c];
}

/// Adds one row of the last axis of a slab buffer (padded on the other axes) into a
/// row of the fine grid (n^(Dim−1) cells, axis 0 contiguous).
template <int Dim>
void fold_buffer_row(const double* source, const SpreadLayout<Dim>& layout, double* target) noexcept {
  const std::int64_t n = layout.n, P = layout.padded, H = layout.halo;
  if constexpr (Dim == 2) {
    fold_row(source, P, H, n, target);
  } else {
    for (std::int64_t c1 = 0; c1 < P; ++c1) {
      const std::int64_t m1 = c1 < H ? n - H + c1 : c1 < H + n ? c1 - H : c1 - H - n;
      fold_row(source + c1 * P, P, H, n, target + m1 * n);
    }
  }
}

/// One slab's buffers: the sum, and for crowded slabs a chunk and the compensation.
struct SlabBuffers {
  std::vector<double> sum, chunk, correction;
};

/// The fine grid from the slab buffers: grid = Σ_s fold(buffer_s), each cell's terms
/// added in slab order and, within a slab, in row order — the order of folding slab
/// after slab. In 2-D and 3-D the rows of the last axis are independent, so they are
/// zeroed and filled in parallel (with OpenMP), the bits not depending on the threads.
template <int Dim>
void fold_all(const std::vector<SlabBuffers>& buffers, const SpreadLayout<Dim>& layout, double* grid) {
  const std::int64_t n = layout.n, slabs = layout.slabs;
  auto slab_first_row = [&](std::int64_t s) { return layout.bucket_row(layout.slab_first_bucket(s)); };
  if constexpr (Dim == 1) {
    std::fill(grid, grid + n, 0.0);
    for (std::int64_t s = 0; s < slabs; ++s) {
      const double* const buffer = buffers[static_cast<std::size_t>(s)].sum.data();
      const std::int64_t row0 = slab_first_row(s), rows = layout.slab_rows(s);
      for (std::int64_t r = 0; r < rows; ++r) grid[(row0 + r) % n] += buffer[r];
    }
  } else {
    const std::int64_t cells = layout.row_cells(), grid_row = Dim == 2 ? n : n * n;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::int64_t r = 0; r < n; ++r) {
      double* const target = grid + r * grid_row;
      std::fill(target, target + grid_row, 0.0);
      for (std::int64_t s = 0; s < slabs; ++s) {
        const std::int64_t row0 = slab_first_row(s), rows = layout.slab_rows(s);
        for (std::int64_t j = ((r - row0) % n + n) % n; j < rows; j += n)
          fold_buffer_row<Dim>(buffers[static_cast<std::size_t>(s)].sum.data() + j * cells, layout, target);
      }
    }
  }
}

/// What one evaluation needs besides the plan, kept for the next one (no page faults).
template <int Dim>
struct SpreadWorkspace {
  SortedPoints<Dim> sorted;
  std::vector<SlabBuffers> buffers;  // one per slab
  fftw::AlignedArray<double> fine;
  fftw::AlignedArray<std::complex<double>> transformed;
};

/// Rounding must not grow with N (DESIGN §4): clustered points would otherwise add up
/// millions of terms in one cell (10^7 points in one cell: 2·10^-12 relative, measured).
/// A slab is spread plainly when no cell can receive more than kPlainContributions
/// terms (bounded by its busiest bucket × the buckets covering a cell; rounding then
/// typically √m·u ≤ 3·10^-14, below the least tolerance). Otherwise chunks of at most
/// kChunkPoints points are spread into a scratch buffer and merged by compensated sums.
inline constexpr std::size_t kPlainContributions = 65536;
inline constexpr std::size_t kChunkPoints = 4096;

/// The part of a slab buffer the points of bucket b can touch: last-axis rows [r0, r1),
/// and on the padded axes cells [y0, y1) × [x0, x1) (3-D) or the whole padded width.
struct Footprint {
  std::int64_t r0, r1, y0, y1, x0, x1;
};
template <int Dim>
Footprint footprint(const SpreadLayout<Dim>& layout, std::int64_t b, std::int64_t row0, std::int64_t rows) {
  const std::int64_t P = layout.padded, step = SpreadLayout<Dim>::rows_per_bucket;
  Footprint f{};
  f.r0 = layout.bucket_row(b) - row0;
  f.r1 = std::min(rows, f.r0 + step + layout.width + (Dim == 1 ? layout.lanes : 0));
  f.y0 = 0, f.y1 = Dim == 3 ? P : 1;
  f.x0 = 0, f.x1 = Dim == 1 ? 1 : P;
  if constexpr (Dim == 3) {
    const std::int64_t within = b % layout.sub_buckets;
    f.y0 = within / layout.cube_side * step;
    f.y1 = std::min(P, f.y0 + step + layout.width);
    f.x0 = within % layout.cube_side * step;
    f.x1 = std::min(P, f.x0 + step + layout.width + layout.lanes);
  }
  return f;
}

/// sum += chunk (Neumaier, the rounding kept in correction) over the footprint, and
/// chunk = 0 there.
template <int Dim>
void merge_footprint(const Footprint& f, const SpreadLayout<Dim>& layout, double* chunk, double* sum,
                     double* correction) {
  const std::int64_t row = layout.row_cells(), P = layout.padded;
  for (std::int64_t r = f.r0; r < f.r1; ++r)
    for (std::int64_t y = f.y0; y < f.y1; ++y) {
      const std::int64_t start = r * row + (Dim == 3 ? y * P : 0) + f.x0, end = start + (f.x1 - f.x0);
      for (std::int64_t c = start; c < end; ++c) {
        const double s = sum[c], x = chunk[c], t = s + x;
        correction[c] += std::abs(s) >= std::abs(x) ? (s - t) + x : (x - t) + s;
        sum[c] = t;
        chunk[c] = 0.0;
      }
    }
}

template <int Dim, int W>
void spread_all(const SortedPoints<Dim>& pts, const SpreadLayout<Dim>& layout, const KernelPolynomials& poly,
                std::vector<SlabBuffers>& buffers, double* grid) {
  constexpr int Lanes = (W + 3) / 4 * 4;
  const std::int64_t slabs = layout.slabs;
  // A cell sees the points of the buckets whose footprints cover it: at most
  // (1 + ⌈W/step⌉) along each bucketed axis.
  const std::int64_t reach = 1 + (W + SpreadLayout<Dim>::rows_per_bucket - 1) / SpreadLayout<Dim>::rows_per_bucket;
  const std::int64_t overlap = Dim == 3 ? reach * reach * reach : reach;
  buffers.resize(static_cast<std::size_t>(slabs));
  std::exception_ptr error;
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (std::int64_t s = 0; s < slabs; ++s) {
    try {
      SlabBuffers& slab = buffers[static_cast<std::size_t>(s)];
      std::vector<double>& buffer = slab.sum;
      const std::int64_t rows = layout.slab_rows(s);
      const auto cells = static_cast<std::size_t>(rows * layout.row_cells()) + Lanes;
      buffer.assign(cells, 0.0);
      const std::int64_t b0 = layout.slab_first_bucket(s), b1 = layout.slab_first_bucket(s + 1), row0 = layout.bucket_row(b0);
      std::size_t busiest = 0;
      for (std::int64_t b = b0; b < b1; ++b)
        busiest = std::max(busiest, pts.bucket_start[static_cast<std::size_t>(b + 1)] - pts.bucket_start[static_cast<std::size_t>(b)]);
      if (busiest * static_cast<std::size_t>(overlap) <= kPlainContributions) {
        spread_slab<Dim, W, Lanes>(pts, pts.bucket_start[static_cast<std::size_t>(b0)],
                                   pts.bucket_start[static_cast<std::size_t>(b1)], row0, rows, layout, poly,
                                   buffer.data());
        continue;
      }
      // Crowded: spread chunks of at most kChunkPoints points into a scratch
      // buffer and merge each chunk's footprint into the slab by compensated sums.
      std::vector<double>& chunk = slab.chunk;
      std::vector<double>& correction = slab.correction;
      chunk.assign(cells, 0.0);  // kept zero outside the footprints being merged
      correction.assign(cells, 0.0);
      for (std::int64_t b = b0; b < b1; ++b) {
        const std::size_t first = pts.bucket_start[static_cast<std::size_t>(b)], last = pts.bucket_start[static_cast<std::size_t>(b + 1)];
        if (first == last) continue;
        const Footprint f = footprint(layout, b, row0, rows);
        for (std::size_t q = first; q < last; q += kChunkPoints) {
          spread_slab<Dim, W, Lanes>(pts, q, std::min(last, q + kChunkPoints), row0, rows, layout, poly, chunk.data());
          merge_footprint(f, layout, chunk.data(), buffer.data(), correction.data());
        }
      }
      for (std::size_t c = 0; c < cells; ++c) buffer[c] += correction[c];
    } catch (...) {
#if defined(_OPENMP)
#pragma omp critical(freqmc_fast_error)
#endif
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  fold_all<Dim>(buffers, layout, grid);
}

template <int Dim, int W = kMinWidth>
void spread_dispatch(int width, const SortedPoints<Dim>& pts, const SpreadLayout<Dim>& layout,
                     const KernelPolynomials& poly, std::vector<SlabBuffers>& buffers, double* grid) {
  if constexpr (W <= kMaxWidth) {
    if (width == W) return spread_all<Dim, W>(pts, layout, poly, buffers, grid);
    return spread_dispatch<Dim, W + 1>(width, pts, layout, poly, buffers, grid);
  } else {
    fail("kernel width ", width, " is outside [", kMinWidth, ", ", kMaxWidth, "]");
  }
}

}  // namespace detail

/// A plan for fast spectra on one grid at one accuracy. Reusable across patterns and
/// threads (operator() is const and thread-safe).
template <int Dim>
class FastSpectrum {
  static_assert(Dim >= 1 && Dim <= 3, "freqmc: the fast evaluator handles 1, 2 and 3 dimensions");

 public:
  static constexpr int dimension = Dim;

  /// Choices the cost model makes unless given.
  struct Options {
    /// Upsampling factor σ, one of 1.25, 1.5, 2, 2.5, 3; 0 lets the cost model choose.
    double upsampling = 0.0;
    /// How hard FFTW plans the transform (measure pays off when a plan serves many
    /// patterns; wisdom_only uses imported wisdom, see fftw::import_wisdom).
    fftw::Rigor rigor = fftw::Rigor::estimate;
  };

  /// `points` is the expected N, for the cost model (0: assume N = grid size).
  FastSpectrum(const FrequencyGrid<Dim>& grid, double tolerance, std::size_t points = 0, Options options = {})
      : grid_(grid), tolerance_(tolerance) {
    if (!(tolerance >= 1e-14 && tolerance <= 1e-2))
      detail::fail("fast spectrum tolerance ", tolerance, " must lie in [1e-14, 1e-2]");
    if (options.upsampling != 0.0 &&
        std::find(std::begin(detail::kUpsampling), std::end(detail::kUpsampling), options.upsampling) ==
            std::end(detail::kUpsampling))
      detail::fail("upsampling ", options.upsampling, " is not one of 1.25, 1.5, 2, 2.5, 3");
    params_ = detail::choose_spread_parameters(Dim, grid.bound(), points != 0 ? points : grid.size(), tolerance,
                                               options.upsampling);
    if (params_.fine == 0)
      detail::fail("the fast evaluator's fine grid for K = ", grid.bound(),
                   " exceeds FFTW's sizes or this machine's memory; use direct_spectrum");
    if (params_.error_bound > tolerance)
      detail::fail("the fast evaluator cannot reach tolerance ", tolerance, " on this grid (best: ",
                   params_.error_bound, "); use direct_spectrum");
    const int W = params_.kernel.width, lanes = (W + 3) / 4 * 4;
    const double bytes = detail::fast_memory_bytes(Dim, params_.fine, W);
    if (!(bytes < 0x1.0p63))
      detail::fail("the fast evaluator's fine grid of ", params_.fine, "^", Dim, " cells overflows the address space");
    detail::check_allocation(static_cast<std::size_t>(bytes), 1, "the fast evaluator's fine grid and slab buffers");
    poly_ = detail::KernelPolynomials(params_.kernel, lanes, detail::kernel_degree(W));
    deconvolution_ = detail::KernelTransform(params_.kernel).inverse_on_grid(grid.bound(), params_.fine);
    std::vector<int> dims(Dim, static_cast<int>(params_.fine));
    // 1-D: one FFTW plan (cached). 2-D and 3-D: batches of rank-1 transforms shared by
    // the threads, the bits independent of their number (fftw::BatchedRealTransform).
    if constexpr (Dim == 1)
      plan_ = fftw::plan(fftw::Kind::real_to_complex, dims, options.rigor);
    else
      batched_ = std::make_shared<const fftw::BatchedRealTransform>(dims, options.rigor);
  }

  const FrequencyGrid<Dim>& grid() const noexcept { return grid_; }
  double tolerance() const noexcept { return tolerance_; }
  /// The kernel's a-priori bound on |Ŝ_fast − Ŝ| / Σ|w_i| (≤ tolerance).
  double error_bound() const noexcept { return params_.error_bound; }
  int width() const noexcept { return params_.kernel.width; }
  double beta() const noexcept { return params_.kernel.beta; }
  double upsampling() const noexcept { return params_.upsampling; }
  std::int64_t fine_size() const noexcept { return params_.fine; }

  template <class Pattern>
  Spectrum<Dim> operator()(const Pattern& pattern) const {
    detail::require_pattern<Pattern>();
    static_assert(std::decay_t<Pattern>::dimension == Dim, "freqmc: the pattern's dimension is not the plan's");
    const auto view = detail::as_view(pattern);
    const std::int64_t n = params_.fine;
    const detail::SpreadLayout<Dim> layout(n, params_.kernel.width, poly_.lanes);
    detail::check_allocation(view.size(), sizeof(double) * (Dim + 1) + sizeof(std::uint32_t),
                             "the fast evaluator's sorted copy of the pattern");
    const auto workspace = acquire();
    detail::SpreadWorkspace<Dim>& ws = *workspace;
    const detail::WeightScale weights(view);
    detail::sort_by_bucket<Dim>(view, weights, layout, ws.sorted);
    const std::size_t real_size = Dim == 1 ? plan_->real_size() : batched_->real_size();
    const std::size_t complex_size = Dim == 1 ? plan_->complex_size() : batched_->complex_size();
    if (ws.fine.size() != real_size) ws.fine = fftw::AlignedArray<double>(real_size);
    if (ws.transformed.size() != complex_size) ws.transformed = fftw::AlignedArray<std::complex<double>>(complex_size);
    detail::spread_dispatch<Dim>(params_.kernel.width, ws.sorted, layout, poly_, ws.buffers, ws.fine.data());
    if constexpr (Dim == 1)
      plan_->execute(ws.fine.data(), ws.transformed.data());
    else
      batched_->execute(ws.fine.data(), ws.transformed.data());
    const std::complex<double>* const transformed = ws.transformed.data();

    Spectrum<Dim> out(grid_);
    const std::int64_t K = grid_.bound(), half = n / 2 + 1;
    Frequency<Dim> k;
    k.fill(-K);
    for (std::size_t flat = 0; flat < out.size(); ++flat, detail::next_frequency<Dim>(k, K)) {
      // B(k) at the FFT's index of k, or conj B(−k) when k_0 < 0 (not stored by r2c), and
      // on the line k_0 = 0 when −k comes first: so the output is exactly Hermitian.
      bool mirror = k[0] < 0;
      if (k[0] == 0)
        for (int j = 1; j < Dim; ++j)
          if (k[j] != 0) {
            mirror = k[j] < 0;
            break;
          }
      std::int64_t index = 0;
      double factor = 1.0;
      for (int j = Dim - 1; j >= 0; --j) {
        const std::int64_t kj = mirror ? -k[j] : k[j];
        const std::int64_t wrapped = kj < 0 ? kj + n : kj;
        index = index * (j == 0 ? half : n) + wrapped;
        factor *= deconvolution_[static_cast<std::size_t>(k[j] < 0 ? -k[j] : k[j])];
      }
      const std::complex<double> b = transformed[static_cast<std::size_t>(index)];
      out[flat] = weights.restore(factor * (mirror ? std::conj(b) : b));
    }
    return out;
  }

 private:
  using Workspace = detail::SpreadWorkspace<Dim>;
  /// A workspace from the pool (or a new one), returned to it when the handle dies.
  std::shared_ptr<Workspace> acquire() const {
    std::unique_ptr<Workspace> ws;
    {
      std::lock_guard<std::mutex> hold(pool_->mutex);
      if (!pool_->free.empty()) {
        ws = std::move(pool_->free.back());
        pool_->free.pop_back();
      }
    }
    if (!ws) ws = std::make_unique<Workspace>();
    std::shared_ptr<Pool> pool = pool_;
    return std::shared_ptr<Workspace>(ws.release(), [pool](Workspace* w) {
      std::lock_guard<std::mutex> hold(pool->mutex);
      pool->free.emplace_back(w);
    });
  }
  struct Pool {
    std::mutex mutex;
    std::vector<std::unique_ptr<Workspace>> free;
  };

  FrequencyGrid<Dim> grid_;
  double tolerance_;
  detail::SpreadParameters params_;
  detail::KernelPolynomials poly_;
  std::vector<double> deconvolution_;
  std::shared_ptr<const fftw::Plan> plan_;                        // 1-D
  std::shared_ptr<const fftw::BatchedRealTransform> batched_;    // 2-D, 3-D
  std::shared_ptr<Pool> pool_ = std::make_shared<Pool>();
};

namespace detail {

/// The plans fast_spectrum() made, by grid, tolerance and ⌈log2 N⌉ (the cost model's
/// choice depends on N only coarsely): repeated calls, a sweep's realizations, reuse
/// them as FFTW reuses its plans. Never destroyed (a static destroyed at exit could
/// outlive FFTW's own state or be used by another static's destructor).
template <int Dim>
struct FastPlanCache {
  std::mutex mutex;
  std::map<std::tuple<std::int64_t, double, int>, std::shared_ptr<const FastSpectrum<Dim>>> plans;
  static FastPlanCache& instance() {
    static FastPlanCache* const cache = new FastPlanCache;
    return *cache;
  }
};

/// The points count a cached plan is made for: N rounded up to a power of two.
inline std::size_t fast_plan_points(std::size_t n) noexcept {
  int log_n = 0;
  while ((std::size_t{1} << log_n) < n && log_n < 62) ++log_n;
  return std::size_t{1} << log_n;
}

template <int Dim>
std::shared_ptr<const FastSpectrum<Dim>> cached_fast_plan(const FrequencyGrid<Dim>& grid, double tol, std::size_t n) {
  FastPlanCache<Dim>& cache = FastPlanCache<Dim>::instance();
  const std::size_t planned = fast_plan_points(n);
  int log_n = 0;
  while ((std::size_t{1} << log_n) < planned) ++log_n;
  const auto key = std::make_tuple(grid.bound(), tol, log_n);
  {
    std::lock_guard<std::mutex> hold(cache.mutex);
    const auto it = cache.plans.find(key);
    if (it != cache.plans.end()) return it->second;
  }
  auto made = std::make_shared<const FastSpectrum<Dim>>(grid, tol, planned);
  std::lock_guard<std::mutex> hold(cache.mutex);
  return cache.plans.emplace(key, std::move(made)).first->second;
}

}  // namespace detail

/// The number of plans fast_spectrum() holds, in all dimensions.
inline std::size_t fast_plan_cache_size() {
  std::size_t count = 0;
  const auto add = [&count](auto& cache) {
    std::lock_guard<std::mutex> hold(cache.mutex);
    count += cache.plans.size();
  };
  add(detail::FastPlanCache<1>::instance());
  add(detail::FastPlanCache<2>::instance());
  add(detail::FastPlanCache<3>::instance());
  return count;
}

/// Releases the plans (and their workspaces) fast_spectrum() keeps, e.g. after a sweep
/// over many grids; plans still in use live on until their last evaluation ends.
inline void clear_fast_plan_cache() {
  const auto clear = [](auto& cache) {
    std::lock_guard<std::mutex> hold(cache.mutex);
    cache.plans.clear();
  };
  clear(detail::FastPlanCache<1>::instance());
  clear(detail::FastPlanCache<2>::instance());
  clear(detail::FastPlanCache<3>::instance());
}

/// Ŝ on the grid to within tol·Σ|w_i| by the non-uniform FFT, with a plan cached for
/// later calls on the same grid and tolerance (clear_fast_plan_cache() releases them).
template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
Spectrum<Dim> fast_spectrum(const Pattern& pattern, const FrequencyGrid<Dim>& grid, double tolerance) {
  return (*detail::cached_fast_plan<Dim>(grid, tolerance, detail::as_view(pattern).size()))(pattern);
}

}  // namespace freqmc
