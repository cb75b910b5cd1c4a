// SPDX-License-Identifier: MIT
// freqmc/spectrum/fast/plan.hpp — FastSpectrum, the plan: kernel, deconvolution
// and FFT made once, evaluated on any pattern by sort, spread, FFT and deconvolution
// (see spectrum/fast.hpp).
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

#include "freqmc/core/concepts.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/spectrum/fast/spread.hpp"
#include "freqmc/spectrum/fftw.hpp"

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace freqmc {

/// A plan for fast spectra on one grid at one accuracy. Reusable across patterns and
/// threads (operator() is const and thread-safe).
/// @tparam Dim the dimension, 1 to 3.
template <int Dim>
class FastSpectrum {
  static_assert(Dim >= 1 && Dim <= 3, "freqmc: the fast evaluator handles 1, 2 and 3 dimensions");

 public:
  /// The dimension, Dim.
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
  /// @param grid the frequencies ‖k‖∞ ≤ K.
  /// @param tolerance tol: |Ŝ_fast(k) − Ŝ(k)| ≤ tol·Σ_i|w_i| for every k.
  /// @param points the expected N.
  /// @param options the upsampling and FFTW's rigor.
  /// @pre 1e-14 ≤ tolerance ≤ 1e-2, and options.upsampling 0 or one of 1.25, 1.5, 2, 2.5, 3
  ///      (throws freqmc::invalid_argument).
  /// @pre a fine grid within FFTW's sizes and this machine's memory reaches the tolerance,
  ///      and its grid and slab buffers fit in this machine's memory (throws
  ///      freqmc::invalid_argument: use direct_spectrum).
  /// @pre FFTW makes the plans (throws fft_error).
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
    // the threads, the bits independent of their number (fftw::BatchedRealTransform),
    // the last pass only on the lines of the band ‖k‖∞ ≤ K that the output reads.
    if constexpr (Dim == 1)
      plan_ = fftw::plan(fftw::Kind::real_to_complex, dims, options.rigor);
    else
      batched_ = std::make_shared<const fftw::BatchedRealTransform>(dims, options.rigor, static_cast<int>(grid.bound()));
  }

  /// @return the grid.
  const FrequencyGrid<Dim>& grid() const noexcept { return grid_; }
  /// @return the tolerance asked for.
  double tolerance() const noexcept { return tolerance_; }
  /// The kernel's a-priori bound on |Ŝ_fast − Ŝ| / Σ|w_i| (≤ tolerance).
  /// @return the bound.
  double error_bound() const noexcept { return params_.error_bound; }
  /// @return the kernel's width W, in fine-grid cells.
  int width() const noexcept { return params_.kernel.width; }
  /// @return β of the kernel φ(z) = (e^{β(√(1 − (2z/W)²) − 1)} − e^{−β}) / (1 − e^{−β})
  ///         (Barnett, Magland & af Klinteberg 2019; spectrum/kernel.hpp).
  double beta() const noexcept { return params_.kernel.beta; }
  /// @return the upsampling factor σ.
  double upsampling() const noexcept { return params_.upsampling; }
  /// @return the fine grid's cells per axis, n.
  std::int64_t fine_size() const noexcept { return params_.fine; }

  /// Ŝ on the plan's grid: spread onto the fine grid, FFT, deconvolve,
  /// Ŝ(k) = B(k) / Π_j φ̂(k_j/n).
  /// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim> (a static_assert says so).
  /// @param pattern the pattern.
  /// @pre the pattern's sorted copy and the spectrum fit in this machine's memory (throws
  ///      freqmc::invalid_argument).
  /// @return Ŝ, within tolerance()·Σ_i|w_i| (error_bound()·Σ_i|w_i|) of the exact one,
  ///         the same bits for any thread count.
  template <class Pattern>
  Spectrum<Dim> operator()(const Pattern& pattern) const {
    detail::require_pattern<Pattern>();
    static_assert(std::decay_t<Pattern>::dimension == Dim, "freqmc: the pattern's dimension is not the plan's");
    const auto view = detail::as_view(pattern);
    const std::int64_t n = params_.fine;
    detail::SpreadLayout<Dim> layout(n, params_.kernel.width, poly_.lanes);
    detail::check_allocation(view.size(), sizeof(double) * (Dim + 1) + sizeof(std::uint32_t),
                             "the fast evaluator's sorted copy of the pattern");
    const auto workspace = acquire();
    detail::SpreadWorkspace<Dim>& ws = *workspace;
    const detail::WeightScale weights(view);
    detail::sort_by_bucket<Dim>(view, weights, layout, ws.sorted);
    layout.balance(ws.sorted.bucket_start);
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
    // B(k) at the FFT's index of k, or conj B(−k) when k_0 < 0 (not stored by r2c), and
    // on the line k_0 = 0 when −k comes first: so the output is exactly Hermitian. Row
    // by row along axis 0 (the output's fastest axis and the transform's halved one):
    // the other axes fix the row's offsets for k and for −k and their deconvolution.
    // Rows are independent (shared by OpenMP threads; the same bits for any number).
    const auto side = 2 * K + 1;
    const std::int64_t rows = static_cast<std::int64_t>(out.size()) / side;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (out.size() >= (std::size_t{1} << 16))
#endif
    for (std::int64_t row = 0; row < rows; ++row) {
      Frequency<Dim> k;  // the row's k_1 … k_{D−1} (k_1 fastest), k_0 running below
      k.fill(0);
      for (std::int64_t j = 1, rest = row; j < Dim; ++j, rest /= side) k[static_cast<std::size_t>(j)] = rest % side - K;
      std::int64_t plus = 0, minus = 0;  // the row's offsets in the transform, for k and −k
      double outer = 1.0;
      bool mirror_zero = false;  // k_0 = 0: mirrored when the first nonzero k_j is negative
      bool decided = false;
      for (std::size_t j = 1; j < Dim; ++j)
        if (!decided && k[j] != 0) {
          mirror_zero = k[j] < 0;
          decided = true;
        }
      for (std::size_t j = Dim; j-- > 1;) {
        plus = plus * n + (k[j] < 0 ? k[j] + n : k[j]);
        minus = minus * n + (k[j] > 0 ? n - k[j] : -k[j]);
        outer *= deconvolution_[static_cast<std::size_t>(k[j] < 0 ? -k[j] : k[j])];
      }
      plus *= half;
      minus *= half;
      std::complex<double>* const target = out.data() + row * side;
      for (std::int64_t k0 = -K; k0 <= K; ++k0) {
        const bool mirror = k0 < 0 || (k0 == 0 && mirror_zero);
        const std::int64_t a = k0 < 0 ? -k0 : k0;
        const std::complex<double> b = transformed[static_cast<std::size_t>((mirror ? minus : plus) + a)];
        const double factor = outer * deconvolution_[static_cast<std::size_t>(a)];
        target[k0 + K] = weights.restore(factor * (mirror ? std::conj(b) : b));
      }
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
}  // namespace freqmc
