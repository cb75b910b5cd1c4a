// SPDX-License-Identifier: MIT
// The scenes of Durand (2011) §3 with edges (image/moving_box.hpp) and their algebra
// (image/scene_algebra.hpp): the spectrum against quadrature, the closed-form true image
// against its Fourier series, the shear of the spectrum, the factories against the
// penumbra's ramp, the image error's identity on an edge, and bad input.
#include <catch2/catch.hpp>

#include <freqmc/core/gauss_legendre.hpp>
#include <freqmc/core/random.hpp>
#include <freqmc/image/image_pattern.hpp>
#include <freqmc/image/image_spectrum.hpp>
#include <freqmc/image/moving_box.hpp>
#include <freqmc/image/moving_texture.hpp>
#include <freqmc/image/pixel_variance.hpp>
#include <freqmc/image/prediction.hpp>
#include <freqmc/image/render.hpp>
#include <freqmc/image/scene_algebra.hpp>
#include <freqmc/image/textured_box.hpp>
#include <freqmc/image/moving_rectangle.hpp>
#include <freqmc/samplers/poisson.hpp>
#include <freqmc/samplers/sobol.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>
#include <vector>

using namespace freqmc;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = 3.14159265358979323846;

// ∫_0^1 [frac(n x − s) < a] e^{−2πimx} dx by the intervals of the set, in closed form:
// for n > 0 the set over [s/n, s/n + 1) is ∪_j [(j + s)/n, (j + s + a)/n); for n < 0,
// frac(−u) < a is frac(u) ∈ [1 − a, 1) up to a null set, with u = |n| x + s.
std::complex<double> stripe_integral(std::int64_t n, double s, double a, std::int64_t m) {
  const double nn = static_cast<double>(std::abs(n));
  const double start = n > 0 ? s : 1.0 - a - s;
  std::complex<double> sum = 0.0;
  for (std::int64_t j = 0; j < std::abs(n); ++j) {
    const double x0 = (static_cast<double>(j) + start) / nn, x1 = x0 + a / nn;
    if (m == 0) {
      sum += x1 - x0;
    } else {
      const double w = 2 * kPi * static_cast<double>(m);
      sum += (std::polar(1.0, -w * x0) - std::polar(1.0, -w * x1)) / std::complex<double>(0.0, w);
    }
  }
  return sum;
}

// ĝ(m, β) of a 1-D box moving over one integration axis by Gauss–Legendre in t (the
// x-integral above is entire in t; the hat is split at its kink): 200 nodes per piece
// integrate its ≤ 60 cycles to rounding, 400 ε·max|integrand|.
std::complex<double> quadrature_coefficient(std::int64_t n, double c, double a, double v, WeightShape shape,
                                            std::int64_t m, std::int64_t beta) {
  const auto rule = detail::gauss_legendre_rule(200);
  const IntegrationWeight w(shape);
  std::complex<double> sum = 0.0;
  for (int piece = 0; piece < 2; ++piece)
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double t = 0.5 * (piece + rule.nodes[i]);
      const double weight = 0.5 * rule.weights[i] * w(t);
      sum += weight * stripe_integral(n, v * t + c, a, m) * std::polar(1.0, -2 * kPi * static_cast<double>(beta) * t);
    }
  return sum;
}

// The bounds of the series below: |ĝ_k| ≤ |Δ|/(π|k|), and per factor the window's
// decay, uniform/box min(1, 1/(π|ν|)), hat min(1, 4/(π²ν²)), tent min(1, 1/(πν)²).
double decay(double nu, int power, double constant) {
  const double a = std::fabs(nu);
  return a == 0 ? 1.0 : std::min(1.0, constant / std::pow(kPi * a, power));
}

