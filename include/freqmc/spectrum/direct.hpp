// SPDX-License-Identifier: MIT
// freqmc/spectrum/direct.hpp — the exact spectrum of a sum of weighted Diracs,
//   Ŝ(k) = Σ_i w_i e^{−2πi k·x_i},
// on a FrequencyGrid (all k with ‖k‖∞ ≤ K) and at any list of real frequencies.
//
// The grid case is a sequence of matrix products. With c_j = cos(2π k_j x_j) and
// s_j = sin(2π k_j x_j) for k_j ≥ 0, expanding Π_j (c_j − i σ_j s_j) gives, for
// every sign pattern σ, Ŝ(σ⊙k) = Σ_{T⊆axes} (−i)^{|T|} (Π_{j∈T} σ_j) P_T(k) with
// the 2^Dim real sums P_T(k) = Σ_i w_i Π_{j∉T} c_j Π_{j∈T} s_j. For Dim = 2 these
// are one real product [C_x; S_x]·diag(w)·[C_y; S_y]ᵀ of (2K+2) × N by N × (2K+2):
// 4(K+1)² multiply-adds per point for (2K+1)² frequencies, the least any product
// form can do (Ŝ(−k) = conj Ŝ(k) halves the information). Higher axes loop over
// their rows (scaling the weights); in 1-D the frequency is split, k = k₀ + M k₁
// with M ≈ √K, turning a run of frequencies into the same 2-factor product.
//
// Accuracy (DESIGN §4): the tables come from exact phase reduction (core/phase.hpp)
// every A rows and a rotation recurrence in between (drift at most a = 5(A − 1) + 2
// units u = 2^-53 per entry); each matrix product runs over B points, and chunks are
// added by compensated summation, so the error does not grow with N. With F table
// factors (F = 2 in 1-D, Dim otherwise) the worst case is
//   |Ŝ_computed(k) − Ŝ(k)| ≤ 2^{F/2}·(B + F·a)·u · Σ_i |w_i| (+ a few u),
// 9.1·10^-14 with A = 16, B = 256 (1-D, 2-D) and 7.5·10^-14 with A = 8, B = 128
// (3-D): below kDirectAccuracy = 1e-13·Σ|w_i| (measured: ~10^-17·Σ|w_i|). Beyond
// 3-D the bound grows like 2^{Dim/2}. The points are cut into a fixed number of
// segments (a function of the sizes only), each summed alone and then merged in
// order, and every matrix product runs on one thread with the same blocking
// (serial_product_transposed), so results are bit-identical with and without OpenMP,
// for any thread count, and from inside a caller's parallel region.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "freqmc/core/concepts.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/parallel.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/spectrum/weight_scale.hpp"

