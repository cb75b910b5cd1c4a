// SPDX-License-Identifier: MIT
// The image error of Durand (2011) §3: the DFT of a rendered error image against the
// replicas of the aliases inside the window (image/prediction.hpp), its reduction to
// the error at DC for one pixel, Parseval, and bad input.
#include <catch2/catch.hpp>

#include <freqmc/analysis/aliasing.hpp>
#include <freqmc/core/gauss_legendre.hpp>
#include <freqmc/image/image_pattern.hpp>
#include <freqmc/image/image_spectrum.hpp>
#include <freqmc/image/moving_box.hpp>
#include <freqmc/image/moving_texture.hpp>
#include <freqmc/image/prediction.hpp>
#include <freqmc/image/render.hpp>
#include <freqmc/image/support_spectrum.hpp>
#include <freqmc/integrands/trigonometric.hpp>
#include <freqmc/patterns/randomize.hpp>
#include <freqmc/patterns/sobol.hpp>
#include <freqmc/samplers/poisson.hpp>
#include <freqmc/samplers/sobol.hpp>

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

using namespace freqmc;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// A scanline texture moving over the shutter: waves below, near and far above the
// pixel rate P = 16 (n = 21 and 40 alias across the pixel grid), moving both ways.
MovingTexture<1, 1> scanline_texture() {
  return MovingTexture<1, 1>(0.5, {{{3}, {1}, 0.5, 0.3}, {{21}, {-2}, 0.4, 1.1}, {{40}, {3}, 0.3, -0.5}});
}
double spectrum_mass(const MovingTexture<1, 1>& f) {
  double s = 0;
  for (const auto& t : f.spectrum_terms()) s += std::abs(t.coefficient);
  return s;
}

// The rendered error image's rounding: pixel j sums n ≤ 2N contributions (the tent
// covers two pixels; N samples per pixel), each at most (1/(P N))·F·P·1·max w = F·max w/N,
// so sequential summation errs by at most n·ε·Σ|c| ≤ 2N·ε·2F·max w; the reference and
// the DFT are compensated. Twice that for the second-order terms.
double render_rounding(std::size_t N, double F, double max_weight) {
  return 2.0 * (2.0 * static_cast<double>(N)) * kEps * (2.0 * F * max_weight);
}

template <int p>
void require_spectra_agree(const ImageSpectrum<p>& measured, const ImageErrorPrediction<p>& predicted,
                           double tolerance) {
  REQUIRE(measured.values.size() == predicted.spectrum.values.size());
  double largest = 0;
  for (std::size_t w = 0; w < measured.values.size(); ++w) {
    INFO("ω index " << w << ": measured " << measured.values[w] << ", predicted " << predicted.spectrum.values[w]);
    CHECK(std::abs(measured.values[w] - predicted.spectrum.values[w]) <= tolerance);
    largest = std::max(largest, std::abs(measured.values[w]));
  }
  // The identity is tested only if the error it predicts is well above the tolerance.
  INFO("largest |Ê(ω)| " << largest << ", tolerance " << tolerance);
  REQUIRE(largest > 4 * tolerance);
}

}  // namespace