// The true image of a moving box by its Fourier series,
//   I(x_j) = Σ_k ĝ(kn, 0) ℓ̂(kn) e^{2πi k n·x_j},
// (scene.hpp's finite image with ĝ at β = 0 in place of f̂ ŵ), |k| ≤ K, and a bound on
// what it leaves out and on its rounding.
template <int p, int q>
struct Series {
  std::vector<double> image;
  double bound = 0;
};
template <int p, int q>
Series<p, q> series_image(const MovingBox<p, q>& f, const ImageSetup<p, q>& setup, std::int64_t K, double contrast,
                          std::size_t stride) {
  const std::int64_t P = setup.pixels();
  const auto& n = f.direction();
  const auto& v = f.velocity();
  auto term_bound = [&](std::int64_t k) {
    const double kd = static_cast<double>(k);
    double b = std::fabs(contrast) / (kPi * std::fabs(kd));
    for (int a = 0; a < p; ++a) {
      const double nu = kd * static_cast<double>(n[static_cast<std::size_t>(a)]) / static_cast<double>(P);
      b *= setup.filter().shape() == FilterShape::tent ? decay(nu, 2, 1.0) : decay(nu, 1, 1.0);
    }
    for (int c = 0; c < q; ++c) {
      const double nu = kd * v[static_cast<std::size_t>(c)];
      b *= setup.weight(c).shape() == WeightShape::hat ? decay(0.5 * nu, 2, 1.0) : decay(nu, 1, 1.0);
    }
    return b;
  };
  // The decay exponent γ of term_bound far out: 1 + one per box/uniform factor, two per
  // tent/hat factor with a nonzero shear.
  double gamma = 1;
  for (int a = 0; a < p; ++a)
    if (n[static_cast<std::size_t>(a)] != 0) gamma += setup.filter().shape() == FilterShape::tent ? 2 : 1;
  for (int c = 0; c < q; ++c)
    if (v[static_cast<std::size_t>(c)] != 0) gamma += setup.weight(c).shape() == WeightShape::hat ? 2 : 1;
  double tail = 0;
  const std::int64_t far = 64 * K;
  for (std::int64_t k = K + 1; k <= far; ++k) tail += 2 * term_bound(k);
  tail += 2 * term_bound(far) * static_cast<double>(far) / (gamma - 1);
  std::vector<std::complex<double>> g(static_cast<std::size_t>(2 * K + 1));
  std::vector<double> window(g.size());
  double mass = 0;
  for (std::int64_t k = -K; k <= K; ++k) {
    g[static_cast<std::size_t>(k + K)] = f.coefficient(setup.weights(), k, {});
    std::array<std::int64_t, std::size_t{p}> m{};
    for (int a = 0; a < p; ++a) m[static_cast<std::size_t>(a)] = k * n[static_cast<std::size_t>(a)];
    window[static_cast<std::size_t>(k + K)] = setup.filter_spectrum(m);
    double vmax = 1;
    for (double x : v) vmax = std::max(vmax, std::fabs(x));
    // The coefficient's rounding grows with the phases' size, |k|·max(|v|, 1) turns.
    mass += std::abs(g[static_cast<std::size_t>(k + K)] * window[static_cast<std::size_t>(k + K)]) *
            (1.0 + static_cast<double>(std::abs(k)) * vmax);
  }
  Series<p, q> out;
  out.bound = tail + 64 * kEps * mass;
  out.image.assign(setup.pixel_count(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t index = 0; index < out.image.size(); index += stride) {
    const auto j = setup.pixel(index);
    CompensatedSum sum;
    for (std::int64_t k = -K; k <= K; ++k) {
      std::array<std::int64_t, std::size_t{p}> m{};
      for (int a = 0; a < p; ++a) m[static_cast<std::size_t>(a)] = k * n[static_cast<std::size_t>(a)];
      double s = 0, c = 0;
      detail::sincos_turn(detail::pixel_turn<p>(m, j, P), s, c);
      const auto t = g[static_cast<std::size_t>(k + K)] * window[static_cast<std::size_t>(k + K)];
      sum.add(t.real() * c - t.imag() * s);
    }
    out.image[index] = sum.value();
  }
  return out;
}

template <int p, int q>
void require_true_image_is_its_series(const MovingBox<p, q>& f, const ImageSetup<p, q>& setup, std::int64_t K,
                                      double contrast, std::size_t stride = 1, double structure = 1e-3) {
  const auto closed = f.true_image(setup);
  const auto series = series_image(f, setup, K, contrast, stride);
  // The closed form's own rounding: κ(m + 2)·2^-100 ≤ 2^-53 (moving_box.hpp) and the last
  // roundings, a few ε.
  const double tolerance = series.bound + 8 * kEps;
  INFO("series bound " << series.bound);
  REQUIRE(series.bound < 1e-8);
  double spread = 0;
  for (std::size_t j = 0; j < closed.size(); j += stride) {
    INFO("pixel " << j << ": closed form " << closed[j] << ", series " << series.image[j]);
    CHECK(std::abs(closed[j] - series.image[j]) <= tolerance);
    spread = std::max(spread, std::abs(closed[j] - closed[0]));
  }
  CHECK(spread > structure);  // an image with structure, not a constant
}

// Rendered and predicted: the predicted spectrum nears the measured one, the gap shrinks by 4 or more from the
// coarse support to the fine one, and ends below a tenth of the largest |Ê|.
struct Support {
  std::int64_t replicas;
  SceneTruncation cut;
};
template <class Scene, class Pattern, int p, int q>
void require_converges(const Scene& f, const Pattern& pattern, const ImageSetup<p, q>& setup, Support small,
                       Support large) {
  const auto measured = image_spectrum<p>(error_image(f, pattern, setup), setup.pixels());
  const auto coarse = predicted_error_spectrum(f, pattern, setup, small.replicas, small.cut);
  const auto fine = predicted_error_spectrum(f, pattern, setup, large.replicas, large.cut);
  CHECK_FALSE(fine.truncation_bound.has_value());
  auto gap = [&](const ImageErrorPrediction<p>& predicted) {
    double g = 0;
    for (std::size_t w = 0; w < measured.values.size(); ++w)
      g = std::max(g, std::abs(measured.values[w] - predicted.spectrum.values[w]));
    return g;
  };
  double largest = 0;
  for (const auto& v : measured.values) largest = std::max(largest, std::abs(v));
  INFO("largest |Ê| " << largest << ", gap coarse " << gap(coarse) << ", fine " << gap(fine));
  CHECK(gap(fine) < 0.25 * gap(coarse));
  CHECK(gap(fine) < 0.1 * largest);
}

}  // namespace

