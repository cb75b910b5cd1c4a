// SPDX-License-Identifier: MIT
// freqmc/image/moving_rectangle.hpp — a product of two edges (Durand 2011 §3): two moving
// boxes of an image × one integration axis, one across each image axis, f = f_A·f_B — a
// rectangle moving during the shutter, a bar in a soft shadow (the light's parameter as
// the axis), the product of scene_product(box_x, box_y).
//
// True image. Box A depends on x only through x_0 and box B through x_1; under the pixel
// filter (box or tent, a product over the axes) their offsets are independent given t,
// so with P_A(t), P_B(t) the 1-D box splines of each box's filter uniforms (the pixel's
// probability that the box covers it at time t),
//   I_j = ∫ (o_A + Δ_A P_A(t))·(o_B + Δ_B P_B(t)) w(t) dt.
// Between the times where a box spline's corner meets an edge of its box, the integrand is
// a polynomial of degree ≤ 2 + 2 + 1 (the tent's splines are quadratic, the hat linear):
// three Gauss–Legendre nodes per piece integrate it exactly, so the image is exact to the
// splines' double-double rounding and the sum's.
// Spectrum: ĝ(h_A n_A + h_B n_B, β) = b_A(h_A) b_B(h_B) Π_b Ŵ_b(h_A v_A + h_B v_B + β_b), the
// boxes' harmonics (MovingBox::harmonic), kept for |h_A|, |h_B| ≤ H and within R of the
// sheared line; Σ|ĝ| diverges, as for one edge.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "freqmc/core/double_double.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/gauss_legendre.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/image/image_setup.hpp"
#include "freqmc/image/moving_box.hpp"
#include "freqmc/image/scene.hpp"
#include "freqmc/image/scene_algebra.hpp"

namespace freqmc {

/// Two moving boxes, one across each image axis, multiplied (see the file comment).
class MovingRectangle {
 public:
  /// p.
  static constexpr int image_dimensions = 2;
  /// q.
  static constexpr int integration_dimensions = 1;
  /// p + q.
  static constexpr int dimension = 3;
  /// The setup it is analysed under.
  using Setup = ImageSetup<2, 1>;

  /// @param across_x the box whose direction is (n, 0).
  /// @param across_y the box whose direction is (0, n).
  /// @pre the directions are (n_A, 0) and (0, n_B), n_A, n_B ≠ 0 (throws freqmc::invalid_argument).
  MovingRectangle(MovingBox<2, 1> across_x, MovingBox<2, 1> across_y) : a_(std::move(across_x)), b_(std::move(across_y)) {
    if (a_.direction()[1] != 0 || b_.direction()[0] != 0)
      detail::fail("a product of two edges needs one across each image axis: directions (n, 0) and (0, n), not (",
                   a_.direction()[0], ", ", a_.direction()[1], ") and (", b_.direction()[0], ", ", b_.direction()[1], ")");
  }

  /// @param y the joint point.
  /// @return f_A(y)·f_B(y).
  double operator()(const Point<3>& y) const { return a_(y) * b_(y); }

