// SPDX-License-Identifier: MIT
// freqmc/spectrum/spectrum.hpp — one entry point for Ŝ on a grid: it chooses the exact
// evaluator (direct.hpp) or the non-uniform FFT (fast.hpp) from the sizes and the
// requested accuracy.
//   spectrum(pattern, grid)       exact (direct.hpp), ~1e-17·Σ|w_i|
//   spectrum(pattern, grid, tol)  |error| ≤ tol·Σ|w_i|, whichever is faster; exact
//                                 when tol is 0 or below what the fast path reaches
// Part of the FFT module (freqmc/fft.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <algorithm>

#include "freqmc/spectrum/direct.hpp"
#include "freqmc/spectrum/fast.hpp"

namespace freqmc {

/// Ŝ on the grid to within tol·Σ|w_i|, by whichever evaluator the cost models say is
/// faster: the fast one when its bound reaches tol (tol ≥ 1e-14) and it costs less, the
/// exact one otherwise (tol = 0 included). The choice is made for the plan the fast path
/// then uses (the same points count, rounded as the plan cache rounds it, the same
/// tolerance, capped at 1e-2), so the two cannot disagree.
/// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim> (a static_assert says so).
/// @param pattern the pattern.
/// @param grid the frequencies ‖k‖∞ ≤ K.
/// @param tolerance tol: |Ŝ_computed(k) − Ŝ(k)| ≤ tol·Σ_i|w_i| for every k.
/// @pre tolerance ≥ 0 (throws freqmc::invalid_argument; NaN too).
/// @pre the chosen evaluator's arrays fit in this machine's memory (throws
///      freqmc::invalid_argument).
/// @return Ŝ on the grid.
template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
Spectrum<Dim> spectrum(const Pattern& pattern, const FrequencyGrid<Dim>& grid, double tolerance) {
  if (!(tolerance >= 0.0)) detail::fail("spectrum tolerance ", tolerance, " must be ≥ 0 (0: exact)");
  if constexpr (Dim <= 3) {
    if (tolerance >= 1e-14) {
      const std::size_t n = detail::as_view(pattern).size();
      const double tol = std::min(tolerance, 1e-2);
      const std::size_t planned = detail::fast_plan_points(n);
      const detail::SpreadParameters fast = detail::choose_spread_parameters(Dim, grid.bound(), planned, tol);
      if (fast.fine != 0 && fast.error_bound <= tol && fast.cost < detail::direct_cost(Dim, n, grid.size()))
        return (*detail::cached_fast_plan<Dim>(grid, tol, n))(pattern);
    }
  }
  return direct_spectrum(pattern, grid);
}

}  // namespace freqmc