TEST_CASE("moving box: its spectrum is the quadrature of the scene times the weight", "[image][scenes]") {
  struct Case {
    std::int64_t n;
    double c, a, v;
    WeightShape shape;
  };
  const Case cases[] = {{3, 0.1, 0.3, 0.37, WeightShape::uniform},
                        {3, 0.1, 0.3, 0.37, WeightShape::hat},
                        {-2, 0.77, 0.5, -1.6, WeightShape::uniform},
                        {1, 0.4, 0.65, 4.0, WeightShape::hat}};  // an integer velocity: periodic in t
  for (const Case& s : cases) {
    const MovingBox<1, 1> f({s.n}, s.c, s.a, {s.v}, 1.0, 0.0);
    for (std::int64_t k = -4; k <= 4; ++k)
      for (std::int64_t beta = -6; beta <= 6; ++beta) {
        const auto quadrature = quadrature_coefficient(s.n, s.c, s.a, s.v, s.shape, k * s.n, beta);
        const auto closed = f.coefficient({IntegrationWeight(s.shape)}, k, {beta});
        INFO("n " << s.n << ", v " << s.v << ", k " << k << ", β " << beta << ": closed " << closed << ", quadrature "
                  << quadrature);
        CHECK(std::abs(closed - quadrature) <= 1e-12);
        // spectrum() is the same evaluation at the uniform weights: equal within its ε's.
        if (s.shape == WeightShape::uniform) CHECK(std::abs(f.spectrum({k * s.n}, {beta}) - closed) <= 4 * kEps);
      }
    // Off the multiples of n the scene has no energy (n·x alone enters it).
    if (std::abs(s.n) > 1) {
      CHECK(std::abs(quadrature_coefficient(s.n, s.c, s.a, s.v, s.shape, 1, 0)) <= 1e-12);
      CHECK(f.spectrum({1}, {0}) == std::complex<double>{});
    }
  }
}

TEST_CASE("moving box: the energy lies on the sheared line β = −k·v, windowed by the shutter", "[image][scenes]") {
  // For the uniform shutter Σ_β |f̂(kn, β)|² = |ĝ_k|² (Parseval in t: |e^{−2πikvt}| = 1), and
  // the part with |β + kv| > R is Σ sinc²(π(kv + β)) over those β, at most
  // 2Σ_{j ≥ 0} 1/(π(R + j))² ≤ 2/(π²(R − 1)).
  const MovingBox<2, 1> f({1, 2}, 0.2, 0.37, {2.7});
  const std::int64_t R = 8;
  for (std::int64_t k = 1; k <= 5; ++k) {
    const double gk = std::abs(std::sin(kPi * static_cast<double>(k) * 0.37)) / (kPi * static_cast<double>(k));
    double near = 0, all = 0;
    for (std::int64_t beta = -4000; beta <= 4000; ++beta) {
      const double e = std::norm(f.spectrum({k, 2 * k}, {beta}));
      all += e;
      if (std::fabs(static_cast<double>(beta) + static_cast<double>(k) * 2.7) <= static_cast<double>(R)) near += e;
    }
    INFO("k " << k << ": energy near the line " << near << ", all " << all << ", |ĝ_k|² " << gk * gk);
    // The sum to ±4000 misses at most 2/(π²·(4000 − 5·2.7 − 1))·|ĝ_k|² of it.
    CHECK(std::abs(all - gk * gk) <= (2 / (kPi * kPi * 3980) + 1e-12) * gk * gk);
    CHECK(all - near <= 2 / (kPi * kPi * (R - 1)) * gk * gk);
    CHECK(all - near > 0);
  }
}

TEST_CASE("moving box: the closed-form true image is its Fourier series", "[image][scenes]") {
  SECTION("a scanline, box filter, box shutter") {
    const MovingBox<1, 1> f({3}, 0.1, 0.3, {0.37}, 0.8, 0.2);
    require_true_image_is_its_series(f, ImageSetup<1, 1>(16, PixelFilter::box(), {IntegrationWeight::uniform()}),
                                     1 << 17, 0.6);
  }
  SECTION("a scanline, tent filter, hat shutter, a negative direction") {
    const MovingBox<1, 1> f({-5}, 0.6, 0.45, {1.3});
    require_true_image_is_its_series(f, ImageSetup<1, 1>(24, PixelFilter::tent(), {IntegrationWeight::hat()}), 4096,
                                     1.0);
  }
  SECTION("hard: a velocity of 10^-7 (a nearly still edge; the condition κ ≈ 10^5)") {
    const MovingBox<1, 1> f({2}, 0.05, 0.5, {1e-7});
    require_true_image_is_its_series(f, ImageSetup<1, 1>(16, PixelFilter::tent(), {IntegrationWeight::uniform()}),
                                     1 << 16, 1.0);
  }
  SECTION("hard: a fast edge crossing the image 23.6 times during the shutter") {
    const MovingBox<1, 1> f({1}, 0.3, 0.5, {23.6});
    // Blurred over 23.6 periods the image is nearly flat: its structure is 2·10^-4.
    require_true_image_is_its_series(f, ImageSetup<1, 1>(32, PixelFilter::tent(), {IntegrationWeight::hat()}), 4096,
                                     1.0, 1, 1e-4);
  }
  SECTION("hard: 4096 pixels, every 61st checked") {
    const MovingBox<1, 1> f({7}, 0.3, 0.2, {0.9});
    require_true_image_is_its_series(f, ImageSetup<1, 1>(4096, PixelFilter::tent(), {IntegrationWeight::hat()}),
                                     1 << 14, 1.0, 61);
  }
  SECTION("an image × time, tent filter, hat shutter") {
    const MovingBox<2, 1> f({1, 2}, 0.2, 0.4, {0.7});
    require_true_image_is_its_series(f, ImageSetup<2, 1>(32, PixelFilter::tent(), {IntegrationWeight::hat()}), 2048,
                                     1.0);
  }
  SECTION("an image × lens (defocus), box filter, uniform aperture") {
    const auto f = defocused_edge<2>({2, -1}, 0.3, 0.08);
    require_true_image_is_its_series(
        f, ImageSetup<2, 2>(16, PixelFilter::box(), {IntegrationWeight::uniform(), IntegrationWeight::uniform()}),
        1 << 14, 1.0);
  }
  SECTION("an image × time × lens, ten uniform components (1024 corners)") {
    const MovingBox<2, 3> f({1, 1}, 0.1, 0.5, {0.6, 0.05, -0.05});
    require_true_image_is_its_series(
        f,
        ImageSetup<2, 3>(16, PixelFilter::tent(),
                         {IntegrationWeight::hat(), IntegrationWeight::hat(), IntegrationWeight::hat()}),
        512, 1.0);
  }
}

