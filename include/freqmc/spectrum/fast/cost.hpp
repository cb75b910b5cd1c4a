// SPDX-License-Identifier: MIT
// freqmc/spectrum/fast/cost.hpp — the fast evaluator's choice of kernel width and
// upsampling: error bounds, the cost and memory models, the parameters of a plan (see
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

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/spectrum/kernel.hpp"
#include "freqmc/spectrum/kernel_table.hpp"

namespace freqmc {
namespace detail {

/// What a fast plan needs: kernel, fine grid size per axis, a-priori error bound.
struct SpreadParameters {
  SpreadKernel kernel;
  double upsampling = 2.0;   // σ
  std::int64_t fine = 0;     // cells per axis, n ≥ 2σK (so |k|/n ≤ 1/(2σ), the table's ξ_max)
  double error_bound = 1.0;  // ≥ |Ŝ_fast − Ŝ| / Σ|w_i| (a priori, from kernel_table.hpp)
  double cost = 0.0;         // the cost model's estimate, in nanoseconds
};

/// The cost model (nanoseconds), fitted to timings of N = 10^6 points at every
/// tabulated σ (1-D 10^5 modes, 2-D 512², 3-D 64³; an AVX-512 Xeon, -O3 -march=native,
/// one thread): per point, sorting and taps; per Horner step across 4 taps; per kernel
/// row touched (a cache-bound cost: 1 ns in 2-D, 1.35 ns in 3-D); per 4 taps of a row;
/// FFTW's transform per cell, per log2(n), per pass along an axis; per cell of the fine
/// grid, zeroing the slab buffers and folding them into the grid (2 ns: the few-point
/// cases of bench/compare_nufft.py on an AVX2 EPYC, where those passes take a sixth of
/// the time).
struct SpreadCosts {
  double per_point = 15.0, polynomial_step = 0.1, row[3] = {0.0, 1.0, 1.35}, row_quad = 0.25,
         fft_cell_log = 0.3, grid_cell = 2.0;
};

/// The error bound of width W at upsampling table entry s in `dim` dimensions: per axis
/// the kernel's r_max plus what the polynomial fit adds (both from kernel_table.hpp);
/// (1 + per axis)^dim − 1 in all.
/// As expm1(dim·log1p(per axis)): no sum or product that a compiler could contract into
/// an FMA in one caller and not in another, so that a plan and its caller compare the same
/// bits against a tolerance (and it is accurate at 10^-14, where 1 + x has lost digits).
inline double kernel_error_bound(std::size_t s, int W, int dim) noexcept {
  const double per_axis = kKernelError[s][W - kMinWidth] + kKernelFitError[s][W - kMinWidth];
  return std::expm1(static_cast<double>(dim) * std::log1p(per_axis));
}

/// The memory (bytes) a plan of fine size n and width W holds per evaluation, beyond
/// the sorted pattern: the fine grid (real) and its transform (complex, n^{D−1}(n/2+1)),
/// and the slab buffers (SpreadLayout's sizes: S slabs of their rows + W (+ lanes in
/// 1-D) rows of padded^{D−1} cells, a row group more for each of the S − 1 boundaries
/// that may fall inside a group in 2-D and 3-D, + lanes cells), three buffers each (sum, chunk,
/// correction) when crowded, and a footprint record per crowded bucket. In doubles: no
/// overflow.
inline double fast_memory_bytes(int dim, std::int64_t n, int W) noexcept {
  const double nn = static_cast<double>(n), lanes = (W + 3) / 4 * 4;
  const double padded = nn + 2.0 * (W / 2 + 1) + lanes, rows_per_bucket = dim == 1 ? 512.0 : 8.0;
  const double groups = std::ceil(nn / rows_per_bucket);
  const double slabs = std::max(1.0, std::min({16.0, groups, std::floor(nn / (2.0 * (W + 4)))}));
  // (+ a row group per boundary inside a group, SpreadLayout::balance: 2-D and 3-D)
  const double slab_rows = nn + slabs * (W + (dim == 1 ? lanes : 0.0)) + (dim == 1 ? 0.0 : (slabs - 1) * rows_per_bucket);
  const double grid = std::pow(nn, dim) * 8.0 + std::pow(nn, dim - 1) * (std::floor(nn / 2.0) + 1.0) * 16.0;
  const double buffers = 3.0 * (slab_rows * (dim == 1 ? 1.0 : std::pow(padded, dim - 1)) + slabs * lanes) * 8.0;
  // The crowded buckets' footprints: at most one 48-byte record per bucket.
  const double cube_side = std::ceil(padded / (dim == 2 ? 64.0 : 8.0));  // SpreadLayout's tiles
  const double footprints = groups * (dim == 3 ? cube_side * cube_side : dim == 2 ? cube_side : 1.0) * 48.0;
  return grid + buffers + footprints;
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
    // The table bounds frequencies up to ξ_max = 1/(2σ) cycles per cell: n ≥ 2σK puts
    // the band's edge K/n there, and n ≥ 2K + 1 keeps ±K apart. (σ(2K + 1), σ cells more
    // than needed, made 1025² modes at σ = 2 a 2058² transform where 2048² serves.)
    const double wanted = std::max(std::ceil(2.0 * sigma * static_cast<double>(K)), 2.0 * static_cast<double>(K) + 1.0);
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
      // The FFT: a pass per axis, each cells·log2(n); the last (along axis 0) only on
      // the band's lines (fftw::BatchedRealTransform's kept), a share (K + 1)/(n/2 + 1)
      // of them in 2-D and (2K + 1)(K + 1)/(n(n/2 + 1)) in 3-D.
      const double nn = static_cast<double>(n), kk = static_cast<double>(K);
      const double band = dim == 1 ? 1.0 : dim == 2 ? std::min(1.0, (kk + 1) / (nn / 2 + 1))
                                                    : std::min(1.0, (2 * kk + 1) * (kk + 1) / (nn * (nn / 2 + 1)));
      const double passes = dim - 1 + band;
      const double cost =
          static_cast<double>(N) * (costs.per_point + dim * (W + 3.0) * quads * costs.polynomial_step +
                                    rows * (costs.row[dim - 1] + quads * costs.row_quad)) +
          cells * (costs.fft_cell_log * std::log2(nn) * passes + costs.grid_cell);
      if (cost < best.cost) best = {es_kernel(W, sigma), sigma, n, bound, cost};
      break;  // wider kernels at this σ only cost more
    }
  }
  return best.fine != 0 ? best : closest;
}

}  // namespace detail
}  // namespace freqmc
