// SPDX-License-Identifier: MIT
// freqmc/spectrum/fast.hpp — the fast evaluator: a type-1 non-uniform FFT of a
// weighted-Dirac pattern, Ŝ(k) = Σ_i w_i e^{−2πi k·x_i} on a FrequencyGrid, to a
// requested accuracy
//   |Ŝ_fast(k) − Ŝ(k)| ≤ tol · Σ_i |w_i|  for every k,  tol ∈ [1e-14, 1e-2],
// guaranteed by an a-priori bound; a plan refuses a tolerance its best kernel does not
// reach (below 2·10^-14 in 1-D to 6·10^-14 in 3-D), and spectrum() then uses the exact
// evaluator.
//
// 1. Spread: b[m] = Σ_i w_i Π_j φ(n x_ij − m_j) on a fine grid of n ≥ 2σK cells per
//    axis, in the torus' own period-1 coordinates (grid position t = x·n, split exactly
//    by an fma: no radians, no lost digits). φ is the kernel of spectrum/kernel.hpp,
//    evaluated by fitted polynomials across its W taps in SIMD; W is a template
//    parameter of the spreading loop.
// 2. FFT: one real-to-complex transform (the weights are real: half the work of the
//    complex transforms general NUFFT libraries run), planned once per size; in 2-D and
//    3-D as batches of rank-1 transforms that threads share with results independent
//    of their number (fftw::BatchedRealTransform), the last pass only on the lines the
//    band ‖k‖∞ ≤ K reads.
// 3. Deconvolve: Ŝ(k) = B(k) / Π_j φ̂(k_j/n); negative k_0 from Ŝ(−k) = conj Ŝ(k).
//
// Points are bucket-sorted (512 rows in 1-D, tiles of 8 rows × 64 cells in 2-D, cubes of
// 8³ cells in 3-D), so that a bucket's footprint stays in the L1 cache, and spread slab
// by slab into private buffers then added in slab order; a bucket that could put more
// than 65 536 terms into a cell is spread in chunks merged by compensated sums. The
// slabs are a function of the sizes and of where the points lie (their count is fixed,
// their boundaries share out the work, fast/bucket_sort.hpp), never of the threads, so
// the result is the same for any number of OpenMP threads.
//
// The plan (FastSpectrum) chooses W and σ from the tolerance (the bounds of
// kernel_table.hpp) and the expected number of points (a cost model fitted to
// measurements), and is reused across patterns and threads: making it computes the
// deconvolution factors and the FFT plan once.
#pragma once
//
// The parts, one concept each: fast/cost.hpp (bounds, cost and memory models, the
// choice of W and σ), fast/bucket_sort.hpp (layout, taps, the sort), fast/spread.hpp
// (spreading and folding), fast/plan.hpp (FastSpectrum), fast/plan_cache.hpp
// (fast_spectrum() and its cached plans).

#include "freqmc/spectrum/fast/plan_cache.hpp"