  /// The true image (the file comment's piecewise-exact integral over t).
  /// @param setup the pixels, the box or tent filter, the weight.
  /// @pre the box or the tent filter (throws freqmc::invalid_argument).
  /// @return the P² pixel values, j_0 fastest.
  std::vector<double> true_image(const Setup& setup) const {
    if (setup.filter().shape() == FilterShape::gaussian)
      detail::fail("a moving rectangle's closed-form image needs the box or the tent filter, not the Gaussian");
    const std::int64_t P = setup.pixels();
    const Axis A = axis(a_, 0, setup), B = axis(b_, 1, setup);
    static const detail::GaussLegendreRule rule = detail::gauss_legendre_rule(3);
    const IntegrationWeight& w = setup.weight(0);
    std::vector<double> image(setup.pixel_count());
    std::vector<double> cuts;
    for (std::size_t index = 0; index < image.size(); ++index) {
      const auto j = setup.pixel(index);
      const double ca = A.centre(j[0], P), cb = B.centre(j[1], P);
      cuts.assign({0.0, 0.5, 1.0});
      A.breakpoints(ca, cuts);
      B.breakpoints(cb, cuts);
      std::sort(cuts.begin(), cuts.end());
      CompensatedSum sum;
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double t0 = cuts[k], t1 = cuts[k + 1];
        if (!(t1 > t0)) continue;
        for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
          const double t = t0 + (t1 - t0) * rule.nodes[i];
          const double fa = A.value(ca, t), fb = B.value(cb, t);
          sum.add((t1 - t0) * rule.weights[i] * fa * fb * w(t));
        }
      }
      image[index] = sum.value();
    }
    return image;
  }

  /// @param setup the pixels, filter and weights.
  /// @param cut H (each box's harmonics) and R (the window around the sheared line).
  /// @pre 0 ≤ H, R ≤ 2^20 and (2H + 1)²(2R + 1) ≤ 2^26 (throws freqmc::invalid_argument).
  /// @return the nonzero terms; mass and left_out infinite (an edge's).
  WeightedSpectrum<2, 1> weighted_spectrum(const Setup& setup, const SceneTruncation& cut) const {
    detail::check_truncation(cut);
    const double count = std::pow(static_cast<double>(2 * cut.harmonics + 1), 2) * static_cast<double>(2 * cut.weight_band + 1);
    if (count > 67108864.0) detail::fail("a moving rectangle's support of ", count, " terms is past 2^26");
    const double va = a_.velocity()[0], vb = b_.velocity()[0];
    WeightedSpectrum<2, 1> out;
    out.mass = out.left_out = std::numeric_limits<double>::infinity();
    for (std::int64_t ha = -cut.harmonics; ha <= cut.harmonics; ++ha) {
      const std::complex<double> ga = a_.harmonic(ha);
      for (std::int64_t hb = -cut.harmonics; hb <= cut.harmonics; ++hb) {
        const std::complex<double> gab = ga * b_.harmonic(hb);
        const double line = -(static_cast<double>(ha) * va + static_cast<double>(hb) * vb);
        const auto first = static_cast<std::int64_t>(std::ceil(line - static_cast<double>(cut.weight_band)));
        const auto last = static_cast<std::int64_t>(std::floor(line + static_cast<double>(cut.weight_band)));
        for (std::int64_t beta = first; beta <= last; ++beta) {
          // ν = h_A v_A + h_B v_B + β.
          const double nu = static_cast<double>(beta) - line;
          const std::complex<double> c = gab * setup.weight(0).transform(nu);
          if (c == std::complex<double>{}) continue;
          out.terms.push_back({{ha * a_.direction()[0], hb * b_.direction()[1]}, {beta}, c});
        }
      }
    }
    return out;
  }

 private:
  // One box along one image axis: its filter's uniforms along s = n x − v t − c.
  struct Axis {
    const MovingBox<2, 1>* box;
    int image_axis;
    detail::UniformSumBox spline;
    std::vector<double> corners;  // where the spline's pieces meet, relative to its centre
    double centre(std::int64_t j, std::int64_t P) const {  // s at t = 0 for pixel j
      const std::int64_t n = box->direction()[static_cast<std::size_t>(image_axis)];
      return detail::pixel_turn<1>({n}, {j}, P) - box->offset();
    }
    double value(double centre_at_zero, double t) const {
      const double v = box->velocity()[0];
      const detail::DoubleDouble c = detail::dd_sum({centre_at_zero, 0.0}, detail::dd_product({-v, 0.0}, t));
      return box->outside() + (box->inside() - box->outside()) * spline(c);
    }
    void breakpoints(double centre_at_zero, std::vector<double>& cuts) const {
      const double v = box->velocity()[0];
      if (v == 0.0) return;
      // centre(t) + corner ∈ Z or Z + a, t ∈ (0, 1): centre(t) = centre(0) − v t.
      for (double corner : corners)
        for (double edge : {0.0, box->width()}) {
          const double at0 = centre_at_zero + corner - edge, at1 = at0 - v;
          const auto lo = static_cast<std::int64_t>(std::floor(std::min(at0, at1)));
          const auto hi = static_cast<std::int64_t>(std::ceil(std::max(at0, at1)));
          for (std::int64_t z = lo; z <= hi; ++z) {
            const double t = (at0 - static_cast<double>(z)) / v;
            if (t > 0.0 && t < 1.0) cuts.push_back(t);
          }
        }
    }
  };
  static Axis axis(const MovingBox<2, 1>& box, int image_axis, const Setup& setup) {
    const double alpha = std::fabs(static_cast<double>(box.direction()[static_cast<std::size_t>(image_axis)])) /
                         static_cast<double>(setup.pixels());
    const bool tent = setup.filter().shape() == FilterShape::tent;
    const double alphas[2] = {alpha, alpha};
    Axis out{&box, image_axis, detail::UniformSumBox(alphas, tent ? 2 : 1, box.width()), {}};
    if (tent)
      out.corners = {-alpha, 0.0, alpha};
    else
      out.corners = {-0.5 * alpha, 0.5 * alpha};
    return out;
  }

  MovingBox<2, 1> a_, b_;
};

/// @param across_x an edge across the first image axis (direction (n, 0)).
/// @param across_y an edge across the second (direction (0, n)).
/// @pre as MovingRectangle's constructor (throws freqmc::invalid_argument).
/// @return their product, a moving rectangle.
inline MovingRectangle scene_product(MovingBox<2, 1> across_x, MovingBox<2, 1> across_y) {
  if (across_x.direction()[1] != 0 && across_y.direction()[1] == 0) std::swap(across_x, across_y);
  return MovingRectangle(std::move(across_x), std::move(across_y));
}

}  // namespace freqmc