namespace freqmc {
namespace detail {

inline constexpr double kDirectAccuracy = 1e-13;  // |Ŝ error| / Σ|w_i|, Dim ≤ 3 (tested)
inline constexpr std::size_t kChunk = 256;        // B for Dim ≤ 2 and for frequency lists
inline constexpr std::int64_t kAnchorInterval = 16;  // A for Dim ≤ 2
inline constexpr std::size_t kMaxSegments = 16;      // fixed reduction tree, see above
inline constexpr std::size_t kAccumulatorBudget = std::size_t{256} << 20;  // bytes

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// res (rows × cols, column-major, leading dimension rows) = lhs · rhsᵀ, with lhs (rows ×
/// depth) and rhs (cols × depth) row-major, of outer strides `lhs_stride` and
/// `rhs_stride`: Eigen's GEMM kernel on one thread, always. Eigen's product operator
/// would split the product over omp_get_max_threads() (or Eigen::setNbThreads())
/// threads when it is not inside an active parallel region, and block the depth
/// differently for each count; the sums would then change their order, and their bits,
/// with the caller's thread settings. A template (Scalar is double), so that the GEMM
/// kernel is instantiated only in programs that compute a direct spectrum.
template <class Scalar>
void serial_product_transposed(Eigen::Index rows, Eigen::Index cols, Eigen::Index depth, const Scalar* lhs,
                               Eigen::Index lhs_stride, const Scalar* rhs, Eigen::Index rhs_stride, Scalar* res) {
  using Eigen::ColMajor;
  using Eigen::Dynamic;
  using Eigen::RowMajor;
  std::fill(res, res + rows * cols, Scalar(0));  // the kernel adds to res
  Eigen::internal::gemm_blocking_space<ColMajor, Scalar, Scalar, Dynamic, Dynamic, Dynamic, 1, false> blocking(
      rows, cols, depth, 1, true);
  // rhsᵀ is depth × cols column-major with leading dimension rhs_stride.
#if EIGEN_VERSION_AT_LEAST(3, 3, 90)
  Eigen::internal::general_matrix_matrix_product<Eigen::Index, Scalar, RowMajor, false, Scalar, ColMajor, false,
                                                 ColMajor, 1>::run(rows, cols, depth, lhs, lhs_stride, rhs, rhs_stride,
                                                                   res, 1, rows, Scalar(1), blocking);
#else
  Eigen::internal::general_matrix_matrix_product<Eigen::Index, Scalar, RowMajor, false, Scalar, ColMajor, false,
                                                 ColMajor>::run(rows, cols, depth, lhs, lhs_stride, rhs, rhs_stride, res,
                                                                rows, Scalar(1), blocking);
#endif
}

/// Rows [0, count) of `table` get cos(2π·step·k·x_i), rows [count, 2·count) get
/// sin(2π·step·k·x_i), for k = 0 … count−1 and i < b; each row is `stride` long.
/// Every `anchor`-th row is exact, the others rotate the previous one. `rc`, `rs` are
/// scratch of b doubles.
inline void trig_table(const double* x, std::size_t b, std::int64_t step, std::int64_t count,
                       double* table, std::size_t stride, double* rc, double* rs,
                       std::int64_t anchor = kAnchorInterval) noexcept {
  double* const cos_rows = table;
  double* const sin_rows = table + static_cast<std::size_t>(count) * stride;
  const double one_step = static_cast<double>(step);
  for (std::size_t i = 0; i < b; ++i) sincos_turn(phase(one_step, x[i]), rs[i], rc[i]);
  for (std::int64_t k = 0; k < count; ++k) {
    double* const ck = cos_rows + static_cast<std::size_t>(k) * stride;
    double* const sk = sin_rows + static_cast<std::size_t>(k) * stride;
    if (k % anchor == 0) {
      const double kk = static_cast<double>(step * k);  // exact: |step·k| < 2^53
      for (std::size_t i = 0; i < b; ++i) sincos_turn(phase(kk, x[i]), sk[i], ck[i]);
    } else {
      const double* const cp = ck - stride;
      const double* const sp = sk - stride;
      for (std::size_t i = 0; i < b; ++i) {
        ck[i] = cp[i] * rc[i] - sp[i] * rs[i];
        sk[i] = sp[i] * rc[i] + cp[i] * rs[i];
      }
    }
  }
}

/// Element-wise compensated accumulator of equal-length arrays.
class CompensatedArray {
 public:
  explicit CompensatedArray(std::size_t n = 0) : sum_(n, 0.0), correction_(n, 0.0) {}
  std::size_t size() const noexcept { return sum_.size(); }

  void add(const double* x) noexcept {
    double* const s = sum_.data();
    double* const c = correction_.data();
    const std::size_t n = sum_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double t = s[i] + x[i];
      c[i] += sum_rounding_error(s[i], x[i], t);
      s[i] = t;
    }
  }
  void merge(const CompensatedArray& other) noexcept {
    add(other.sum_.data());
    add(other.correction_.data());
  }
  double value(std::size_t i) const noexcept { return sum_[i] + correction_[i]; }

 private:
  std::vector<double> sum_, correction_;
};

/// How the grid product is factored: factor f covers frequencies step_f·κ,
/// κ ∈ [0, count_f), of axis axis_f. Factor 0 gives the product's rows, factor 1
/// its columns, factors ≥ 2 loop outside.
template <int Dim>
struct GridFactors {
  static constexpr int kFactors = Dim == 1 ? 2 : Dim;
  static constexpr std::size_t chunk = Dim >= 3 ? 128 : kChunk;             // B
  static constexpr std::int64_t anchor = Dim >= 3 ? 8 : kAnchorInterval;  // A
  std::array<int, std::size_t{kFactors}> axis{};
  std::array<std::int64_t, std::size_t{kFactors}> step{}, count{};