TEST_CASE("moving box: the factories' penumbra is a linear ramp of the stated width", "[image][scenes]") {
  // Through a fine box filter the image of a linear function is its value at the pixel's
  // centre; in the penumbra (and the motion-blurred edge's ramp) the light that reaches
  // x, or the time x is covered, is linear in x over the stated width.
  const std::int64_t P = 1024;
  const ImageSetup<1, 1> setup(P, PixelFilter::box(), {IntegrationWeight::uniform()});
  auto x = [&](std::size_t j) { return (static_cast<double>(j) + 0.5) / static_cast<double>(P); };
  auto check_ramp = [&](const std::vector<double>& image, double start, double width, double from, double to) {
    int inside = 0;
    for (std::size_t j = 0; j < image.size(); ++j) {
      const double h = 0.5 / static_cast<double>(P);
      if (x(j) - h <= start || x(j) + h >= start + width) continue;
      ++inside;
      const double expected = from + (to - from) * (x(j) - start) / width;
      INFO("pixel " << j << " at " << x(j));
      CHECK(std::abs(image[j] - expected) <= 16 * kEps);  // the box spline's last roundings and the ramp's
    }
    CHECK(inside > 50);
  };
  // The shadow of the light's centre starts at 0.4: lit (1) before 0.4 − 0.05, dark after 0.45.
  check_ramp(soft_shadow<1>({1}, 0.4, 0.3, 0.1).true_image(setup), 0.35, 0.1, 1.0, 0.0);
  // The edge at 0.2 when the shutter opens, at 0.28 when it closes: covered for a fraction
  // (0.28 − x)/0.08 of the shutter interval... the box [position + vt, … + ½) covers x for
  // t ≤ (x − 0.2)/0.08, so the image rises from 0 to 1 across [0.2, 0.28].
  check_ramp(moving_edge<1>({1}, 0.2, 0.08).true_image(setup), 0.2, 0.08, 0.0, 1.0);
  // Through a lens of circle of confusion 0.06 the edge at 0.5 is a ramp over [0.47, 0.53].
  const ImageSetup<1, 1> lens(P, PixelFilter::box(), {IntegrationWeight::uniform()});
  check_ramp(defocused_edge<1>({1}, 0.5, 0.06).true_image(lens), 0.47, 0.06, 0.0, 1.0);
}

TEST_CASE("scene algebra: a product's spectrum is the scene, a sum's image the sum", "[image][scenes]") {
  const MovingTexture<2, 1> a(0.5, {{{1, 0}, {1}, 0.3, 0.4}, {{0, 2}, {-1}, 0.2, -0.3}});
  const MovingTexture<2, 1> b(1.0, {{{1, 1}, {0}, 0.5, 1.0}});
  const auto product = scene_product(a, b);
  // Σ f̂ e^{2πi k·y} reproduces a(y)·b(y) at random points (the terms merged: 4·2 → 15).
  const auto terms = product.spectrum_terms();
  CHECK(terms.size() == 15);
  RandomSequence rng(RandomStream(5, 0));
  for (int i = 0; i < 50; ++i) {
    const Point<3> y(rng.uniform(), rng.uniform(), rng.uniform());
    std::complex<double> series = 0;
    for (const auto& t : terms)
      series += t.coefficient * std::polar(1.0, 2 * kPi * (static_cast<double>(t.image[0]) * y[0] +
                                                            static_cast<double>(t.image[1]) * y[1] +
                                                            static_cast<double>(t.integration[0]) * y[2]));
    CHECK(std::abs(series - a(y) * b(y)) <= 1e-14);  // 15 terms below 1, each phase to a few ε
  }
  // A sum merges the frequencies its scenes share: a wave on the edge's own harmonic
  // (1, 2) at β = ∓1 (inside the edge's window around −0.7k) and the means meet the
  // edge's terms there, so the sum has three terms fewer than its parts, and those terms
  // carry both coefficients.
  const MovingBox<2, 1> edge({1, 2}, 0.2, 0.4, {0.7});
  const MovingTexture<2, 1> wave(0.25, {{{1, 2}, {1}, 0.4, 0.3}});
  const auto sum = scene_sum(edge, wave);
  const ImageSetup<2, 1> setup(8, PixelFilter::tent(), {IntegrationWeight::uniform()});
  const auto edge_terms = edge.weighted_spectrum(setup, {8, 4}).terms;
  const auto wave_terms = wave.weighted_spectrum(setup, {8, 4}).terms;
  const auto spectrum = sum.weighted_spectrum(setup, {8, 4});
  CHECK(spectrum.terms.size() == edge_terms.size() + wave_terms.size() - 3);
  for (const auto& term : spectrum.terms)
    if (term.image == std::array<std::int64_t, 2>{1, 2} && term.integration[0] == -1)
      CHECK(std::abs(term.coefficient - (edge.coefficient(setup.weights(), 1, {-1}) + std::polar(0.2, 0.3))) <= 4 * kEps);
  CHECK(std::isinf(spectrum.mass));  // the edge's Σ|ĝ| diverges: no bound
}

