// SPDX-License-Identifier: MIT
// freqmc/spectrum/fast/plan_cache.hpp — the plans fast_spectrum() keeps between calls,
// and fast_spectrum() itself (see spectrum/fast.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <tuple>
#include <vector>

#include "freqmc/core/shared_cache.hpp"
#include "freqmc/sequences/bits.hpp"
#include "freqmc/spectrum/fast/plan.hpp"

namespace freqmc {

namespace detail {

/// The plans fast_spectrum() made, by grid, tolerance and ⌈log2 N⌉ (the cost model's
/// choice depends on N only coarsely): repeated calls, a sweep's realizations, reuse
/// them as FFTW reuses its plans (core/shared_cache.hpp).
struct FastPlanTag {};
template <int Dim>
using FastPlanCache = SharedCache<FastPlanTag, std::tuple<std::int64_t, double, int>, FastSpectrum<Dim>>;

/// The points count a cached plan is made for: N rounded up to a power of two.
inline std::size_t fast_plan_points(std::size_t n) noexcept {
  int log_n = 0;
  while ((std::size_t{1} << log_n) < n && log_n < 62) ++log_n;
  return std::size_t{1} << log_n;
}

template <int Dim>
std::shared_ptr<const FastSpectrum<Dim>> cached_fast_plan(const FrequencyGrid<Dim>& grid, double tol, std::size_t n) {
  const std::size_t planned = fast_plan_points(n);  // a power of two
  return FastPlanCache<Dim>::instance().get(std::make_tuple(grid.bound(), tol, trailing_zeros64(planned)), [&] {
    return std::make_shared<const FastSpectrum<Dim>>(grid, tol, planned);
  });
}

}  // namespace detail

/// The number of plans fast_spectrum() holds, in all dimensions.
/// @return the count.
inline std::size_t fast_plan_cache_size() {
  return detail::FastPlanCache<1>::instance().size() + detail::FastPlanCache<2>::instance().size() +
         detail::FastPlanCache<3>::instance().size();
}

/// Releases the plans (and their workspaces) fast_spectrum() keeps, e.g. after a sweep
/// over many grids; plans still in use live on until their last evaluation ends.
inline void clear_fast_plan_cache() {
  detail::FastPlanCache<1>::instance().clear();
  detail::FastPlanCache<2>::instance().clear();
  detail::FastPlanCache<3>::instance().clear();
}

/// Ŝ on the grid to within tol·Σ|w_i| by the non-uniform FFT, with a plan cached for
/// later calls on the same grid and tolerance (clear_fast_plan_cache() releases them).
/// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim> (a static_assert says so).
/// @param pattern the pattern, Dim ≤ 3.
/// @param grid the frequencies ‖k‖∞ ≤ K.
/// @param tolerance tol: |Ŝ_fast(k) − Ŝ(k)| ≤ tol·Σ_i|w_i| for every k.
/// @pre 1e-14 ≤ tolerance ≤ 1e-2 (throws freqmc::invalid_argument; NaN too).
/// @pre a fine grid within FFTW's sizes and this machine's memory reaches the tolerance
///      (throws freqmc::invalid_argument: use direct_spectrum), and FFTW makes its plans
///      (throws fft_error).
/// @pre the pattern's sorted copy and the spectrum fit in this machine's memory (throws
///      freqmc::invalid_argument).
/// @return Ŝ on the grid, by the plan of (K, tol, N rounded up to a power of two).
template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
Spectrum<Dim> fast_spectrum(const Pattern& pattern, const FrequencyGrid<Dim>& grid, double tolerance) {
  return (*detail::cached_fast_plan<Dim>(grid, tolerance, detail::as_view(pattern).size()))(pattern);
}
}  // namespace freqmc
