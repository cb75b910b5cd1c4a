// SPDX-License-Identifier: MIT
// freqmc/core/pattern.hpp — a sampling pattern is a sum of weighted Diracs,
//   S(x) = Σ_i w_i δ(x − x_i),   x_i ∈ [0,1)^Dim (the unit torus).
//
// SamplingPattern<Dim> owns its points (an Eigen Dim × N matrix stored row by
// row: each coordinate axis is one contiguous array, structure of arrays) and
// its weights (1/N each unless given). SamplingPatternView<Dim> reads a caller's
// buffers in place, in either layout. Both validate on construction: N > 0,
// finite coordinates in [0, 1), finite weights whose Σ|w_i| is finite (every
// spectrum value is bounded by it), matching sizes.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>

#include "freqmc/core/error.hpp"

namespace freqmc {

/// A point x ∈ [0,1)^Dim of the unit torus.
template <int Dim>
using Point = Eigen::Matrix<double, Dim, 1>;

/// Dim × N points, each axis contiguous (row-major).
template <int Dim>
using PointMatrix = Eigen::Matrix<double, Dim, Eigen::Dynamic, Eigen::RowMajor>;

/// Memory order of a caller's point buffer.
enum class PointLayout {
  by_axis,   ///< x_0 … x_{N−1} of axis 0, then axis 1, … (structure of arrays)
  by_point,  ///< all coordinates of point 0, then point 1, … (array of structures)
};

namespace detail {

/// x written as (x_0, …, x_{Dim−1}) in an error message.
template <int Dim>
ComponentsText<Point<Dim>, Dim> text(const Point<Dim>& x) noexcept {
  return {x};
}

inline void check_size(std::size_t n) {
  if (n == 0) fail("a sampling pattern needs at least one point (N = 0)");
}

inline std::size_t checked_point_index(std::size_t i, std::size_t n) {
  if (i >= n) fail("point index ", i, " is outside the pattern of N = ", n, " points");
  return i;
}

template <class Coordinate>
void check_points(int dim, std::size_t n, const Coordinate& coordinate) {
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < dim; ++j) {
      const double x = coordinate(j, i);
      if (!(x >= 0.0 && x < 1.0))  // false for NaN too
        fail("point ", i, ", coordinate ", j, " is ", x,
             ": coordinates must be finite and lie in [0, 1) (the unit torus)");
    }
}

template <class Weight>
void check_weights(std::size_t n, const Weight& weight) {
  double mass = 0.0;  // Σ|w_i|: overflows to +inf exactly when the sum exceeds the double range
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weight(i);
    if (!std::isfinite(w)) fail("weight ", i, " is ", w, ": weights must be finite");
    mass += std::abs(w);
    if (!std::isfinite(mass))
      fail("the weights' sum of magnitudes Σ|w_i| overflows at weight ", i, " = ", w,
           ": it must be finite (it bounds every spectrum value)");
  }
}

/// Refuses a caller's buffer of n points of `dim` coordinates that no address space
/// can hold (n·dim doubles overflow Eigen's signed index or the byte count).
inline void check_buffer_size(int dim, std::size_t n) {
  const auto limit = static_cast<std::size_t>(std::numeric_limits<std::ptrdiff_t>::max()) / sizeof(double) /
                     static_cast<std::size_t>(dim);
  if (n > limit)
    fail("a pattern view of N = ", n, " points of dimension ", dim, " needs N·", dim,
         " doubles, more than any address space holds");
}

}  // namespace detail

template <int Dim>
class SamplingPatternView;

/// An owning weighted-Dirac pattern.
/// @tparam Dim the dimension, at least 1.
template <int Dim>
class SamplingPattern {
  static_assert(Dim >= 1, "freqmc: a SamplingPattern needs a positive dimension");

 public:
/// The dimension, Dim.
  static constexpr int dimension = Dim;
/// The points x_i, one per column, each axis contiguous.
  using Points = PointMatrix<Dim>;

  /// Points with uniform weights 1/N.
/// @param points the Dim × N points x_i.
/// @pre N ≥ 1 (throws freqmc::invalid_argument).
/// @pre every coordinate is finite and lies in [0, 1) (throws freqmc::invalid_argument).
  explicit SamplingPattern(Points points) : points_(std::move(points)), uniform_(true) {
    detail::check_size(size());
    weights_ = Eigen::VectorXd::Constant(points_.cols(), 1.0 / static_cast<double>(size()));
    validate();
  }