namespace {

// The true pixel j of a scanline moving box (n > 0) times cos(2π(m x − e t) + φ), by
// quadrature that shares nothing with the series: the x-integral over the intervals
// [(k + s)/n, (k + s + a)/n), s = vt + c, in closed form against the filter (the box's
// cell, or the Gaussian's erf), and the t-integral by Gauss–Legendre, split where an
// interval's end crosses the box cell (the integrand is analytic between), 40 nodes a
// piece; the Gaussian's is analytic in t: 400 nodes. To rounding, ~10^-14.
double pixel_by_quadrature(std::int64_t n, double c, double a, double v, double inside, double outside, std::int64_t m,
                           std::int64_t e, double phase, double amplitude, double mean, std::int64_t P, std::int64_t j,
                           const PixelFilter& filter) {
  const double xj = (static_cast<double>(j) + 0.5) / static_cast<double>(P), h = 0.5 / static_cast<double>(P);
  const bool gaussian = filter.shape() == FilterShape::gaussian;
  const double sigma = filter.sigma() / static_cast<double>(P);
  // ∫ over [x0, x1] of (mean + amplitude·cos(2π(m x − e t) + φ))·ℓ(x_j − x) dx.
  auto piece = [&](double x0, double x1, double t) {
    if (!gaussian) {
      x0 = std::max(x0, xj - h);
      x1 = std::min(x1, xj + h);
      if (x1 <= x0) return 0.0;
      double r = mean * (x1 - x0);
      if (m == 0) {
        r += amplitude * std::cos(phase - 2 * kPi * static_cast<double>(e) * t) * (x1 - x0);
      } else {
        const double w = 2 * kPi * static_cast<double>(m), th = phase - 2 * kPi * static_cast<double>(e) * t;
        r += amplitude * (std::sin(w * x1 + th) - std::sin(w * x0 + th)) / w;
      }
      return r * static_cast<double>(P);
    }
    // The Gaussian against the value, by Gauss–Legendre in x (the rule made once).
    static const auto rule = detail::gauss_legendre_rule(64);
    double r = 0;
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double x = x0 + (x1 - x0) * rule.nodes[i], z = (x - xj) / sigma;
      const double g = std::exp(-0.5 * z * z) / (std::sqrt(2 * kPi) * sigma);
      r += (x1 - x0) * rule.weights[i] * g *
           (mean + amplitude * std::cos(2 * kPi * (static_cast<double>(m) * x - static_cast<double>(e) * t) + phase));
    }
    return r;
  };
  // At time t: the value's integral over the cell (or ±12σ for the Gaussian).
  auto at = [&](double t) {
    const double lo = gaussian ? xj - 12 * sigma : xj - h, hi = gaussian ? xj + 12 * sigma : xj + h;
    const double s = v * t + c, nn = static_cast<double>(n);
    double total = 0;
    // Outside everywhere, then (inside − outside) on the intervals, each split in
    // sub-pieces of at most a twentieth of the range for the Gaussian's quadrature.
    auto span = [&](double x0, double x1, double weight) {
      const int parts = gaussian ? 24 : 1;
      for (int p = 0; p < parts; ++p)
        total += weight * piece(x0 + (x1 - x0) * p / parts, x0 + (x1 - x0) * (p + 1) / parts, t);
    };
    span(lo, hi, outside);
    for (auto k = static_cast<std::int64_t>(std::floor(nn * lo - s)) - 1; k <= static_cast<std::int64_t>(std::ceil(nn * hi - s)) + 1; ++k) {
      const double x0 = (static_cast<double>(k) + s) / nn, x1 = x0 + a / nn;
      const double c0 = std::max(x0, lo), c1 = std::min(x1, hi);
      if (c1 > c0) span(c0, c1, inside - outside);
    }
    return total;
  };
  // Split t where an interval's end meets the cell's edges: n x_b − k − c = v t.
  std::vector<double> cuts = {0.0, 1.0};
  if (!gaussian && v != 0.0)
    for (double xb : {xj - h, xj + h})
      for (double offset : {0.0, a})
        for (std::int64_t k = -64; k <= 64; ++k) {
          const double t = (static_cast<double>(n) * xb - static_cast<double>(k) - offset - c) / v;
          if (t > 0 && t < 1) cuts.push_back(t);
        }
  std::sort(cuts.begin(), cuts.end());
  const auto rule = detail::gauss_legendre_rule(gaussian ? 400 : 40);
  double sum = 0;
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p)
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double t = cuts[p] + (cuts[p + 1] - cuts[p]) * rule.nodes[i];
      sum += (cuts[p + 1] - cuts[p]) * rule.weights[i] * at(t);
    }
  return sum;
}

}  // namespace