  explicit GridFactors(std::int64_t K) {
    if constexpr (Dim == 1) {
      // k = κ₀ + M κ₁ with κ₀ < M, κ₁ < L, M·L ≥ K + 1.
      const std::int64_t M = std::max<std::int64_t>(
          1, static_cast<std::int64_t>(std::ceil(std::sqrt(static_cast<double>(K + 1)))));
      const std::int64_t L = (K + 1 + M - 1) / M;
      axis = {0, 0};
      step = {1, M};
      count = {M, L};
    } else {
      for (std::size_t f = 0; f < Dim; ++f) {
        axis[f] = static_cast<int>(f);
        step[f] = 1;
        count[f] = K + 1;
      }
    }
  }
  std::size_t rows() const noexcept { return static_cast<std::size_t>(2 * count[0]); }
  std::size_t cols() const noexcept { return static_cast<std::size_t>(2 * count[1]); }
  std::size_t block() const noexcept { return rows() * cols(); }
  std::size_t outer() const noexcept {
    std::size_t n = 1;
    for (std::size_t f = 2; f < kFactors; ++f) n *= static_cast<std::size_t>(2 * count[f]);
    return n;
  }
  std::size_t total() const noexcept { return block() * outer(); }
};

/// Sums P (all 2^F real products, laid out block by block) over the chunks
/// [first, last) of the pattern into `acc`, with the weights scaled by `weights`.
template <int Dim, class View>
void accumulate_grid_products(const View& pattern, const WeightScale& weights, const GridFactors<Dim>& g,
                              std::size_t first, std::size_t last, CompensatedArray& acc) {
  constexpr int F = GridFactors<Dim>::kFactors;
  const std::size_t n = pattern.size(), B = GridFactors<Dim>::chunk;
  std::vector<double> x(static_cast<std::size_t>(Dim) * B), w(B), scale(B), rc(B), rs(B);
  std::array<std::vector<double>, std::size_t{F}> table;
  for (std::size_t f = 0; f < F; ++f) table[f].resize(static_cast<std::size_t>(2 * g.count[f]) * B);
  std::vector<double> weighted(static_cast<std::size_t>(2 * g.count[0]) * B);  // rows × depth, row-major
  std::vector<double> products(g.total());

  const auto rows = static_cast<Eigen::Index>(g.rows()), cols = static_cast<Eigen::Index>(g.cols());
  for (std::size_t chunk = first; chunk < last; ++chunk) {
    const std::size_t begin = chunk * B, b = std::min(B, n - begin);
    const auto depth = static_cast<Eigen::Index>(b);  // a short last chunk costs only its points
    for (int j = 0; j < Dim; ++j)
      for (std::size_t i = 0; i < b; ++i) x[static_cast<std::size_t>(j) * B + i] = pattern.coordinate(j, begin + i);
    for (std::size_t i = 0; i < b; ++i) w[i] = weights.scale(pattern.weight(begin + i));
    for (std::size_t f = 0; f < F; ++f)
      trig_table(&x[static_cast<std::size_t>(g.axis[f]) * B], b, g.step[f], g.count[f], table[f].data(), B,
                 rc.data(), rs.data(), GridFactors<Dim>::anchor);

    for (std::size_t o = 0; o < g.outer(); ++o) {
      // Weights times the rows of the outer factors selected by o.
      std::copy(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(b), scale.begin());
      std::size_t rest = o;
      for (std::size_t f = 2; f < F; ++f) {
        const std::size_t r = rest % static_cast<std::size_t>(2 * g.count[f]);
        rest /= static_cast<std::size_t>(2 * g.count[f]);
        const double* const t = table[f].data() + r * B;
        for (std::size_t i = 0; i < b; ++i) scale[i] *= t[i];
      }
      for (std::size_t r = 0; r < static_cast<std::size_t>(rows); ++r)
        for (std::size_t i = 0; i < b; ++i) weighted[r * b + i] = table[0][r * B + i] * scale[i];
      serial_product_transposed(rows, cols, depth, weighted.data(), depth, table[1].data(),
                                static_cast<Eigen::Index>(B), products.data() + o * g.block());
    }
    acc.add(products.data());
  }
}

/// All real products P for the whole pattern, summed in a fixed order.
template <int Dim, class View>
CompensatedArray grid_products(const View& pattern, const WeightScale& weights, const GridFactors<Dim>& g) {
  const std::size_t chunks = (pattern.size() + GridFactors<Dim>::chunk - 1) / GridFactors<Dim>::chunk;
  const std::size_t bytes = 2 * sizeof(double) * g.total();
  const std::size_t segments =
      std::max<std::size_t>(1, std::min({kMaxSegments, chunks, kAccumulatorBudget / bytes}));
  check_allocation(g.total(), 2 * sizeof(double) * (segments + 1), "the direct evaluator's accumulators");

  std::vector<CompensatedArray> partial(segments, CompensatedArray(g.total()));
  FirstException error;
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic, 1)
#endif
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(segments); ++s) {
    const auto seg = static_cast<std::size_t>(s);
    try {
      accumulate_grid_products<Dim>(pattern, weights, g, seg * chunks / segments, (seg + 1) * chunks / segments,
                                    partial[seg]);
    } catch (...) {
      error.capture();
    }
  }
  error.rethrow();
  for (std::size_t s = 1; s < segments; ++s) partial[0].merge(partial[s]);
  return std::move(partial[0]);
}

