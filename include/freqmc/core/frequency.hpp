// SPDX-License-Identifier: MIT
// freqmc/core/frequency.hpp — frequencies on the torus and spectra over them.
//
// Conventions (DESIGN §3): for k ∈ Z^Dim, an integrand has f̂(k) = ∫ f(x) e^{−2πi k·x} dx
// and a pattern Ŝ(k) = Σ_i w_i e^{−2πi k·x_i}.
//   FrequencyGrid<Dim>  all integer k with |k_j| ≤ K for every axis j;
//   FrequencyList<Dim>  any list of real frequency vectors (a Dim × M matrix);
//   Spectrum<Dim>       complex values on a grid, indexed by k (axis 0 varies fastest).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

#include "freqmc/core/error.hpp"

namespace freqmc {

/// An integer frequency vector k ∈ Z^Dim.
template <int Dim>
using Frequency = std::array<std::int64_t, std::size_t{Dim}>;

namespace detail {

/// |v| as an unsigned integer, exact for every int64 (|INT64_MIN| = 2^63 has no
/// signed representation).
constexpr std::uint64_t magnitude(std::int64_t v) noexcept {
  return v < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
}

/// ‖k‖∞ = max_j |k_j| as an unsigned integer, exact for every k.
template <int Dim>
std::uint64_t max_magnitude(const Frequency<Dim>& k) noexcept {
  std::uint64_t m = 0;
  for (auto kj : k) m = std::max(m, magnitude(kj));
  return m;
}

/// k written as (k_0, …, k_{Dim−1}) in an error message.
template <int Dim>
ComponentsText<Frequency<Dim>, Dim> text(const Frequency<Dim>& k) noexcept {
  return {k};
}

}  // namespace detail

/// ‖k‖∞ = max_j |k_j|, saturated at 2^63 − 1: a component INT64_MIN, whose magnitude
/// 2^63 is not an int64, gives 2^63 − 1, so that comparisons with any bound below
/// 2^63 − 1 (every grid's K) stay exact. detail::max_magnitude is exact everywhere.
/// @param k the frequency.
/// @return min(‖k‖∞, 2^63 − 1).
template <int Dim>
std::int64_t max_norm(const Frequency<Dim>& k) noexcept {
  const std::uint64_t m = detail::max_magnitude<Dim>(k);
  constexpr auto top = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  return static_cast<std::int64_t>(m > top ? top : m);
}

namespace detail {

/// Physical memory of this machine in bytes, or 0 when unknown.
inline std::size_t physical_memory() noexcept {
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGESIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page);
#endif
  return 0;
}

/// Refuses an allocation of `count` elements of `element_bytes` that overflows or
/// exceeds this machine's memory; `what` names it in the message.
inline void check_allocation(std::size_t count, std::size_t element_bytes, const char* what) {
  if (count > std::numeric_limits<std::size_t>::max() / element_bytes)
    fail(what, " of ", count, " elements of ", element_bytes, " bytes overflows the address space");
  const std::size_t bytes = count * element_bytes, memory = physical_memory();
  if (memory != 0 && bytes > memory)
    fail(what, " needs ", bytes, " bytes, more than this machine's ", memory, " bytes of memory");
}

/// Steps k to the next frequency of the grid ‖k‖∞ ≤ K in flat order (axis 0 fastest).
template <int Dim>
void next_frequency(Frequency<Dim>& k, std::int64_t K) noexcept {
  for (std::size_t j = 0; j < Dim && ++k[j] > K; ++j) k[j] = -K;
}

}  // namespace detail

/// All integer frequencies k with |k_j| ≤ K on every axis: (2K+1)^Dim of them.
/// @tparam Dim the dimension, at least 1.
template <int Dim>
class FrequencyGrid {
  static_assert(Dim >= 1, "freqmc: a FrequencyGrid needs a positive dimension");

 public:
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// Bound on K: phases k·x are exact for |k·x| < 2^50 (core/phase.hpp), with room
  /// for the 1-D evaluator's split k = k₀ + M k₁ and sums over Dim axes.
  static constexpr std::int64_t max_bound = std::int64_t{1} << 48;

  /// The grid ‖k‖∞ ≤ K.
  /// @param K the bound on every component.
  /// @pre 0 ≤ K ≤ max_bound = 2^48 (throws freqmc::invalid_argument).
  /// @pre (2K+1)^Dim fits in std::size_t (throws freqmc::invalid_argument).
  explicit FrequencyGrid(std::int64_t K) : K_(K) {
    if (K < 0 || K > max_bound)
      detail::fail("frequency bound K = ", K, " must lie in [0, 2^48]");
    const std::size_t side = static_cast<std::size_t>(2 * K + 1);
    std::size_t count = 1;
    for (int j = 0; j < Dim; ++j) {
      if (count > std::numeric_limits<std::size_t>::max() / side)
        detail::fail("a ", Dim, "-dimensional grid with K = ", K, " has (2K+1)^", Dim,
                     " frequencies, which overflows the address space");
      count *= side;
    }
    size_ = count;
  }