TEST_CASE("moving box: under the Gaussian filter, and textured, the series image is the quadrature", "[image][scenes]") {
  const std::int64_t P = 12;
  SECTION("the Gaussian filter (σ = 0.6 pixels), an edge alone") {
    const MovingBox<1, 1> f({2}, 0.15, 0.4, {0.55}, 0.9, 0.2);
    const ImageSetup<1, 1> setup(P, PixelFilter::gaussian(0.6), {IntegrationWeight::uniform()});
    const auto image = f.true_image(setup);
    for (std::int64_t j = 0; j < P; ++j) {
      const double q = pixel_by_quadrature(2, 0.15, 0.4, 0.55, 0.9, 0.2, 0, 0, 0.0, 0.0, 1.0, P, j, setup.filter());
      INFO("pixel " << j << ": series " << image[static_cast<std::size_t>(j)] << ", quadrature " << q);
      CHECK(std::abs(image[static_cast<std::size_t>(j)] - q) <= 1e-12);
    }
  }
  SECTION("a box times a moving wave, box filter") {
    const MovingBox<1, 1> box({3}, 0.1, 0.3, {0.37}, 1.0, 0.25);
    const MovingTexture<1, 1> wave(0.5, {{{5}, {2}, 0.4, 0.7}});
    const auto f = scene_product(box, wave);
    const ImageSetup<1, 1> setup(P, PixelFilter::box(), {IntegrationWeight::uniform()});
    const auto image = f.true_image(setup);
    for (std::int64_t j = 0; j < P; ++j) {
      const double q = pixel_by_quadrature(3, 0.1, 0.3, 0.37, 1.0, 0.25, 5, 2, 0.7, 0.4, 0.5, P, j, setup.filter());
      INFO("pixel " << j << ": series " << image[static_cast<std::size_t>(j)] << ", quadrature " << q);
      CHECK(std::abs(image[static_cast<std::size_t>(j)] - q) <= 1e-12);
    }
    const Point<2> y(0.3, 0.6);
    CHECK(f(y) == box(y) * wave(y));
  }
  SECTION("a box times a constant texture is the box spline's image, scaled") {
    const MovingBox<2, 1> box({1, 2}, 0.2, 0.4, {0.7}, 0.9, 0.1);
    const ImageSetup<2, 1> setup(16, PixelFilter::tent(), {IntegrationWeight::hat()});
    const auto scaled = scene_product(box, MovingTexture<2, 1>(0.7, {})).true_image(setup);
    const auto spline = box.true_image(setup);
    // The series stops at 10^-13 of the mass (|c|·(|inside| + |outside|) = 0.7); the spline is exact.
    for (std::size_t j = 0; j < spline.size(); ++j) CHECK(std::abs(scaled[j] - 0.7 * spline[j]) <= 1e-13);
  }
}

namespace {

// ∫ (o_A + Δ_A p_A(t))(o_B + Δ_B p_B(t)) dt for the box filter and the box shutter, p the
// share of the pixel's cell on its axis that box i covers at time t, from the intervals
// [(k + c + vt)/n, (k + c + vt + a)/n) directly; split where an interval's end crosses
// the cell's edges (the integrand is quadratic between), 8 Gauss–Legendre nodes a piece.
struct Edge1D {
  std::int64_t n;
  double c, a, v, inside, outside;
};
double rectangle_by_quadrature(const Edge1D& A, const Edge1D& B, std::int64_t P, std::int64_t jx, std::int64_t jy) {
  auto share = [&](const Edge1D& e, std::int64_t j, double t) {
    const double lo = static_cast<double>(j) / static_cast<double>(P), hi = lo + 1.0 / static_cast<double>(P);
    const double s = e.c + e.v * t, nn = static_cast<double>(e.n);
    double covered = 0;
    const double k0 = std::min(nn * lo, nn * hi) - s, k1 = std::max(nn * lo, nn * hi) - s;
    for (auto k = static_cast<std::int64_t>(std::floor(k0)) - 2; k <= static_cast<std::int64_t>(std::ceil(k1)) + 2; ++k) {
      const double u0 = (static_cast<double>(k) + s) / nn, u1 = u0 + e.a / nn;  // n < 0 reverses them
      const double x0 = std::min(u0, u1), x1 = std::max(u0, u1);
      covered += std::max(0.0, std::min(x1, hi) - std::max(x0, lo));
    }
    return e.outside + (e.inside - e.outside) * covered * static_cast<double>(P);
  };
  std::vector<double> cuts = {0.0, 1.0};
  for (const auto& [e, j] : {std::pair<Edge1D, std::int64_t>{A, jx}, std::pair<Edge1D, std::int64_t>{B, jy}})
    for (double xb : {static_cast<double>(j) / static_cast<double>(P), static_cast<double>(j + 1) / static_cast<double>(P)})
      for (double edge : {0.0, e.a})
        for (std::int64_t k = -64; k <= 64; ++k) {
          const double t = (static_cast<double>(e.n) * xb - static_cast<double>(k) - edge - e.c) / e.v;
          if (t > 0 && t < 1) cuts.push_back(t);
        }
  std::sort(cuts.begin(), cuts.end());
  static const auto rule = detail::gauss_legendre_rule(8);
  double sum = 0;
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p)
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      const double t = cuts[p] + (cuts[p + 1] - cuts[p]) * rule.nodes[i];
      sum += (cuts[p + 1] - cuts[p]) * rule.weights[i] * share(A, jx, t) * share(B, jy, t);
    }
  return sum;
}

}  // namespace

