// SPDX-License-Identifier: MIT
// freqmc/patterns/product.hpp — the tensor product of two patterns: all pairs
// (x_a, y_b) with weights w_a·v_b, so Ŝ(k, l) = Ŝ_1(k)·Ŝ_2(l). Tensor-product
// quadrature (Simpson × Simpson, Gauss × Gauss) in two or more dimensions.
#pragma once

#include <cstddef>

#include "freqmc/core/pattern.hpp"
#include "freqmc/patterns/detail.hpp"

namespace freqmc {
namespace patterns {

/// The tensor product: point a + N_1·b is (x_a, y_b), of weight w_a·v_b, so that
/// Ŝ(k, l) = Ŝ_1(k)·Ŝ_2(l).
/// @param first the pattern of the first D1 axes, N_1 points.
/// @param second the pattern of the last D2 axes, N_2 points.
/// @pre N_1·N_2 fits in Eigen::Index, and N_1·N_2·(D1 + D2 + 1) doubles in the address
///      space and in this machine's memory (throws freqmc::invalid_argument).
/// @return the N_1·N_2 points, with explicit weights.
template <int D1, int D2>
SamplingPattern<D1 + D2> product(const SamplingPattern<D1>& first, const SamplingPattern<D2>& second) {
  const std::size_t n1 = first.size(), n2 = second.size();
  if (n2 != 0 && n1 > static_cast<std::size_t>(Eigen::NumTraits<Eigen::Index>::highest()) / n2)
    detail::fail("a product of patterns of ", n1, " and ", n2, " points is too large");
  detail::check_pattern_size(n1 * n2, D1 + D2, 0, "a product of patterns");
  PointMatrix<D1 + D2> points(D1 + D2, static_cast<Eigen::Index>(n1 * n2));
  Eigen::VectorXd weights(static_cast<Eigen::Index>(n1 * n2));
  for (std::size_t b = 0; b < n2; ++b)
    for (std::size_t a = 0; a < n1; ++a) {
      const auto i = static_cast<Eigen::Index>(a + n1 * b);
      for (int j = 0; j < D1; ++j) points(j, i) = first.coordinate(j, a);
      for (int j = 0; j < D2; ++j) points(D1 + j, i) = second.coordinate(j, b);
      weights[i] = first.weight(a) * second.weight(b);
    }
  return SamplingPattern<D1 + D2>(std::move(points), std::move(weights));
}

}  // namespace patterns
}  // namespace freqmc