/// Ŝ on the grid from the real products (see the header comment), the weights' scale
/// restored.
template <int Dim>
void assemble_grid_spectrum(const CompensatedArray& P, const GridFactors<Dim>& g, const WeightScale& weights,
                            Spectrum<Dim>& out) {
  const std::int64_t K = out.grid().bound();
  const std::size_t rows = g.rows(), block = g.block();
  if constexpr (Dim == 1) {
    const std::int64_t M = g.count[0];
    const std::size_t n0 = static_cast<std::size_t>(g.count[0]), n1 = static_cast<std::size_t>(g.count[1]);
    for (std::int64_t k = 0; k <= K; ++k) {
      const std::size_t a = static_cast<std::size_t>(k % M), b = static_cast<std::size_t>(k / M);
      const auto at = [&](std::size_t r, std::size_t c) { return P.value(r + rows * c); };
      const double re = at(a, b) - at(a + n0, b + n1);
      const double im = -(at(a + n0, b) + at(a, b + n1));
      out[static_cast<std::size_t>(K + k)] = weights.restore(std::complex<double>(re, im));
      out[static_cast<std::size_t>(K - k)] = weights.restore(std::complex<double>(re, -im));
    }
  } else {
    Frequency<Dim> k;
    k.fill(-K);
    for (std::size_t flat = 0; flat < out.size(); ++flat) {
      double re = 0.0, im = 0.0;
      for (unsigned T = 0; T < (1u << Dim); ++T) {
        // Index of P_T(|k|) and the factor (−i)^{|T|} Π_{j∈T} σ_j.
        std::size_t r[std::size_t{Dim}];
        double cr = 1.0, ci = 0.0;
        for (std::size_t j = 0; j < Dim; ++j) {
          const std::size_t kappa = static_cast<std::size_t>(k[j] < 0 ? -k[j] : k[j]);
          const bool sine = (T >> j) & 1u;
          r[j] = kappa + (sine ? static_cast<std::size_t>(g.count[j]) : 0);
          if (sine) {
            const double sigma = k[j] < 0 ? -1.0 : 1.0;  // (cr + i ci)(−i σ)
            const double nr = sigma * ci, ni = -sigma * cr;
            cr = nr;
            ci = ni;
          }
        }
        std::size_t o = 0;
        for (std::size_t j = Dim - 1; j >= 2; --j) o = o * static_cast<std::size_t>(2 * g.count[j]) + r[j];
        const double p = P.value(r[0] + rows * r[1] + block * o);
        re += cr * p;
        im += ci * p;
      }
      out[flat] = weights.restore(std::complex<double>(re, im));
      next_frequency<Dim>(k, K);
    }
  }
}