  /// Points with explicit weights w_i (any finite reals: negative weights occur in
  /// quadrature, weights that do not sum to 1 in unnormalized importance sampling).
/// @param points the Dim × N points x_i.
/// @param weights the N weights w_i.
/// @pre N ≥ 1 and weights.size() = N (throws freqmc::invalid_argument).
/// @pre every coordinate is finite and lies in [0, 1) (throws freqmc::invalid_argument).
/// @pre every weight is finite, and so is Σ_i |w_i| (throws freqmc::invalid_argument).
  SamplingPattern(Points points, Eigen::VectorXd weights)
      : points_(std::move(points)), weights_(std::move(weights)), uniform_(false) {
    detail::check_size(size());
    if (weights_.size() != points_.cols())
      detail::fail("the pattern has ", points_.cols(), " points but ", weights_.size(), " weights");
    validate();
  }

/// @return the number of points N.
  std::size_t size() const noexcept { return static_cast<std::size_t>(points_.cols()); }
/// @return the Dim × N points.
  const Points& points() const noexcept { return points_; }
/// @return the N weights.
  const Eigen::VectorXd& weights() const noexcept { return weights_; }
  /// Coordinate `axis` of point i, weight i, point i: unchecked (FREQMC_ASSERT).
  /// @param axis the axis j.
  /// @param i the point's index.
  /// @pre 0 ≤ axis < Dim and i < size() (FREQMC_ASSERT).
  /// @return coordinate j of x_i.
  double coordinate(int axis, std::size_t i) const {
    FREQMC_ASSERT(axis >= 0 && axis < Dim && i < size());
    return points_(axis, static_cast<Eigen::Index>(i));
  }
  /// Weight i, unchecked.
  /// @param i the point's index.
  /// @pre i < size() (FREQMC_ASSERT).
  /// @return w_i.
  double weight(std::size_t i) const {
    FREQMC_ASSERT(i < size());
    return weights_[static_cast<Eigen::Index>(i)];
  }
  /// Point i, unchecked.
  /// @param i the point's index.
  /// @pre i < size() (FREQMC_ASSERT).
  /// @return x_i.
  Point<Dim> point(std::size_t i) const {
    FREQMC_ASSERT(i < size());
    return points_.col(static_cast<Eigen::Index>(i));
  }
  /// Point i; throws for i ≥ size().
  /// @param i the point's index.
  /// @pre i < size() (throws freqmc::invalid_argument).
  /// @return x_i.
  Point<Dim> at(std::size_t i) const { return point(detail::checked_point_index(i, size())); }
  /// True when built without explicit weights (every weight is 1/N).
  /// @return whether the weights are uniform.
  bool uniform_weights() const noexcept { return uniform_; }

  /// A view of this pattern's points and weights, without a copy or a check.
  /// @return a view over this pattern's own buffers (the pattern must outlive it).
  SamplingPatternView<Dim> view() const noexcept;

 private:
  void validate() const {
    detail::check_points(Dim, size(), [&](int j, std::size_t i) { return coordinate(j, i); });
    detail::check_weights(size(), [&](std::size_t i) { return weight(i); });
  }

  Points points_;
  Eigen::VectorXd weights_;
  bool uniform_;
};

/// A non-owning pattern over a caller's buffers (no copy). The buffers must
/// outlive the view. `weights` may be null: uniform weights 1/N.
/// @tparam Dim the dimension, at least 1.
template <int Dim>
class SamplingPatternView {
  static_assert(Dim >= 1, "freqmc: a SamplingPatternView needs a positive dimension");

 public:
/// The dimension, Dim.
  static constexpr int dimension = Dim;
/// The caller's points as a Dim × N matrix (the layout's strides).
  using Points = Eigen::Map<const PointMatrix<Dim>, Eigen::Unaligned,
                            Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>>;