TEST_CASE("image error: the error image's DFT is the aliases inside the window, pixel-grid replicas included",
          "[image][identity]") {
  const auto f = scanline_texture();
  const double F = spectrum_mass(f);
  const std::int64_t P = 16;
  const std::size_t N = 1;  // one sample per pixel: errors far above the truncation bound
  const auto pattern = image_pattern<1, 1>(samplers::SobolSampler(3), P, N);

  SECTION("tent filter, box shutter") {
    const ImageSetup<1, 1> setup(P, PixelFilter::tent(), {IntegrationWeight::uniform()});
    const auto measured = image_spectrum<1>(error_image(f, pattern, setup), P);
    const auto predicted = predicted_error_spectrum(f, pattern, setup, 400);
    REQUIRE(predicted.truncation_bound.has_value());
    require_spectra_agree(measured, predicted,
                          *predicted.truncation_bound + predicted.rounding_bound + render_rounding(N, F, 1.0));
  }
  SECTION("tent filter, hat shutter") {
    const ImageSetup<1, 1> setup(P, PixelFilter::tent(), {IntegrationWeight::hat()});
    const auto measured = image_spectrum<1>(error_image(f, pattern, setup), P);
    const auto predicted = predicted_error_spectrum(f, pattern, setup, 200, {0, 60});
    REQUIRE(predicted.truncation_bound.has_value());
    require_spectra_agree(measured, predicted,
                          *predicted.truncation_bound + predicted.rounding_bound + render_rounding(N, F, 2.0));
  }
  SECTION("Gaussian filter (σ = 0.7 pixels), box shutter: a few replicas are exact") {
    const ImageSetup<1, 1> setup(P, PixelFilter::gaussian(0.7), {IntegrationWeight::uniform()});
    const auto measured = image_spectrum<1>(error_image(f, pattern, setup), P);
    const auto predicted = predicted_error_spectrum(f, pattern, setup, 4);
    CHECK(*predicted.truncation_bound < 1e-15);
    REQUIRE(predicted.truncation_bound.has_value());
    // The Gaussian covers 2·9.2·0.7 + 1 ≈ 14 pixels: 14 taps per sample in the rendering.
    require_spectra_agree(measured, predicted,
                          *predicted.truncation_bound + predicted.rounding_bound + 7 * render_rounding(N, F, 1.0));
  }
  SECTION("the box filter has no bound, and its replica sums still converge to the measured spectrum") {
    const ImageSetup<1, 1> setup(P, PixelFilter::box(), {IntegrationWeight::uniform()});
    const auto measured = image_spectrum<1>(error_image(f, pattern, setup), P);
    const auto near = predicted_error_spectrum(f, pattern, setup, 50);
    const auto far = predicted_error_spectrum(f, pattern, setup, 800);
    CHECK_FALSE(near.truncation_bound.has_value());
    double gap_near = 0, gap_far = 0;
    for (std::size_t w = 0; w < measured.values.size(); ++w) {
      gap_near = std::max(gap_near, std::abs(measured.values[w] - near.spectrum.values[w]));
      gap_far = std::max(gap_far, std::abs(measured.values[w] - far.spectrum.values[w]));
    }
    INFO("max gap with S = 50: " << gap_near << ", with S = 800: " << gap_far);
    CHECK(gap_far < gap_near);
  }
}

TEST_CASE("image error: a 2-D image × time, the replicas of both pixel axes", "[image][identity]") {
  const MovingTexture<2, 1> f(0.25, {{{2, 1}, {1}, 0.5, 0.2}, {{9, -3}, {-1}, 0.4, -1.0}, {{-1, 13}, {2}, 0.3, 0.7}});
  double F = 0;
  for (const auto& t : f.spectrum_terms()) F += std::abs(t.coefficient);
  const std::int64_t P = 6;
  const auto pattern = image_pattern<2, 1>(samplers::PoissonSampler(11), P, 1);
  const ImageSetup<2, 1> setup(P, PixelFilter::tent(), {IntegrationWeight::uniform()});
  const auto measured = image_spectrum<2>(error_image(f, pattern, setup), P);
  const auto predicted = predicted_error_spectrum(f, pattern, setup, 48);
  REQUIRE(predicted.truncation_bound.has_value());
  // Four pixels (2 × 2 tent taps) per sample: the 1-D rounding bound with 2N → 4N.
  require_spectra_agree(measured, predicted,
                        *predicted.truncation_bound + predicted.rounding_bound + 2 * render_rounding(1, F, 1.0));
}

TEST_CASE("image error: one pixel reduces to the error at DC", "[image][identity]") {
  // P = 1, the box filter (ℓ = 1, ℓ̂(m) = [m = 0]), the uniform weight: Ê(0) = e_0 = the
  // pattern's error on f, which aliasing_error() gives from the same spectra.
  const auto f = scanline_texture();
  const auto pattern = image_pattern<1, 1>(samplers::SobolSampler(5), 1, 32);
  const ImageSetup<1, 1> setup(1, PixelFilter::box(), {IntegrationWeight::uniform()});
  const auto predicted = predicted_error_spectrum(f, pattern, setup, 0);
  const auto e = error_image(f, pattern, setup);
  std::vector<integrands::TrigonometricPolynomial<2>::Term> terms;
  for (const auto& t : f.spectrum_terms())
    if (t.image[0] != 0 || t.integration[0] != 0)
      if (t.image[0] > 0) terms.push_back({Frequency<2>{t.image[0], t.integration[0]}, t.coefficient});
  const integrands::TrigonometricPolynomial<2> g(0.5, terms);
  const auto dc = aliasing_error(pattern, g, FrequencyGrid<2>(64));
  REQUIRE(dc.bounded());
  const double rounding = dc.rounding_bound + predicted.rounding_bound + 64 * kEps;
  CHECK(std::abs(predicted.spectrum.values[0].real() - dc.value) <= *dc.truncation_bound + rounding);
  CHECK(std::abs(predicted.spectrum.values[0].imag()) <= rounding);
  CHECK(std::abs(e[0] - dc.value) <= *dc.truncation_bound + rounding);
  CHECK(std::abs(e[0]) > 100 * rounding);  // a real error, not rounding
}

