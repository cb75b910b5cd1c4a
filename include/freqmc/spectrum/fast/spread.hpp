// SPDX-License-Identifier: MIT
// freqmc/spectrum/fast/spread.hpp — spreading the sorted points onto the fine grid,
// slab by slab, with compensated merges where cells crowd, and the fold of the slabs
// (see spectrum/fast.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

#include "freqmc/core/parallel.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/sequences/cpu_dispatch.hpp"
#include "freqmc/spectrum/fast/bucket_sort.hpp"
#include "freqmc/spectrum/fast/quad.hpp"
#include "freqmc/spectrum/fftw.hpp"
#include "freqmc/spectrum/kernel.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace freqmc {
namespace detail {

/// Spreads the points of buckets [first, last) into the slab buffer whose row 0 is
/// row `row0` of the last axis and which holds `rows` rows. W taps per axis, padded to
/// Lanes (zero taps), in Lanes/4 quads.
/// Kernel values are computed for batches of kBatch points at once, so that the
/// Horner chains of different points overlap instead of waiting on each other.
/// Inlined into spread_slab's versions (one per target: see spread_slab).
template <int Dim, int W, int Lanes>
FREQMC_ALWAYS_INLINE void spread_slab_loop(const SortedPoints<Dim>& pts, std::size_t first, std::size_t last,
                                           std::int64_t row0, [[maybe_unused]] std::int64_t rows,
                                           const SpreadLayout<Dim>& layout, const KernelPolynomials& poly,
                                           double* buffer) {
  static_assert(Lanes % 4 == 0, "freqmc: the taps come in quads");
  constexpr int Q = Lanes / 4;
  constexpr auto kQuads = static_cast<std::size_t>(Q);
#if defined(__AVX512F__)
  // 32 vector registers: the batch's chains (kBatch × Q quads) in about 24.
  constexpr int kBatch = std::max(1, std::min(8, 24 / Q));
#else
  // 16 vector registers (AVX2, SSE, NEON): the Horner chains of one axis of the batch
  // (kBatch × Q quads) must fit in about 12, or they spill.
  constexpr int kBatch = std::max(1, std::min(8, 12 / Q));
#endif
  const double n = static_cast<double>(layout.n), half = 0.5 * W;
  const int degree = poly.degree;
  const double* const c = poly.coefficients.data();
  const std::int64_t P = layout.padded, H = layout.halo, row_cells = layout.row_cells();
  constexpr auto kSlots = static_cast<std::size_t>(kBatch);
  // Axis 0's taps stay quads (held in registers for its rows); the other axes' taps are
  // read one at a time, as row factors, so they are stored as doubles.
  constexpr auto kOther = static_cast<std::size_t>(Dim > 1 ? Dim - 1 : 1);
  Quad taps0[kSlots][kQuads];
  double taps[kOther][kSlots][std::size_t{Lanes}];
  for (std::size_t i = first; i < last; i += kBatch) {
    const int m = static_cast<int>(std::min<std::size_t>(kBatch, last - i));
    std::int64_t index[kSlots] = {};
    double offset[std::size_t{Dim}][kSlots] = {};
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
    // Each tap is Σ_r c_r·s^r (s the offset), by Horner's rule: t ← t·s + c_r.
    // The chains of one axis in a local array the compiler holds in registers (the
    // loops over b and q have constant counts and are unrolled).
    for (int j = 0; j < Dim; ++j) {
      Quad acc[kSlots][kQuads];
      FREQMC_UNROLL for (int b = 0; b < kBatch; ++b) FREQMC_UNROLL for (int q = 0; q < Q; ++q)
          load_quad(acc[b][q], c + degree * Lanes + 4 * q);
      for (int r = degree - 1; r >= 0; --r) {
        const double* const cr = c + r * Lanes;
        FREQMC_UNROLL for (int q = 0; q < Q; ++q) {
          Quad coefficient;
          load_quad(coefficient, cr + 4 * q);
          FREQMC_UNROLL for (int b = 0; b < kBatch; ++b) acc[b][q] = acc[b][q] * offset[j][b] + coefficient;
        }
      }
      FREQMC_UNROLL for (int b = 0; b < kBatch; ++b) FREQMC_UNROLL for (int q = 0; q < Q; ++q) {
        if (j == 0)
          taps0[b][q] = acc[b][q];
        else
          store_quad(taps[j - 1][b] + 4 * q, acc[b][q]);
      }
    }
    // buffer += w·taps_0 ⊗ taps_1 (⊗ taps_2): rows of axis 0's taps, each scaled.
    for (int b = 0; b < m; ++b) {
      double* const base = buffer + index[b];
      const double weight = pts.w(i + static_cast<std::size_t>(b));
      // Point b's axis-0 taps, loaded once for all its rows.
      Quad k0[kQuads];
      for (int q = 0; q < Q; ++q) k0[q] = taps0[b][q];
      auto add_row = [&](double* row, double a) {
        for (int q = 0; q < Q; ++q) {
          Quad cells;
          load_quad(cells, row + 4 * q);
          cells = cells + a * k0[q];
          store_quad(row + 4 * q, cells);
        }
      };
      if constexpr (Dim == 1) {
        add_row(base, weight);
      } else if constexpr (Dim == 2) {
        for (int r = 0; r < W; ++r) add_row(base + r * P, weight * taps[0][b][r]);
      } else {
        for (int r2 = 0; r2 < W; ++r2) {
          const double a2 = weight * taps[1][b][r2];
          for (int r1 = 0; r1 < W; ++r1) add_row(base + (r2 * P + r1) * P, a2 * taps[0][b][r1]);
        }
      }
    }
  }
}

#if FREQMC_CPU_DISPATCH
/// spread_slab_loop compiled for AVX2 and FMA (chosen at run time by spread_slab).
template <int Dim, int W, int Lanes>
FREQMC_TARGET_AVX2_FMA __attribute__((noinline)) void spread_slab_avx2(
    const SortedPoints<Dim>& pts, std::size_t first, std::size_t last, std::int64_t row0, std::int64_t rows,
    const SpreadLayout<Dim>& layout, const KernelPolynomials& poly, double* buffer) {
  spread_slab_loop<Dim, W, Lanes>(pts, first, last, row0, rows, layout, poly, buffer);
}
#endif

/// Spreads the points of buckets [first, last) into the slab buffer (spread_slab_loop):
/// in a build for a CPU without AVX2 (a generic x86-64 one), the loop's AVX2 + FMA
/// version where the running CPU has them. The taps (leftmost_tap) are the same
/// integers and offsets in both; the sums differ only by the fused roundings, within
/// the same bound.
template <int Dim, int W, int Lanes>
void spread_slab(const SortedPoints<Dim>& pts, std::size_t first, std::size_t last, std::int64_t row0,
                 std::int64_t rows, const SpreadLayout<Dim>& layout, const KernelPolynomials& poly, double* buffer) {
#if FREQMC_CPU_DISPATCH
  if (cpu_runs_avx2_fma()) return spread_slab_avx2<Dim, W, Lanes>(pts, first, last, row0, rows, layout, poly, buffer);
#endif
  spread_slab_loop<Dim, W, Lanes>(pts, first, last, row0, rows, layout, poly, buffer);
}

/// Adds a padded row (P = n + 2H + lanes cells, cell c belonging to (c − H) mod n) into
/// a row of n cells: three straight runs, no division. With `assign` the target's
/// first terms: its n cells are stored, not added to, and no zeroing pass is needed.
/// The sums are the same bits either way: a cell's terms are (0 + wrap) + own + tail
/// when added, own + wrap + tail when assigned, and 0 + x = x, x + y = y + x exactly.
inline void fold_row(const double* source, std::int64_t P, std::int64_t H, std::int64_t n, double* target,
                     bool assign) noexcept {
  if (assign) {
    std::copy(source + H, source + H + n, target);
    for (std::int64_t c = 0; c < H; ++c) target[n - H + c] += source[c];
  } else {
    for (std::int64_t c = 0; c < H; ++c) target[n - H + c] += source[c];
    for (std::int64_t c = 0; c < n; ++c) target[c] += source[H + c];
  }
  for (std::int64_t c = H + n; c < P; ++c) target[c - H - n] += source[c];
}

/// Adds one row of the last axis of a slab buffer (padded on the other axes) into a
/// row of the fine grid (n^(Dim−1) cells, axis 0 contiguous); with `assign`, the row's
/// first terms (in 3-D each line of the row is assigned by the first padded line that
/// folds onto it, in the order of the additions: the same bits as zeroing and adding).
template <int Dim>
void fold_buffer_row(const double* source, const SpreadLayout<Dim>& layout, double* target, bool assign) noexcept {
  const std::int64_t n = layout.n, P = layout.padded, H = layout.halo;
  if constexpr (Dim == 2) {
    fold_row(source, P, H, n, target, assign);
  } else {
    for (std::int64_t c1 = 0; c1 < P; ++c1) {
      const std::int64_t m1 = c1 < H ? n - H + c1 : c1 < H + n ? c1 - H : c1 - H - n;
      // Line m1 ≥ n − H is first reached from c1 = m1 − n + H < H, the others from their
      // own c1 = m1 + H.
      const bool first = assign && (c1 < H || (c1 < H + n && m1 < n - H));
      fold_row(source + c1 * P, P, H, n, target + m1 * n, first);
    }
  }
}

/// The part of a slab buffer the points of bucket b can touch: last-axis rows [r0, r1),
/// and on the padded axes cells [y0, y1) × [x0, x1) (3-D) or the whole padded width.
struct Footprint {
  std::int64_t r0, r1, y0, y1, x0, x1;
};
static_assert(sizeof(Footprint) == 48, "fast_memory_bytes counts 48 bytes per footprint");

/// v = `cells` zeros. Slabs change size with the points (SpreadLayout::balance): a buffer
/// kept from an evaluation where its slab was much larger is let go, so that the buffers
/// held stay about the n + S·W rows fast_memory_bytes counts.
inline void assign_zeros(std::vector<double>& v, std::size_t cells) {
  if (v.capacity() > 2 * cells + 4096) std::vector<double>().swap(v);
  v.assign(cells, 0.0);
}

/// One slab's buffers: the sum, and for crowded buckets a chunk and the compensation,
/// scratch that is zero between evaluations (merges clear the chunk, the final pass the
/// compensation) so that only the crowded buckets' footprints are touched; `crowded`
/// lists those footprints during an evaluation.
struct SlabBuffers {
  std::vector<double> sum, chunk, correction;
  std::vector<Footprint> crowded;
  bool scratch_clean = false;  // chunk and correction all zero (false until made, or after an interruption)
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
      bool first = true;  // the row's first terms are stored: no zeroing pass
      for (std::int64_t s = 0; s < slabs; ++s) {
        const std::int64_t row0 = slab_first_row(s), rows = layout.slab_rows(s);
        for (std::int64_t j = ((r - row0) % n + n) % n; j < rows; j += n) {
          fold_buffer_row<Dim>(buffers[static_cast<std::size_t>(s)].sum.data() + j * cells, layout, target, first);
          first = false;
        }
      }
      if (first) std::fill(target, target + grid_row, 0.0);  // (the slabs cover every row)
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
/// A bucket is spread plainly when it cannot put more than kPlainContributions terms
/// into a cell (its points × the buckets covering a cell; rounding then typically
/// √m·u ≤ 3·10^-14, below the least tolerance). A crowded bucket's points go in chunks of
/// at most kChunkPoints into a scratch buffer, merged by compensated sums over the
/// bucket's footprint: the cost is that of the crowded buckets, not of their slabs.
inline constexpr std::size_t kPlainContributions = 65536;
inline constexpr std::size_t kChunkPoints = 4096;

template <int Dim>
Footprint footprint(const SpreadLayout<Dim>& layout, std::int64_t b, std::int64_t row0, std::int64_t rows) {
  const std::int64_t P = layout.padded, step = SpreadLayout<Dim>::rows_per_bucket,
                     side = SpreadLayout<Dim>::columns_per_bucket;
  Footprint f{};
  f.r0 = layout.bucket_row(b) - row0;
  f.r1 = std::min(rows, f.r0 + step + layout.width + (Dim == 1 ? layout.lanes : 0));
  f.y0 = 0, f.y1 = 1;
  f.x0 = 0, f.x1 = 1;
  if constexpr (Dim >= 2) {
    const std::int64_t within = b % layout.sub_buckets;
    if constexpr (Dim == 3) {
      f.y0 = within / layout.cube_side * side;
      f.y1 = std::min(P, f.y0 + side + layout.width);
    }
    f.x0 = within % layout.cube_side * side;
    f.x1 = std::min(P, f.x0 + side + layout.width + layout.lanes);
  }
  return f;
}

/// Calls run(start, end) for each contiguous run of slab-buffer cells of a footprint.
template <int Dim, class Run>
void for_each_footprint_run(const Footprint& f, const SpreadLayout<Dim>& layout, Run&& run) {
  const std::int64_t row = layout.row_cells(), P = layout.padded;
  for (std::int64_t r = f.r0; r < f.r1; ++r)
    for (std::int64_t y = f.y0; y < f.y1; ++y) {
      const std::int64_t start = r * row + (Dim == 3 ? y * P : 0) + f.x0;
      run(start, start + (f.x1 - f.x0));
    }
}

/// sum += chunk (Neumaier, the rounding kept in correction) over the footprint, and
/// chunk = 0 there.
template <int Dim>
void merge_footprint(const Footprint& f, const SpreadLayout<Dim>& layout, double* chunk, double* sum,
                     double* correction) {
  for_each_footprint_run(f, layout, [&](std::int64_t start, std::int64_t end) {
    for (std::int64_t c = start; c < end; ++c) {
      const double s = sum[c], x = chunk[c], t = s + x;
      correction[c] += sum_rounding_error(s, x, t);
      sum[c] = t;
      chunk[c] = 0.0;
    }
  });
}

/// A crowded bucket: chunks of at most kChunkPoints of its points spread into the scratch
/// buffer, each merged into the slab's sum by compensated sums over the bucket's
/// footprint.
template <int Dim, int W, int Lanes>
void spread_crowded_bucket(const SortedPoints<Dim>& pts, std::int64_t s_index, std::int64_t b, std::int64_t row0, std::int64_t rows,
                           const SpreadLayout<Dim>& layout, const KernelPolynomials& poly, std::size_t cells,
                           SlabBuffers& slab, bool& scratch_ready) {
  if (!scratch_ready) {  // the slab's first crowded bucket in this evaluation
    if (!slab.scratch_clean || slab.chunk.size() != cells) {
      assign_zeros(slab.chunk, cells);
      assign_zeros(slab.correction, cells);
    }
    slab.scratch_clean = false;  // until the compensations are applied and cleared
    slab.crowded.clear();
    slab.crowded.reserve(static_cast<std::size_t>(layout.slab_first_bucket(s_index + 1) - layout.slab_first_bucket(s_index)));
    scratch_ready = true;
  }
  const std::size_t first = pts.bucket_start[static_cast<std::size_t>(b)], last = pts.bucket_start[static_cast<std::size_t>(b + 1)];
  const Footprint f = footprint(layout, b, row0, rows);
  slab.crowded.push_back(f);
  for (std::size_t q = first; q < last; q += kChunkPoints) {
    spread_slab<Dim, W, Lanes>(pts, q, std::min(last, q + kChunkPoints), row0, rows, layout, poly, slab.chunk.data());
    merge_footprint(f, layout, slab.chunk.data(), slab.sum.data(), slab.correction.data());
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
  const std::int64_t across = 1 + (W + SpreadLayout<Dim>::columns_per_bucket - 1) / SpreadLayout<Dim>::columns_per_bucket;
  const std::int64_t overlap = Dim == 3 ? reach * across * across : Dim == 2 ? reach * across : reach;
  buffers.resize(static_cast<std::size_t>(slabs));
  // The slabs taken largest first (SpreadLayout::balance's estimate), so that the last
  // ones the threads share are small (a row group that holds most points cannot be
  // split). The bits do not depend on the order: each slab has its own buffer, folded
  // in slab order.
  std::vector<std::int64_t> order(static_cast<std::size_t>(slabs));
  for (std::int64_t s = 0; s < slabs; ++s) order[static_cast<std::size_t>(s)] = s;
  if (layout.slab_work.size() == order.size())
    std::stable_sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b) {
      return layout.slab_work[static_cast<std::size_t>(a)] > layout.slab_work[static_cast<std::size_t>(b)];
    });
  FirstException error;
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (std::int64_t q = 0; q < slabs; ++q) {
    const std::int64_t s = order[static_cast<std::size_t>(q)];
    try {
      SlabBuffers& slab = buffers[static_cast<std::size_t>(s)];
      std::vector<double>& buffer = slab.sum;
      const std::int64_t rows = layout.slab_rows(s);
      const auto cells = static_cast<std::size_t>(rows * layout.row_cells()) + Lanes;
      assign_zeros(buffer, cells);
      const std::int64_t b0 = layout.slab_first_bucket(s), b1 = layout.slab_first_bucket(s + 1), row0 = layout.bucket_row(b0);
      // Buckets whose points could put more than kPlainContributions terms into a cell
      // (their count × the buckets covering a cell) are crowded; the others are spread
      // plainly. A cell then gets at most kPlainContributions plain terms, and from each
      // crowded bucket compensated merges of chunks of at most kChunkPoints points.
      const auto crowded = [&](std::int64_t b) {
        const std::size_t count = pts.bucket_start[static_cast<std::size_t>(b + 1)] - pts.bucket_start[static_cast<std::size_t>(b)];
        return count * static_cast<std::size_t>(overlap) > kPlainContributions;
      };
      bool scratch_ready = false;
      std::int64_t b = b0;
      while (b < b1) {
        std::int64_t e = b;
        while (e < b1 && !crowded(e)) ++e;  // a run of plain buckets, spread at once
        if (e > b)
          spread_slab<Dim, W, Lanes>(pts, pts.bucket_start[static_cast<std::size_t>(b)],
                                     pts.bucket_start[static_cast<std::size_t>(e)], row0, rows, layout, poly, buffer.data());
        for (b = e; b < b1 && crowded(b); ++b) spread_crowded_bucket<Dim, W, Lanes>(pts, s, b, row0, rows, layout, poly, cells, slab, scratch_ready);
      }
      // The compensations, where crowded buckets left them (zero elsewhere: added once,
      // then cleared, so that the scratch stays zero for the next evaluation).
      for (const Footprint& f : slab.crowded)
        for_each_footprint_run(f, layout, [&](std::int64_t start, std::int64_t end) {
          for (auto c = static_cast<std::size_t>(start); c < static_cast<std::size_t>(end); ++c) {
            buffer[c] += slab.correction[c];
            slab.correction[c] = 0.0;
          }
        });
      slab.crowded.clear();
      if (scratch_ready) slab.scratch_clean = true;
    } catch (...) {
      error.capture();
    }
  }
  error.rethrow();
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
}  // namespace freqmc