TEST_CASE("moving rectangle: two edges across the two image axes, their exact image", "[image][scenes]") {
  const Edge1D A{3, 0.1, 0.35, 0.45, 1.0, 0.2}, B{-2, 0.6, 0.5, -0.3, 0.8, 0.1};
  const MovingBox<2, 1> across_x({A.n, 0}, A.c, A.a, {A.v}, A.inside, A.outside);
  const MovingBox<2, 1> across_y({0, B.n}, B.c, B.a, {B.v}, B.inside, B.outside);
  const auto f = scene_product(across_y, across_x);  // either order
  const std::int64_t P = 10;
  SECTION("against quadrature of the covered shares, box filter and shutter") {
    const auto image = f.true_image(ImageSetup<2, 1>(P, PixelFilter::box(), {IntegrationWeight::uniform()}));
    for (std::int64_t jy = 0; jy < P; ++jy)
      for (std::int64_t jx = 0; jx < P; ++jx) {
        const double q = rectangle_by_quadrature(A, B, P, jx, jy);
        INFO("pixel (" << jx << ", " << jy << ")");
        CHECK(std::abs(image[static_cast<std::size_t>(jy * P + jx)] - q) <= 1e-13);  // both exact but for rounding
      }
    const Point<3> y(0.3, 0.7, 0.4);
    CHECK(f(y) == across_x(y) * across_y(y));
  }
  SECTION("a constant second edge leaves the first one's box spline, tent filter and hat shutter") {
    const MovingBox<2, 1> flat({0, 1}, 0.0, 0.5, {0.2}, 0.7, 0.7);
    const ImageSetup<2, 1> setup(P, PixelFilter::tent(), {IntegrationWeight::hat()});
    const auto product = scene_product(across_x, flat).true_image(setup);
    const auto alone = across_x.true_image(setup);
    // A constant 0.7 times the spline's pieces, integrated exactly: rounding alone.
    for (std::size_t j = 0; j < alone.size(); ++j) CHECK(std::abs(product[j] - 0.7 * alone[j]) <= 1e-14);
  }
  SECTION("edges along the same axis are refused") {
    CHECK_THROWS_WITH(scene_product(across_x, MovingBox<2, 1>({1, 1}, 0.0, 0.5, {0.2})),
                      Catch::Matchers::Contains("one across each image axis"));
  }
}

TEST_CASE("image error: the identity on a moving edge, converging as the support grows", "[image][identity][scenes]") {
  // An edge's ĝ is not absolutely summable: there is no truncation bound, but the
  // predicted spectrum converges to the rendered one as the harmonics H, the window R
  // and the replicas S grow.
  SECTION("a scanline × time") {
    const ImageSetup<1, 1> setup(8, PixelFilter::tent(), {IntegrationWeight::hat()});
    require_converges(moving_edge<1>({2}, 0.13, 0.45), image_pattern<1, 1>(samplers::SobolSampler(2), 8, 4), setup,
                      {2, {16, 4}}, {16, {512, 32}});
  }
  SECTION("a scanline × time, a textured box") {
    const auto f = scene_product(moving_box<1>({2}, 0.3, 0.35, 0.4), MovingTexture<1, 1>(0.6, {{{5}, {1}, 0.3, 0.5}}));
    const ImageSetup<1, 1> setup(8, PixelFilter::tent(), {IntegrationWeight::hat()});
    require_converges(f, image_pattern<1, 1>(samplers::SobolSampler(6), 8, 4), setup, {2, {16, 4}}, {12, {256, 24}});
  }
  SECTION("an image × time, a moving rectangle") {
    const auto f = scene_product(MovingBox<2, 1>({1, 0}, 0.2, 0.4, {0.3}), MovingBox<2, 1>({0, 1}, 0.5, 0.5, {-0.2}));
    const ImageSetup<2, 1> setup(4, PixelFilter::tent(), {IntegrationWeight::hat()});
    require_converges(f, image_pattern<2, 1>(samplers::SobolSampler(8), 4, 2), setup, {1, {8, 2}}, {2, {40, 6}});
  }
  SECTION("an image × time, an edge plus a texture") {
    const auto f = scene_sum(moving_edge<2>({1, 1}, 0.3, 0.6),
                             MovingTexture<2, 1>(0.0, {{{3, -1}, {1}, 0.3, 0.5}}));
    const ImageSetup<2, 1> setup(6, PixelFilter::tent(), {IntegrationWeight::hat()});
    require_converges(f, image_pattern<2, 1>(samplers::PoissonSampler(4), 6, 2), setup, {1, {8, 2}}, {4, {160, 12}});
  }
}

TEST_CASE("pixel variance: the support's sum is Parseval's, to the bound on what it leaves out", "[image][pixel]") {
  // For random sampling E|Ŝ(k)|² = 1/N, so Var e_j = (‖h_j‖² − (∫h_j)²)/N exactly: the
  // support's sum must fall short of it by no more than its bound, and the bound must be
  // small (the support holds the pixel's energy).
  auto check = [](const auto& f, const auto& setup, const auto& pixel, SceneTruncation cut, double share) {
    const auto spectrum = f.pixel_spectrum(setup, pixel, cut);
    const RandomPower white{16.0};
    const auto predicted = predicted_pixel_variance(spectrum, white);
    const double exact = (spectrum.energy - spectrum.mean * spectrum.mean) / 16.0;
    INFO("support " << predicted.frequencies << " of a cube of " << predicted.cube_frequencies << ": variance "
                    << predicted.variance << ", exact " << exact << ", bound " << predicted.bound);
    CHECK(std::abs(predicted.variance - exact) <= predicted.bound);
    CHECK(predicted.bound <= share * exact);
    CHECK(exact > 1e-4);
    // The true pixel value is the closed-form image's (a pixel of the box filter).
    const auto image = f.true_image(setup);
    std::size_t index = 0, stride = 1;
    for (std::size_t a = 0; a < pixel.size(); ++a, stride *= static_cast<std::size_t>(setup.pixels()))
      index += static_cast<std::size_t>(pixel[a]) * stride;
    CHECK(std::abs(spectrum.mean - image[index]) <= 8 * kEps);
  };
  SECTION("an image × time") {
    const MovingBox<2, 1> f({1, 2}, 0.2, 0.4, {0.7}, 0.9, 0.1);
    check(f, ImageSetup<2, 1>(16, PixelFilter::box()), std::array<std::int64_t, 2>{3, 7}, {96, 6}, 0.05);
  }
  SECTION("hard: 256² pixels × time × lens, the 5-D support of a defocused moving edge") {
    // The tube around the sheared line (about 2·10^3 frequencies kept) holds what the cube
    // ‖k‖∞ ≤ 70 around it, 1.6·10^9 frequencies, would.
    const MovingBox<2, 3> f({8, 8}, 0.1, 0.5, {0.5, 0.1, -0.1});
    const ImageSetup<2, 3> setup(256, PixelFilter::box());
    check(f, setup, std::array<std::int64_t, 2>{17, 200}, {64, 2}, 0.1);
  }
}