  /// @return the bound K.
  std::int64_t bound() const noexcept { return K_; }
  /// @return frequencies per axis, 2K + 1.
  std::size_t side() const noexcept { return static_cast<std::size_t>(2 * K_ + 1); }
  /// @return the number of frequencies, (2K+1)^Dim.
  std::size_t size() const noexcept { return size_; }

  /// ‖k‖∞ ≤ K, exact for every k (INT64_MIN included).
  /// @param k any frequency.
  /// @return whether k lies in the grid.
  bool contains(const Frequency<Dim>& k) const noexcept {
    return detail::max_magnitude<Dim>(k) <= static_cast<std::uint64_t>(K_);
  }

  /// Flat index of k (axis 0 varies fastest). Unchecked (FREQMC_ASSERT): k must lie
  /// in the grid; checked_index() throws otherwise. Unsigned arithmetic: a k outside
  /// gives a wrong index, never an overflow.
  /// @param k a frequency of the grid.
  /// @pre contains(k) (FREQMC_ASSERT).
  /// @return Σ_j (k_j + K)(2K+1)^j.
  std::size_t index(const Frequency<Dim>& k) const {
    FREQMC_ASSERT(contains(k));
    std::uint64_t flat = 0;
    for (std::size_t j = Dim; j-- > 0;)
      flat = flat * side() + (static_cast<std::uint64_t>(k[j]) + static_cast<std::uint64_t>(K_));
    return static_cast<std::size_t>(flat);
  }
  /// Flat index of k; throws for k outside the grid.
  /// @param k a frequency of the grid.
  /// @pre contains(k) (throws freqmc::invalid_argument).
  /// @return the flat index, as index().
  std::size_t checked_index(const Frequency<Dim>& k) const {
    if (!contains(k)) fail_outside(k);
    return index(k);
  }

  /// The frequency of flat index `flat` < size() (unchecked, FREQMC_ASSERT).
  /// @param flat a flat index.
  /// @pre flat < size() (FREQMC_ASSERT).
  /// @return the k with index(k) = flat.
  Frequency<Dim> frequency(std::size_t flat) const {
    FREQMC_ASSERT(flat < size_);
    Frequency<Dim> k{};
    for (std::size_t j = 0; j < Dim; ++j) {
      k[j] = static_cast<std::int64_t>(flat % side()) - K_;
      flat /= side();
    }
    return k;
  }

  /// Grids of the same dimension are equal when their bounds are.
  /// @param a a grid.
  /// @param b a grid.
  /// @return a.bound() == b.bound().
  friend bool operator==(const FrequencyGrid& a, const FrequencyGrid& b) noexcept { return a.K_ == b.K_; }
  /// @param a a grid.
  /// @param b a grid.
  /// @return a.bound() != b.bound().
  friend bool operator!=(const FrequencyGrid& a, const FrequencyGrid& b) noexcept { return a.K_ != b.K_; }

 private:
  [[noreturn]] void fail_outside(const Frequency<Dim>& k) const {
    detail::fail("frequency k = ", detail::text<Dim>(k), " has ‖k‖∞ = ", detail::max_magnitude<Dim>(k),
                 ", outside the grid ‖k‖∞ ≤ K = ", K_);
  }

  std::int64_t K_;
  std::size_t size_ = 0;
};

/// A non-empty list of real frequency vectors, one per column, each component finite
/// with magnitude below 2^48 (where phases k·x are exact, core/phase.hpp).
/// @tparam Dim the dimension, at least 1.
template <int Dim>
class FrequencyList {
  static_assert(Dim >= 1, "freqmc: a FrequencyList needs a positive dimension");

 public:
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// The frequencies, one per column.
  using Matrix = Eigen::Matrix<double, Dim, Eigen::Dynamic>;

  /// The frequencies given as columns.
  /// @param frequencies a Dim × M matrix, one frequency per column.
  /// @pre M ≥ 1 (throws freqmc::invalid_argument).
  /// @pre every component is finite with magnitude below 2^48 (throws
  ///      freqmc::invalid_argument).
  explicit FrequencyList(Matrix frequencies) : frequencies_(std::move(frequencies)) {
    if (frequencies_.cols() == 0) detail::fail("a frequency list needs at least one frequency (M = 0 columns)");
    for (Eigen::Index m = 0; m < frequencies_.cols(); ++m)
      for (int j = 0; j < Dim; ++j)
        if (!std::isfinite(frequencies_(j, m)) || std::abs(frequencies_(j, m)) >= 0x1.0p48)
          detail::fail("frequency ", m, ", component ", j, " is ", frequencies_(j, m),
                       ": components must be finite with magnitude below 2^48");
  }
  /// The integer frequencies ks, as a list.
  /// @param ks the frequencies.
  /// @pre ks is not empty (throws freqmc::invalid_argument).
  /// @pre every component has magnitude below 2^48 (throws freqmc::invalid_argument).
  explicit FrequencyList(const std::vector<Frequency<Dim>>& ks) : FrequencyList(to_matrix(ks)) {}