TEST_CASE("image error: Parseval, the L2 image error from the spectra", "[image][parseval]") {
  // Σ_ω |Ê(ω)|² = P^-1 Σ_j e_j²: the predicted spectrum's energy against the directly
  // summed squared pixel errors. |(|a|² − |b|²)| ≤ |a − b|(|a| + |b|) per ω.
  const auto f = scanline_texture();
  const std::int64_t P = 16;
  const auto pattern = image_pattern<1, 1>(samplers::SobolSampler(9), P, 2);
  const ImageSetup<1, 1> setup(P, PixelFilter::tent(), {IntegrationWeight::uniform()});
  const auto e = error_image(f, pattern, setup);
  double mean_square = 0;
  for (double v : e) mean_square += v * v / static_cast<double>(P);
  const auto predicted = predicted_error_spectrum(f, pattern, setup, 400);
  const double delta = *predicted.truncation_bound + predicted.rounding_bound + render_rounding(2, spectrum_mass(f), 1.0);
  double tolerance = 0;
  for (const auto& v : predicted.spectrum.values) tolerance += delta * (2 * std::abs(v) + delta);
  INFO("mean square " << mean_square << ", predicted energy " << predicted.spectrum.energy() << ", tolerance " << tolerance);
  CHECK(std::abs(predicted.spectrum.energy() - mean_square) <= tolerance);
  CHECK(tolerance < 0.5 * mean_square);
  // And the measured spectrum's energy is the mean square to rounding (compensated DFT).
  const auto measured = image_spectrum<1>(e, P);
  CHECK(std::abs(measured.energy() - mean_square) <= 64 * kEps * mean_square);
}

TEST_CASE("image error: the expected error spectrum over random shifts is what rendering gives", "[image][expected]") {
  // The prediction without rendering, E|Ê(ω)|² over a uniform toroidal shift of a joint
  // pattern, against the mean over M = 2048 shifts of rendered error images: the image
  // L2 error Σ_ω |Ê|² and its part at low frequencies |ω|∞ ≤ 1. Two-sided t-test at
  // α = 10^-3 (t_2047 = 3.30), widened by the prediction's truncation bound: the Gaussian
  // filter's replicas vanish like a Gaussian, so S = 4 leaves out below 10^-15.
  const MovingTexture<2, 1> f(0.25, {{{2, 1}, {1}, 0.5, 0.2}, {{9, -3}, {-1}, 0.4, -1.0}, {{-1, 13}, {2}, 0.3, 0.7}});
  const std::int64_t P = 6;
  const ImageSetup<2, 1> setup(P, PixelFilter::gaussian(0.6), {IntegrationWeight::uniform()});
  const auto base = patterns::Sobol<3>{}.with_seed(4)(static_cast<std::size_t>(P * P * 2));
  const auto expected = expected_error_spectrum(f, base, setup, 4);
  REQUIRE(expected.energy_bound.has_value());
  CHECK(*expected.energy_bound < 1e-12 * expected.energy);
  auto low = [&](const std::vector<double>& power) {
    double sum = 0;
    for (std::size_t w = 0; w < power.size(); ++w) {
      const auto j = setup.pixel(w);
      const bool near = (j[0] <= 1 || j[0] == P - 1) && (j[1] <= 1 || j[1] == P - 1);
      if (near) sum += power[w];
    }
    return sum;
  };
  constexpr int M = 2048;
  RandomSequence rng(RandomStream(23, 0));
  std::vector<double> energies, lows;
  for (int r = 0; r < M; ++r) {
    const Point<3> shift(rng.uniform(), rng.uniform(), rng.uniform());
    const auto e = error_image(f, patterns::cranley_patterson(base, shift), setup);
    const auto spectrum = image_spectrum<2>(e, P);
    std::vector<double> power;
    for (const auto& v : spectrum.values) power.push_back(std::norm(v));
    energies.push_back(spectrum.energy());
    lows.push_back(low(power));
  }
  auto t_test = [&](const std::vector<double>& x, double predicted, double bound, const char* what) {
    double mean = 0, var = 0;
    for (double v : x) mean += v / M;
    for (double v : x) var += (v - mean) * (v - mean) / (M - 1);
    const double se = std::sqrt(var / M);
    INFO(what << ": measured " << mean << " ± " << se << ", predicted " << predicted << ", bound " << bound);
    CHECK(std::abs(mean - predicted) <= 3.30 * se + bound);
    CHECK(se < 0.02 * predicted);  // the test has power: the error is resolved to 2 %
  };
  t_test(energies, expected.energy, *expected.energy_bound, "image L2 error");
  t_test(lows, low(expected.power), 9 * *expected.truncation_bound, "energy at |ω|∞ ≤ 1");
  // A different pattern's prediction is not this one's: the test can tell patterns apart.
  const auto other = expected_error_spectrum(f, patterns::Sobol<3>{}.with_seed(4)(static_cast<std::size_t>(P * P * 8)),
                                             setup, 4);
  CHECK(other.energy < 0.5 * expected.energy);
}

