// SPDX-License-Identifier: MIT
// freqmc/integrands/sampled.hpp — the spectrum of an integrand that has no closed form.
//
// Sampled at the M^Dim points m/M of a regular grid (the trapezoid rule on the torus),
//   f̂_M(k) = M^{−Dim} Σ_m f(m/M) e^{−2πi k·m/M} = Σ_{l ∈ Z^Dim} f̂(k + lM),
// one real-to-complex FFT. For ‖k‖∞ ≤ K this is exact when f has no frequency with a
// component of size ≥ M − K (the nearest alias k + lM is then out of f's band: the
// revised sampling theorem), otherwise off by the aliases f̂(k + lM), l ≠ 0.
// Sampled evaluates f at two resolutions, M and M' = 2M + 1, keeps the finer and
// reports max_{‖k‖∞≤K} |f̂_M(k) − f̂_M'(k)|: an estimate of the coarser grid's aliasing,
// and so, for integrands whose spectrum decays, an upper estimate of the finer one's.
// M and 2M + 1 share no factor, so an alias is common to both (and invisible to the
// estimate) only at offsets that are multiples of M(2M + 1); with M' = 2M every alias
// of the finer grid (offsets 2lM) would also be one of the coarser, and a frequency
// such as (3, 47) with M = 22 would be wrong in both and reported as exact.
// Discontinuous integrands alias slowly (|f̂| ~ 1/|k|): the estimate says so.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/integrands/detail.hpp"
#include "freqmc/spectrum/fftw.hpp"

namespace freqmc {
namespace integrands {

/// A callable with its spectrum f̂(k), ‖k‖∞ ≤ K, by FFT of its samples on a regular grid:
/// f̂_M(k) = M^{−Dim} Σ_m f(m/M) e^{−2πi k·m/M} = Σ_{l ∈ Z^Dim} f̂(k + lM), with an
/// estimate of the aliasing (M and 2M + 1 compared).
/// @tparam Dim the dimension, 1 to 3.
/// @tparam F the callable, double(const Point<Dim>&) or convertible to double.
template <int Dim, class F>
class Sampled {
  static_assert(Dim >= 1 && Dim <= 3, "freqmc: sampled integrands are 1-, 2- or 3-dimensional");

 public:
  /// The dimension, Dim.
  static constexpr int dimension = Dim;

  /// The largest M: the finer grid's 2M + 1 points per axis are an FFTW size, an int.
  static constexpr std::int64_t max_samples_per_axis = (std::int64_t{std::numeric_limits<int>::max()} - 1) / 2;

  /// The coefficients f̂(k), ‖k‖∞ ≤ K, from M^Dim and (2M + 1)^Dim samples; M = 0
  /// picks 4(K + 1). Refuses M ≤ 2K, M beyond max_samples_per_axis, sample counts
  /// beyond this machine's memory, an empty callable, and an f that is not finite at
  /// a sample (named) or whose transform overflows.
  /// @param f the function.
  /// @param K the band.
  /// @param M the coarser grid's samples per axis (0: 4(K + 1)).
  /// @pre f is not an empty std::function or a null pointer; 0 ≤ K < max_samples_per_axis/2;
  ///      M ≥ 0 (0: M = 4(K + 1)), M > 2K and M ≤ max_samples_per_axis (throws
  ///      freqmc::invalid_argument).
  /// @pre M^Dim and (2M + 1)^Dim samples, with as many complex outputs, fit in the address
  ///      space and in this machine's memory (throws freqmc::invalid_argument).
  /// @pre f finite at every sample, and the transforms finite (throws freqmc::invalid_argument).
  Sampled(F f, std::int64_t K, std::int64_t M = 0) : f_(std::move(f)), K_(K) {
    if (detail::is_null_callable(f_)) detail::fail("sampled integrand: the function is empty (null)");
    if (K < 0) detail::fail("sampled integrand band K = ", K, " must be ≥ 0");
    // M > 2K ≥ 0 and 2M + 1 ≤ INT_MAX bound K below max_samples_per_axis / 2.
    if (K >= max_samples_per_axis / 2)
      detail::fail("sampled integrand band K = ", K, " needs M > 2K samples per axis, and the finer grid's 2M + 1 ",
                   "must be an FFT size (at most 2^31 − 1): K must be below ", max_samples_per_axis / 2);
    if (M < 0) detail::fail("sampled integrand samples per axis M = ", M, " must be positive (or 0: 4(K + 1))");
    M_ = M != 0 ? M : std::min(4 * (K + 1), max_samples_per_axis);
    if (M_ <= 2 * K) detail::fail("sampled integrand needs M > 2K samples per axis; M = ", M_, ", K = ", K);
    if (M_ > max_samples_per_axis)
      detail::fail("sampled integrand samples per axis M = ", M_, ": the finer grid's 2M + 1 = ",
                   static_cast<std::uint64_t>(M_) * 2 + 1, " exceeds FFTW's largest size, 2^31 − 1");
    check_samples(M_);
    check_samples(fine_size());
    const auto coarse = transform(M_);
    fine_ = transform(fine_size());
    const FrequencyGrid<Dim> grid(K);
    for (std::size_t a = 0; a < grid.size(); ++a) {
      const Frequency<Dim> k = grid.frequency(a);
      const double difference = std::abs(lookup(coarse, M_, k) - lookup(fine_, fine_size(), k));
      if (!std::isfinite(difference))  // std::max would drop a NaN
        detail::fail("sampled integrand: the transform of f overflows at k = ", detail::text<Dim>(k),
                     " (|f| too large for the sums of its samples)");
      aliasing_ = std::max(aliasing_, difference);
    }
  }