/// The pattern as Dim contiguous coordinate arrays and a weight array (null: uniform),
/// read in place when the pattern is stored by axis, gathered otherwise.
template <int Dim>
class AxisArrays {
 public:
  template <class View>
  explicit AxisArrays(const View& pattern)
      : n_(pattern.size()), uniform_(pattern.weight(0)), weights_(pattern.weight_data()) {
    const auto& points = pattern.points();
    if (points.innerStride() == 1) {
      for (int j = 0; j < Dim; ++j) axis_[static_cast<std::size_t>(j)] = points.data() + j * points.outerStride();
    } else {
      check_allocation(n_, Dim * sizeof(double), "a by-axis copy of the pattern");
      copy_.resize(static_cast<std::size_t>(Dim) * n_);
      for (int j = 0; j < Dim; ++j) {
        for (std::size_t i = 0; i < n_; ++i) copy_[static_cast<std::size_t>(j) * n_ + i] = pattern.coordinate(j, i);
        axis_[static_cast<std::size_t>(j)] = copy_.data() + static_cast<std::size_t>(j) * n_;
      }
    }
  }
  std::size_t size() const noexcept { return n_; }
  const double* axis(int j) const noexcept { return axis_[static_cast<std::size_t>(j)]; }
  /// The weights, or null when every weight is `uniform_weight()`.
  const double* weights() const noexcept { return weights_; }
  double uniform_weight() const noexcept { return uniform_; }

 private:
  std::size_t n_;
  double uniform_;
  const double* weights_ = nullptr;
  std::array<const double*, std::size_t{Dim}> axis_{};
  std::vector<double> copy_;
};

/// Ŝ(ω) = Σ_i w_i e^{−2πi ω·x_i} at one real frequency ω, with the weights scaled by
/// `weights` (the caller restores the scale).
template <int Dim>
std::complex<double> spectrum_at(const double* omega, const AxisArrays<Dim>& pattern, const WeightScale& weights) {
  constexpr std::size_t kLanes = 8;
  const std::size_t n = pattern.size();
  const double* const given = pattern.weights();
  CompensatedSum re, im;
  double t[kChunk], s[kChunk], c[kChunk], w[kChunk];
  for (std::size_t begin = 0; begin < n; begin += kChunk) {
    const std::size_t b = std::min(kChunk, n - begin);
    for (std::size_t i = 0; i < b; ++i) {
      double x[std::size_t{Dim}];
      for (int j = 0; j < Dim; ++j) x[j] = pattern.axis(j)[begin + i];
      t[i] = phase<Dim>(omega, x);
    }
    for (std::size_t i = 0; i < b; ++i) sincos_turn(t[i], s[i], c[i]);
    for (std::size_t i = 0; i < b; ++i)
      w[i] = weights.scale(given != nullptr ? given[begin + i] : pattern.uniform_weight());
    // Fixed lanes: the same order whatever the compiler vectorizes.
    double lane_re[kLanes] = {}, lane_im[kLanes] = {};
    std::size_t i = 0;
    for (; i + kLanes <= b; i += kLanes)
      for (std::size_t l = 0; l < kLanes; ++l) {
        lane_re[l] += w[i + l] * c[i + l];
        lane_im[l] -= w[i + l] * s[i + l];
      }
    for (; i < b; ++i) {
      lane_re[0] += w[i] * c[i];
      lane_im[0] -= w[i] * s[i];
    }
    for (std::size_t l = 0; l < kLanes; ++l) {
      re.add(lane_re[l]);
      im.add(lane_im[l]);
    }
  }
  return {re.value(), im.value()};
}

}  // namespace detail