TEST_CASE("image error: the pattern's spectrum on the support is the direct sum, to its stated accuracy",
          "[image][accuracy]") {
  // Against a long-double sum whose phases are exact: x = x_h + x_l, x_h its first 32
  // bits, so k·x_h and k·x_l of an integer |k| < 2^20 have at most 52 and 41 significant
  // bits, which long double holds with their fractions exactly; the sum's rounding is
  // ~N·2^-64. Hard case: frequencies near 2^20 (the
  // phases' reduction matters), weights of both signs, several blocks of points.
  const std::size_t N = 3000;
  RandomSequence rng(RandomStream(17, 0));
  PointMatrix<3> points(3, static_cast<Eigen::Index>(N));
  Eigen::VectorXd weights(static_cast<Eigen::Index>(N));
  double mass = 0;
  for (std::size_t i = 0; i < N; ++i) {
    for (int d = 0; d < 3; ++d) points(d, static_cast<Eigen::Index>(i)) = rng.uniform();
    weights[static_cast<Eigen::Index>(i)] = (rng.uniform() - 0.3) / static_cast<double>(N);
    mass += std::fabs(weights[static_cast<Eigen::Index>(i)]);
  }
  const SamplingPattern<3> pattern(points, weights);
  const std::int64_t big = (std::int64_t{1} << 20) - 3;
  const std::vector<SceneFrequency<2, 1>> terms = {
      {{0, 0}, {0}, 1.0}, {{big, -7}, {5}, 1.0}, {{-3, 1000}, {-big}, 1.0}, {{11, 12}, {13}, 1.0}};
  const std::int64_t low = -9, span = 20;
  const Eigen::MatrixXcd S = detail::support_spectrum<2, 1>(pattern, terms, low, span);
  REQUIRE(S.rows() == span * span);
  REQUIRE(S.cols() == 4);
  const double bound = detail::support_spectrum_accuracy(N, 2, 1) * mass;
  double worst = 0;
  for (std::size_t t = 0; t < terms.size(); ++t)
    for (std::int64_t lin = 0; lin < span * span; lin += 7) {
      const std::int64_t m0 = lin % span + low, m1 = lin / span + low;
      const long double k[3] = {static_cast<long double>(terms[t].image[0] - m0),
                                static_cast<long double>(terms[t].image[1] - m1),
                                static_cast<long double>(terms[t].integration[0])};
      long double re = 0, im = 0;
      for (std::size_t i = 0; i < N; ++i) {
        long double turn = 0;
        for (int d = 0; d < 3; ++d) {
          const double x = points(d, static_cast<Eigen::Index>(i));
          const double high = std::floor(x * 4294967296.0) / 4294967296.0;
          const long double ph = k[d] * static_cast<long double>(high), pl = k[d] * static_cast<long double>(x - high);
          turn += (ph - std::floor(ph)) + (pl - std::floor(pl));
        }
        const long double angle = -2.0L * 3.141592653589793238462643383279502884L * (turn - std::floor(turn));
        re += weights[static_cast<Eigen::Index>(i)] * std::cos(angle);
        im += weights[static_cast<Eigen::Index>(i)] * std::sin(angle);
      }
      const std::complex<double> got = S(static_cast<Eigen::Index>(lin), static_cast<Eigen::Index>(t));
      const double err = std::abs(got - std::complex<double>(static_cast<double>(re), static_cast<double>(im)));
      worst = std::max(worst, err);
      CHECK(err <= bound);
    }
  INFO("worst error " << worst << ", bound " << bound);
  CHECK(worst > 0);
}