  /// f(x); throws when f(x) is not finite.
  /// @param x the point.
  /// @pre f(x) is finite (throws freqmc::invalid_argument).
  /// @return f(x).
  double operator()(const Point<Dim>& x) const {
    const double v = static_cast<double>(f_(x));
    if (!std::isfinite(v)) detail::fail("sampled integrand: f(x) = ", v, " at x = ", detail::text<Dim>(x), " is not finite");
    return v;
  }

  /// f̂(k) from the (2M + 1)^Dim samples, for ‖k‖∞ ≤ K.
  /// @param k the frequency.
  /// @pre ‖k‖∞ ≤ K (throws freqmc::invalid_argument).
  /// @return f̂_{2M+1}(k).
  std::complex<double> coefficient(const Frequency<Dim>& k) const {
    if (detail::max_magnitude<Dim>(k) > static_cast<std::uint64_t>(K_))
      detail::fail("sampled integrand: frequency k = ", detail::text<Dim>(k), " has ‖k‖∞ = ",
                   detail::max_magnitude<Dim>(k), ", beyond the sampled band K = ", K_);
    return lookup(fine_, fine_size(), k);
  }
  /// f̂(0) by the trapezoid rule on (2M + 1)^Dim points.
  /// @return f̂_{2M+1}(0), real part.
  double integral() const { return coefficient(Frequency<Dim>{}).real(); }

  /// max_{‖k‖∞≤K} |f̂_M(k) − f̂_{2M+1}(k)|: the estimated aliasing of the sampling.
  /// @return the estimate.
  double aliasing_estimate() const noexcept { return aliasing_; }
  /// @return K.
  std::int64_t band() const noexcept { return K_; }
  /// @return the finer grid's samples per axis, 2M + 1.
  std::int64_t samples_per_axis() const noexcept { return fine_size(); }

 private:
  std::int64_t fine_size() const noexcept { return 2 * M_ + 1; }
  /// Refuses M^Dim samples (and as many complex outputs) beyond this machine's memory.
  static void check_samples(std::int64_t M) {
    std::size_t count = 1;
    for (int j = 0; j < Dim; ++j) {
      if (count > std::numeric_limits<std::size_t>::max() / static_cast<std::size_t>(M))
        detail::fail("sampled integrand: ", M, "^", Dim, " samples overflow the address space");
      count *= static_cast<std::size_t>(M);
    }
    detail::check_allocation(count, sizeof(double) + sizeof(std::complex<double>), "a sampled integrand's grid");
  }
  /// r2c of f on the M^Dim grid, scaled by M^{−Dim}; row-major with axis 0 contiguous.
  std::vector<std::complex<double>> transform(std::int64_t M) const {
    const auto plan = fftw::plan(fftw::Kind::real_to_complex, std::vector<int>(Dim, static_cast<int>(M)));
    fftw::AlignedArray<double> values(plan->real_size());
    fftw::AlignedArray<std::complex<double>> out(plan->complex_size());
    const double scale = 1.0 / std::pow(static_cast<double>(M), Dim);
    for (std::size_t flat = 0; flat < values.size(); ++flat) {
      Point<Dim> x;
      std::size_t rest = flat;
      for (int j = 0; j < Dim; ++j) {
        x[j] = static_cast<double>(rest % static_cast<std::size_t>(M)) / static_cast<double>(M);
        rest /= static_cast<std::size_t>(M);
      }
      const double v = static_cast<double>(f_(x));
      if (!std::isfinite(v))
        detail::fail("sampled integrand: f(x) = ", v, " at the sample x = ", detail::text<Dim>(x), " of the ", M,
                     "-point grid is not finite");
      values[flat] = v * scale;
    }
    plan->execute(values.data(), out.data());
    return {out.data(), out.data() + out.size()};
  }
  /// The coefficient of k in an r2c output of M per axis (conj of −k for k_0 < 0).
  static std::complex<double> lookup(const std::vector<std::complex<double>>& t, std::int64_t M, const Frequency<Dim>& k) {
    const bool mirror = k[0] < 0;
    std::int64_t index = 0;
    for (std::size_t j = Dim; j-- > 0;) {
      const std::int64_t kj = mirror ? -k[j] : k[j];
      index = index * (j == 0 ? M / 2 + 1 : M) + (kj < 0 ? kj + M : kj);
    }
    const std::complex<double> v = t[static_cast<std::size_t>(index)];
    return mirror ? std::conj(v) : v;
  }

  F f_;
  std::int64_t K_, M_ = 0;
  std::vector<std::complex<double>> fine_;
  double aliasing_ = 0.0;
};

/// f (any callable of a Point<Dim>) with its spectrum for ‖k‖∞ ≤ K sampled by FFT.
/// @param f the function.
/// @param K the band.
/// @param M the coarser grid's samples per axis (0: 4(K + 1)).
/// @pre as Sampled's constructor (throws freqmc::invalid_argument).
/// @return Sampled<Dim, F>(f, K, M).
template <int Dim, class F>
Sampled<Dim, F> sampled(F f, std::int64_t K, std::int64_t M = 0) {
  return Sampled<Dim, F>(std::move(f), K, M);
}

}  // namespace integrands
}  // namespace freqmc