  /// @return the number of frequencies M.
  std::size_t size() const noexcept { return static_cast<std::size_t>(frequencies_.cols()); }
  /// @return the frequencies, one per column.
  const Matrix& frequencies() const noexcept { return frequencies_; }
  /// Component `axis` of frequency m (unchecked, FREQMC_ASSERT).
  /// @param axis the axis j.
  /// @param m the frequency's column.
  /// @pre 0 ≤ axis < Dim and m < size() (FREQMC_ASSERT).
  /// @return component j of frequency m.
  double component(int axis, std::size_t m) const {
    FREQMC_ASSERT(axis >= 0 && axis < Dim && m < size());
    return frequencies_(axis, static_cast<Eigen::Index>(m));
  }

 private:
  // Checked as integers, so that the message shows the value given, not its rounding.
  static Matrix to_matrix(const std::vector<Frequency<Dim>>& ks) {
    Matrix m(Dim, static_cast<Eigen::Index>(ks.size()));
    for (std::size_t c = 0; c < ks.size(); ++c)
      for (int j = 0; j < Dim; ++j) {
        const std::int64_t kj = ks[c][static_cast<std::size_t>(j)];
        if (detail::magnitude(kj) >= (std::uint64_t{1} << 48))
          detail::fail("frequency ", c, ", component ", j, " is ", kj, ": components must have magnitude below 2^48");
        m(j, static_cast<Eigen::Index>(c)) = static_cast<double>(kj);
      }
    return m;
  }
  Matrix frequencies_;
};

/// Complex values on a FrequencyGrid, indexed by k.
/// @tparam Dim the dimension.
template <int Dim>
class Spectrum {
 public:
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// A value Ŝ(k).
  using value_type = std::complex<double>;

  /// All zeros. Refuses grids larger than this machine's memory.
  /// @param grid the frequencies.
  /// @pre grid.size() complex values fit in the address space and in this machine's
  ///      physical memory (throws freqmc::invalid_argument).
  explicit Spectrum(const FrequencyGrid<Dim>& grid) : grid_(grid) {
    detail::check_allocation(grid.size(), sizeof(value_type), "a spectrum");
    values_.assign(grid.size(), value_type(0.0, 0.0));
  }

  /// @return the grid of frequencies.
  const FrequencyGrid<Dim>& grid() const noexcept { return grid_; }
  /// @return the number of values, grid().size().
  std::size_t size() const noexcept { return values_.size(); }

  /// @{
  /// Unchecked access (FREQMC_ASSERT in debug builds); at() checks.
  /// @param k a frequency of the grid.
  /// @pre grid().contains(k) (FREQMC_ASSERT).
  /// @return the value at k.
  value_type& operator()(const Frequency<Dim>& k) {
    FREQMC_ASSERT(grid_.contains(k));
    return values_[grid_.index(k)];
  }
  const value_type& operator()(const Frequency<Dim>& k) const {
    FREQMC_ASSERT(grid_.contains(k));
    return values_[grid_.index(k)];
  }
  /// @}
  /// @{
  /// Checked access: throws for k outside the grid.
  /// @param k a frequency of the grid.
  /// @pre grid().contains(k) (throws freqmc::invalid_argument).
  /// @return the value at k.
  value_type& at(const Frequency<Dim>& k) { return values_[grid_.checked_index(k)]; }
  const value_type& at(const Frequency<Dim>& k) const { return values_[grid_.checked_index(k)]; }
  /// @}
  /// @{
  /// Checked access by flat index: throws for flat ≥ size().
  /// @param flat a flat index (axis 0 varies fastest, FrequencyGrid::index()).
  /// @pre flat < size() (throws freqmc::invalid_argument).
  /// @return the value at grid().frequency(flat).
  value_type& at_index(std::size_t flat) { return values_[checked_flat(flat)]; }
  const value_type& at_index(std::size_t flat) const { return values_[checked_flat(flat)]; }
  /// @}

  /// @{
  /// @return the size() values in flat order (FrequencyGrid::index()).
  value_type* data() noexcept { return values_.data(); }
  const value_type* data() const noexcept { return values_.data(); }
  /// @}
  /// @{
  /// Unchecked access by flat index.
  /// @param flat a flat index (axis 0 varies fastest, FrequencyGrid::index()).
  /// @pre flat < size() (FREQMC_ASSERT).
  /// @return the value at grid().frequency(flat).
  value_type& operator[](std::size_t flat) {
    FREQMC_ASSERT(flat < values_.size());
    return values_[flat];
  }
  const value_type& operator[](std::size_t flat) const {
    FREQMC_ASSERT(flat < values_.size());
    return values_[flat];
  }
  /// @}

 private:
  std::size_t checked_flat(std::size_t flat) const {
    if (flat >= values_.size()) detail::fail("flat index ", flat, " is outside the spectrum of ", values_.size(), " values");
    return flat;
  }

  FrequencyGrid<Dim> grid_;
  std::vector<value_type> values_;
};

}  // namespace freqmc