  /// n points at `points` (n·Dim doubles in `layout`) and, unless `weights` is null,
  /// n weights. Refuses a null point buffer, n = 0, n·Dim doubles beyond any address
  /// space and a layout that is neither enumerator, before reading anything.
  /// @param points the caller's n·Dim coordinates; they must outlive the view.
  /// @param n the number of points N.
  /// @param layout the order of `points` in memory.
  /// @param weights n weights, or null for uniform weights 1/N; they must outlive the view.
  /// @pre points is not null, n ≥ 1, n·Dim doubles fit in an address space, and layout is
  ///      PointLayout::by_axis or by_point (throws freqmc::invalid_argument).
  /// @pre every coordinate is finite and lies in [0, 1) (throws freqmc::invalid_argument).
  /// @pre unless null, every weight is finite, and so is Σ_i |w_i| (throws
  ///      freqmc::invalid_argument).
  SamplingPatternView(const double* points, std::size_t n, PointLayout layout,
                      const double* weights = nullptr)
      : points_(map(points, n, layout)), weights_(weights), uniform_weight_(1.0 / static_cast<double>(n)) {
    detail::check_points(Dim, n, [&](int j, std::size_t i) { return coordinate(j, i); });
    if (weights_ != nullptr) detail::check_weights(n, [&](std::size_t i) { return weight(i); });
  }

  /// @return the number of points N.
  std::size_t size() const noexcept { return static_cast<std::size_t>(points_.cols()); }
  /// @return the Dim × N points, over the caller's buffer.
  const Points& points() const noexcept { return points_; }
  /// Coordinate `axis` of point i, weight i, point i: unchecked (FREQMC_ASSERT).
  /// @param axis the axis j.
  /// @param i the point's index.
  /// @pre 0 ≤ axis < Dim and i < size() (FREQMC_ASSERT).
  /// @return coordinate j of x_i.
  double coordinate(int axis, std::size_t i) const {
    FREQMC_ASSERT(axis >= 0 && axis < Dim && i < size());
    return points_(axis, static_cast<Eigen::Index>(i));
  }
  /// Weight i, unchecked.
  /// @param i the point's index.
  /// @pre i < size() (FREQMC_ASSERT).
  /// @return w_i (1/N when the weights are uniform).
  double weight(std::size_t i) const {
    FREQMC_ASSERT(i < size());
    return weights_ != nullptr ? weights_[i] : uniform_weight_;
  }
  /// Point i, unchecked.
  /// @param i the point's index.
  /// @pre i < size() (FREQMC_ASSERT).
  /// @return x_i.
  Point<Dim> point(std::size_t i) const {
    FREQMC_ASSERT(i < size());
    return points_.col(static_cast<Eigen::Index>(i));
  }
  /// Point i; throws for i ≥ size().
  /// @param i the point's index.
  /// @pre i < size() (throws freqmc::invalid_argument).
  /// @return x_i.
  Point<Dim> at(std::size_t i) const { return point(detail::checked_point_index(i, size())); }
  /// @return whether the weights are uniform (no weight array: 1/N each).
  bool uniform_weights() const noexcept { return weights_ == nullptr; }
  /// The caller's weight array, or null when the weights are uniform (1/N each).
  /// @return the weight array or null.
  const double* weight_data() const noexcept { return weights_; }

 private:
  // The checks that must precede the map (its size is a signed Eigen::Index).
  static Points map(const double* points, std::size_t n, PointLayout layout) {
    if (points == nullptr) detail::fail("the point buffer of a pattern view is null");
    detail::check_size(n);
    detail::check_buffer_size(Dim, n);
    if (layout != PointLayout::by_axis && layout != PointLayout::by_point)
      detail::fail("point layout ", static_cast<int>(layout), " is neither PointLayout::by_axis nor by_point");
    const auto N = static_cast<Eigen::Index>(n);
    using Stride = Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>;
    return Points(points, Dim, N, layout == PointLayout::by_axis ? Stride(N, 1) : Stride(1, Dim));
  }

  friend class SamplingPattern<Dim>;
  struct Trusted {};
  // For SamplingPattern::view(): the owner has validated already.
  SamplingPatternView(Trusted, const SamplingPattern<Dim>& owner) noexcept
      : points_(owner.points().data(), Dim, owner.points().cols(),
                Eigen::Stride<Eigen::Dynamic, Eigen::Dynamic>(owner.points().cols(), 1)),
        weights_(owner.uniform_weights() ? nullptr : owner.weights().data()),
        uniform_weight_(1.0 / static_cast<double>(owner.size())) {}

  Points points_;
  const double* weights_;
  double uniform_weight_;
};

template <int Dim>
SamplingPatternView<Dim> SamplingPattern<Dim>::view() const noexcept {
  return SamplingPatternView<Dim>(typename SamplingPatternView<Dim>::Trusted{}, *this);
}

}  // namespace freqmc