/// The exact spectrum Ŝ(k) = Σ_i w_i e^{−2πi k·x_i} of `pattern` on every k of `grid`.
/// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim> (a static_assert says so).
/// @param pattern the pattern.
/// @param grid the frequencies ‖k‖∞ ≤ K.
/// @pre the spectrum and the evaluator's accumulators fit in the address space and in this
///      machine's memory (throws freqmc::invalid_argument).
/// @return Ŝ on the grid, within kDirectAccuracy·Σ_i|w_i| = 1e-13·Σ_i|w_i| for Dim ≤ 3
///         (measured: ~1e-17·Σ_i|w_i|), the same bits for any thread count.
template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
Spectrum<Dim> direct_spectrum(const Pattern& pattern, const FrequencyGrid<Dim>& grid) {
  detail::require_pattern<Pattern>();
  const auto view = detail::as_view(pattern);
  const detail::WeightScale weights(view);
  Spectrum<Dim> out(grid);
  const detail::GridFactors<Dim> factors(grid.bound());
  const detail::CompensatedArray P = detail::grid_products<Dim>(view, weights, factors);
  detail::assemble_grid_spectrum<Dim>(P, factors, weights, out);
  return out;
}

/// The exact spectrum at each real frequency vector of `frequencies`.
/// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim> (a static_assert says so).
/// @param pattern the pattern.
/// @param frequencies the real frequencies ω_m.
/// @pre a by-axis copy of the pattern, when its view is not by axis, fits in the address
///      space and in this machine's memory (throws freqmc::invalid_argument).
/// @return Ŝ(ω_m) = Σ_i w_i e^{−2πi ω_m·x_i}, in the list's order.
template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
Eigen::VectorXcd direct_spectrum(const Pattern& pattern, const FrequencyList<Dim>& frequencies) {
  detail::require_pattern<Pattern>();
  const auto view = detail::as_view(pattern);
  const detail::WeightScale weights(view);
  const detail::AxisArrays<Dim> arrays(view);
  Eigen::VectorXcd out(static_cast<Eigen::Index>(frequencies.size()));
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (std::ptrdiff_t m = 0; m < static_cast<std::ptrdiff_t>(frequencies.size()); ++m) {
    double omega[std::size_t{Dim}];
    for (int j = 0; j < Dim; ++j) omega[j] = frequencies.component(j, static_cast<std::size_t>(m));
    out[m] = weights.restore(detail::spectrum_at<Dim>(omega, arrays, weights));
  }
  return out;
}

/// Ŝ(k) at one integer frequency.
/// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim> (a static_assert says so).
/// @param pattern the pattern.
/// @param k the frequency.
/// @pre |k_j| < 2^48 for every j (throws freqmc::invalid_argument).
/// @return Ŝ(k) = Σ_i w_i e^{−2πi k·x_i}.
template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
std::complex<double> direct_spectrum(const Pattern& pattern,
                                     const Frequency<std::decay_t<Pattern>::dimension>& k) {
  return direct_spectrum(pattern, FrequencyList<Dim>(std::vector<Frequency<Dim>>{k}))[0];
}

namespace detail {

/// The direct evaluator's speed in point-frequency terms per nanosecond, measured
/// (bench_direct_spectrum, one thread, AVX-512): 1-D, 2-D, 3-D.
inline constexpr double kDirectTermsPerNanosecond[3] = {8.0, 20.0, 13.0};

/// The direct evaluator's cost model: N·|grid| terms at the measured speed, in the
/// nanoseconds the fast evaluator's cost model counts (spectrum/spectrum.hpp compares them).
inline double direct_cost(int dim, std::size_t points, std::size_t frequencies) noexcept {
  const int axis = dim < 1 ? 0 : dim > 3 ? 2 : dim - 1;
  return static_cast<double>(points) * static_cast<double>(frequencies) / kDirectTermsPerNanosecond[axis];
}

}  // namespace detail

/// Ŝ on the grid, exactly: direct_spectrum(). With a tolerance (freqmc/fft.hpp), the
/// non-uniform FFT where it is faster.
/// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim> (a static_assert says so).
/// @param pattern the pattern.
/// @param grid the frequencies ‖k‖∞ ≤ K.
/// @pre as direct_spectrum() (throws freqmc::invalid_argument).
/// @return direct_spectrum(pattern, grid).
template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
Spectrum<Dim> spectrum(const Pattern& pattern, const FrequencyGrid<Dim>& grid) {
  return direct_spectrum(pattern, grid);
}

}  // namespace freqmc