TEST_CASE("image error: a sample on a pixel's edge belongs to the pixel it starts", "[image][render]") {
  // The box filter's pixels are the half-open cells [j/P, (j + 1)/P): x = 1/4 of a
  // 4-pixel scanline is pixel 1's, with the filter's weight P, and nothing is lost.
  PointMatrix<2> points(2, 2);
  points << 0.25, 0.0, 0.5, 0.5;
  const SamplingPattern<2> pattern(points);
  const ImageSetup<1, 1> setup(4, PixelFilter::box(), {IntegrationWeight::uniform()});
  const auto image = estimated_image(MovingTexture<1, 1>(1.0, {}), pattern, setup);
  CHECK(image == std::vector<double>{4 * 0.5, 4 * 0.5, 0.0, 0.0});
}

namespace {
// A sampler of another library's style, without pair(): image_pattern must take value().
struct ValuesOnly {
  samplers::SobolSampler inner{9};
  double value(samplers::Pixel p, std::uint32_t i, std::uint32_t d) const { return inner.value(p, i, d); }
  int index_bits() const { return inner.index_bits(); }
  std::uint64_t samples_per_pixel() const { return inner.samples_per_pixel(); }
  std::uint64_t dimensions() const { return inner.dimensions(); }
};
}  // namespace

TEST_CASE("image pattern: the joint points are the sampler's values, bit for bit", "[image][pattern]") {
  // Through pair() (the Sobol' sampler) and through value() alone (ValuesOnly), on the
  // consecutive dimensions and on dimensions that are not a pair.
  const std::int64_t P = 5;
  const std::size_t N = 3;
  auto check = [&](const auto& sampler, const samplers::Dimensions<3>& dims) {
    const auto pattern = image_pattern<2, 1>(sampler, P, N, dims);
    const samplers::SobolSampler reference(9);
    std::size_t column = 0;
    for (std::uint32_t y = 0; y < P; ++y)
      for (std::uint32_t x = 0; x < P; ++x)
        for (std::uint32_t i = 0; i < N; ++i, ++column) {
          const auto pixel = samplers::Pixel::at(x, y);
          const auto point = pattern.point(column);
          CHECK(point[0] == (x + reference.value(pixel, i, dims[0])) / static_cast<double>(P));
          CHECK(point[1] == (y + reference.value(pixel, i, dims[1])) / static_cast<double>(P));
          CHECK(point[2] == reference.value(pixel, i, dims[2]));
        }
  };
  check(samplers::SobolSampler(9), samplers::consecutive_dimensions<3>());
  check(samplers::SobolSampler(9), samplers::Dimensions<3>{1, 2, 0});
  check(ValuesOnly{}, samplers::consecutive_dimensions<3>());
}

TEST_CASE("pixel filter: the Gaussian's spectrum and replica bounds", "[image][filter]") {
  // λ̂(ν) against Gauss–Legendre over its cut [−9.2σ, 9.2σ] (400 nodes: the profile is
  // entire, 10^-15 of its mass is below the rounding), and the replica sums against the
  // bounds, by direct summation.
  const auto rule = detail::gauss_legendre_rule(400);
  for (double sigma : {0.05, 0.5, 1.5}) {
    const PixelFilter g = PixelFilter::gaussian(sigma);
    CHECK(g.radius() == Approx(9.2 * sigma));
    for (double nu : {0.0, 0.1, 0.37, 1.0, 2.5}) {
      double integral = 0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
        const double u = g.radius() * (2 * rule.nodes[i] - 1);
        integral += 2 * g.radius() * rule.weights[i] * g.profile(u) * std::cos(2 * 3.14159265358979323846 * nu * u);
      }
      INFO("σ " << sigma << ", ν " << nu);
      CHECK(std::abs(g.spectrum(nu) - integral) <= 1e-14);
    }
    for (double nu : {0.0, 0.3, 0.5, 0.99}) {
      double all = 0, tail = 0;
      for (int s = -200; s <= 200; ++s) {
        all += std::fabs(g.spectrum(nu + s));
        if (std::abs(s) > 3) tail += std::fabs(g.spectrum(nu + s));
      }
      CHECK(all <= g.replica_sum_bound());
      CHECK(tail <= g.replica_tail_bound(3));
    }
  }
  CHECK(PixelFilter::gaussian(0.5).replica_tail_bound(4) < 1e-30);
  CHECK(PixelFilter::tent().spectrum(0.5) == Approx(4 / (3.14159265358979323846 * 3.14159265358979323846)));
}

