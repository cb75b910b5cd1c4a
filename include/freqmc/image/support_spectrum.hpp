// SPDX-License-Identifier: MIT
// freqmc/image/support_spectrum.hpp — the pattern's spectrum at the frequencies the image
// error needs: for each term (a, β) of the scene's support, the box of image frequencies
// a − m, m over [−SP, SP + P)^p (image/prediction.hpp). It is a matrix product,
//
//   Ŝ(a_t − m, β_t) = Σ_i [e^{2πi m·x_i}]·[w_i e^{−2πi(a_t·x_i + β_t·t_i)}] = (E·G)(m, t),
//
// E (M^p × N) the points' phasors over the box, G (N × terms) the weighted phasors of
// the terms, each from exactly reduced phases (core/phase.hpp) and sincos_turn: E's
// entries are products of one phasor per image axis, so N·(pM + terms) phasors and one
// GEMM of M^p·N·terms complex products, where the direct sum would take M^p·N·terms
// phasors. Accuracy: a phasor errs by at most (3.3 + 2)ε per axis (a phase rounding of
// ≤ 0.52 ε turns, 2π of it, and the sine's ulp), so an entry of E by p·5.3ε plus 2√2 ε per
// product of axes, and one of G by (3.3(p + q) + 3)ε·|w_i|; a complex product adds 2√2 ε and
// a dot product of N terms, in any order (the GEMM's blocking), N·2√2 ε·Σ|terms| (Higham,
// "Accuracy and Stability of Numerical Algorithms", §3.1). So |Ŝ error| ≤
// support_spectrum_accuracy(N, p, q)·Σ|w_i|.
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/image/scene.hpp"

namespace freqmc {

namespace detail {

/// The bound of the file comment: |Ŝ error| ≤ this · Σ|w_i|.
/// @param points N.
/// @param image_dims p.
/// @param integration_dims q.
/// @return (2√2·(N + p) + 8.6p + 3.3q + 3)·ε, rounded up.
inline double support_spectrum_accuracy(std::size_t points, int image_dims, int integration_dims) noexcept {
  const double eps = std::numeric_limits<double>::epsilon();
  return (2.83 * (static_cast<double>(points) + image_dims) + 8.6 * image_dims + 3.3 * integration_dims + 3.0) * eps;
}

/// Ŝ(a_t − m, β_t) for every term t and every m of the box [−SP, SP + P)^p, m's first
/// axis fastest: column t, row lin(m) (see the file comment).
/// @param pattern S over the joint domain, image axes first.
/// @param terms the support.
/// @param low −SP, the box's first m per axis.
/// @param span M = (2S + 1)P, the box's side.
template <int ImageDim, int IntegrationDim, class Pattern>
Eigen::MatrixXcd support_spectrum(const Pattern& pattern,
                                  const std::vector<SceneFrequency<ImageDim, IntegrationDim>>& terms,
                                  std::int64_t low, std::int64_t span) {
  constexpr int Dim = ImageDim + IntegrationDim;
  std::size_t rows = 1;
  for (int a = 0; a < ImageDim; ++a) rows *= static_cast<std::size_t>(span);
  const std::size_t cols = terms.size();
  check_allocation(rows * cols, 16, "the pattern's spectrum at the image error's frequencies");
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  const std::size_t n = pattern.size();
  if (n == 0 || cols == 0) return out;
  // Blocks of points keep E and G within a few MiB each.
  const std::size_t block = std::clamp<std::size_t>((std::size_t{1} << 18) / std::max(rows, cols), 8, 1024);
  Eigen::MatrixXcd E(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(std::min(block, n)));
  Eigen::MatrixXcd G(static_cast<Eigen::Index>(std::min(block, n)), static_cast<Eigen::Index>(cols));
  std::array<std::vector<std::complex<double>>, std::size_t{ImageDim}> axis;
  for (auto& v : axis) v.resize(static_cast<std::size_t>(span));
  for (std::size_t first = 0; first < n; first += block) {
    const std::size_t count = std::min(block, n - first);
    E.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(count));
    G.resize(static_cast<Eigen::Index>(count), static_cast<Eigen::Index>(cols));
    for (std::size_t i = 0; i < count; ++i) {
      const auto y = pattern.point(first + i);
      const double w = pattern.weight(first + i);
      double x[std::size_t{Dim}];
      for (int d = 0; d < Dim; ++d) x[d] = y[d];
      const auto column = static_cast<Eigen::Index>(i);
      // e^{2πi m·x} = Π_a e^{2πi m_a x_a}: one exactly reduced phasor per axis and m_a, the
      // box's entries their products.
      for (int a = 0; a < ImageDim; ++a)
        for (std::int64_t m = 0; m < span; ++m) {
          double s = 0, c = 0;
          sincos_turn(phase(static_cast<double>(m + low), x[a]), s, c);
          axis[static_cast<std::size_t>(a)][static_cast<std::size_t>(m)] = {c, s};
        }
      for (std::size_t lin = 0; lin < rows; ++lin) {
        std::complex<double> e = axis[0][lin % static_cast<std::size_t>(span)];
        if constexpr (ImageDim == 2) e *= axis[1][lin / static_cast<std::size_t>(span)];
        E(static_cast<Eigen::Index>(lin), column) = e;
      }
      for (std::size_t t = 0; t < cols; ++t) {
        double k[std::size_t{Dim}];
        for (int a = 0; a < ImageDim; ++a) k[a] = static_cast<double>(terms[t].image[static_cast<std::size_t>(a)]);
        for (int b = 0; b < IntegrationDim; ++b)
          k[ImageDim + b] = static_cast<double>(terms[t].integration[static_cast<std::size_t>(b)]);
        double s = 0, c = 0;
        sincos_turn(phase<Dim>(k, x), s, c);
        G(column, static_cast<Eigen::Index>(t)) = {w * c, -w * s};
      }
    }
    out.noalias() += E * G;
  }
  return out;
}

}  // namespace detail

}  // namespace freqmc