TEST_CASE("pixel variance: shifted jitter's predicted error is what rendering gives", "[image][pixel]") {
  // Jitter of 2 × 2 × 4 strata over a pixel's (u, t) torus under a uniform shift: the
  // pixel's squared error over M = 4096 realizations against the prediction from the
  // support, two-sided t-test at α = 10^-3 (t = 3.29), widened by the bound.
  const MovingBox<2, 1> f({1, 2}, 0.2, 0.4, {0.7}, 0.9, 0.1);
  const ImageSetup<2, 1> setup(16, PixelFilter::box());
  const std::array<std::int64_t, 2> pixel{3, 7};
  const auto spectrum = f.pixel_spectrum(setup, pixel, {96, 6});
  const JitteredPower<3> jitter{{2, 2, 4}};
  const auto predicted = predicted_pixel_variance(spectrum, jitter);
  const auto white = predicted_pixel_variance(spectrum, RandomPower{16.0});
  RandomSequence rng(RandomStream(31, 0));
  constexpr int M = 4096;
  double mean = 0, square = 0;
  for (int r = 0; r < M; ++r) {
    const double shift[3] = {rng.uniform(), rng.uniform(), rng.uniform()};
    double sum = 0;
    for (int c0 = 0; c0 < 2; ++c0)
      for (int c1 = 0; c1 < 2; ++c1)
        for (int c2 = 0; c2 < 4; ++c2) {
          const double cell[3] = {(c0 + rng.uniform()) / 2, (c1 + rng.uniform()) / 2, (c2 + rng.uniform()) / 4};
          double y[3];
          for (int d = 0; d < 3; ++d) {
            y[d] = cell[d] + shift[d];
            y[d] -= std::floor(y[d]);
          }
          sum += f(Point<3>((static_cast<double>(pixel[0]) + y[0]) / 16.0, (static_cast<double>(pixel[1]) + y[1]) / 16.0, y[2]));
        }
    const double e = sum / 16 - spectrum.mean;
    mean += e * e / M;
    square += e * e * e * e / M;
  }
  const double se = std::sqrt((square - mean * mean) / (M - 1));
  INFO("measured " << mean << " ± " << se << ", predicted " << predicted.variance << " (bound " << predicted.bound
                   << "), random sampling's " << white.variance);
  CHECK(std::abs(mean - predicted.variance) <= 3.29 * se + predicted.bound);
  CHECK(se < 0.05 * predicted.variance);
  CHECK(predicted.variance < 0.7 * white.variance);  // jitter's gain, resolved by the test
}

TEST_CASE("moving box: bad input is refused with a clear error", "[image][scenes][errors]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH((MovingBox<2, 1>({0, 0}, 0.0, 0.5, {1.0})), Contains("direction n ≠ 0"));
  CHECK_THROWS_WITH((MovingBox<1, 1>({1}, 0.0, 0.0, {1.0})), Contains("width 0 must lie in (0, 1)"));
  CHECK_THROWS_WITH((MovingBox<1, 1>({1}, 0.0, 1.0, {1.0})), Contains("must lie in (0, 1)"));
  CHECK_THROWS_WITH((MovingBox<1, 1>({1}, 0.0, 0.5, {std::nan("")})), Contains("velocity"));
  CHECK_THROWS_WITH((MovingBox<1, 1>({1}, std::nan(""), 0.5, {1.0})), Contains("offset"));
  CHECK_THROWS_WITH((MovingBox<1, 1>({std::int64_t{1} << 21}, 0.0, 0.5, {1.0})), Contains("past ±2^20"));
  const MovingBox<1, 1> f({1}, 0.0, 0.5, {1e-30});
  CHECK_THROWS_WITH(f.true_image(ImageSetup<1, 1>(64, PixelFilter::tent())), Contains("shears differ too much"));
  const ImageSetup<1, 1> setup(8, PixelFilter::tent());
  CHECK_THROWS_WITH(f.weighted_spectrum(setup, {-1, 0}), Contains("H = -1"));
  CHECK_THROWS_WITH(f.pixel_spectrum(ImageSetup<1, 1>(8, PixelFilter::tent()), {0}, {4, 2}), Contains("box filter"));
  CHECK_THROWS_WITH(f.pixel_spectrum(ImageSetup<1, 1>(8, PixelFilter::box(), {IntegrationWeight::hat()}), {0}, {4, 2}),
                    Contains("uniform weights"));
  CHECK_THROWS_WITH(f.pixel_spectrum(ImageSetup<1, 1>(8, PixelFilter::box()), {8}, {4, 2}), Contains("outside the image"));
  const MovingBox<2, 3> g({1, 1}, 0.0, 0.5, {1.0, 1.0, 1.0});
  CHECK_THROWS_WITH(g.weighted_spectrum(ImageSetup<2, 3>(8, PixelFilter::tent()), {1 << 20, 100}),
                    Contains("past 2^26"));
}