TEST_CASE("image error: the support a scene declares for a stated tolerance", "[image][support]") {
  // The hat shutter's band R: the least R with F·W_tail(R) ≤ τ, W_tail(R) = 4/(π²(R − 1))
  // (image/weight.hpp), so the band found leaves out at most τ and one less would not.
  const auto f = scanline_texture();
  const ImageSetup<1, 1> hat(16, PixelFilter::tent(), {IntegrationWeight::hat()});
  for (double tolerance : {0.1, 3e-3, 1e-3}) {
    const SceneTruncation cut = support_for_tolerance(f, hat, tolerance);
    INFO("τ " << tolerance << ": R = " << cut.weight_band);
    CHECK(f.weighted_spectrum(hat, cut).left_out <= tolerance);
    CHECK(f.weighted_spectrum(hat, {cut.harmonics, cut.weight_band - 1}).left_out > tolerance);
  }
  // The uniform shutter needs no band; an edge's spectrum cannot be held to a tolerance.
  const ImageSetup<1, 1> box(16, PixelFilter::tent(), {IntegrationWeight::uniform()});
  CHECK(support_for_tolerance(f, box, 1e-9).weight_band == 0);
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(support_for_tolerance(moving_edge<1>({1}, 0.2, 0.3), hat, 1e-3), Contains("not absolutely summable"));
  CHECK_THROWS_WITH(support_for_tolerance(f, hat, 0.0), Contains("must be positive"));
}

TEST_CASE("image error: bad input is refused with a clear error", "[image][errors]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH((ImageSetup<1, 1>(0, PixelFilter::box())), Contains("pixels per axis, not 0"));
  CHECK_THROWS_WITH((ImageSetup<2, 1>(std::int64_t{1} << 15, PixelFilter::box())), Contains("pixels per axis"));
  CHECK_THROWS_WITH(PixelFilter(static_cast<FilterShape>(7)), Contains("pixel filter's shape"));
  CHECK_THROWS_WITH(PixelFilter::gaussian(0.0), Contains("σ = 0 pixels must lie in (0, 1.5]"));
  CHECK_THROWS_WITH(PixelFilter::gaussian(-1.0), Contains("must lie in (0, 1.5]"));
  CHECK_THROWS_WITH(PixelFilter::gaussian(std::nan("")), Contains("must lie in (0, 1.5]"));
  CHECK_THROWS_WITH(PixelFilter::gaussian(2.0), Contains("must lie in (0, 1.5]"));
  CHECK_THROWS_WITH(IntegrationWeight(static_cast<WeightShape>(-1)), Contains("integration weight's shape"));
  CHECK_THROWS_WITH(image_spectrum<1>(std::vector<double>(15, 0.0), 16), Contains("has 16 values, not 15"));
  CHECK_THROWS_WITH(image_spectrum<1>(std::vector<double>{0.0, std::nan("")}, 2), Contains("not finite"));
  CHECK_THROWS_WITH((image_pattern<1, 1>(samplers::SobolSampler(1), 4, 0)), Contains("at least one sample"));
  CHECK_THROWS_WITH((MovingTexture<1, 1>(0.0, {{{1}, {0}, std::nan(""), 0.0}})), Contains("must be finite"));
  const auto pattern = image_pattern<1, 1>(samplers::SobolSampler(1), 4, 1);
  const ImageSetup<1, 1> setup(4, PixelFilter::tent(), {IntegrationWeight::hat()});
  CHECK_THROWS_WITH(predicted_error_spectrum(scanline_texture(), pattern, setup, -1), Contains("S = -1"));
  CHECK_THROWS_WITH(predicted_error_spectrum(scanline_texture(), pattern, setup, 1, {0, -2}), Contains("R = -2"));
  // A scene whose support, with the pixel grid's replicas, leaves the range where the
  // phases are exact.
  const MovingTexture<1, 1> far(0.0, {{{(std::int64_t{1} << 40) - 2}, {0}, 1.0, 0.0}});
  CHECK_THROWS_WITH(predicted_error_spectrum(far, pattern, setup, 1), Contains("past the grid's 2^40"));
  CHECK_THROWS_WITH(expected_error_spectrum(far, pattern, setup, 1), Contains("past the grid's 2^40"));
}
