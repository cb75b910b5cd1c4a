// SPDX-License-Identifier: MIT
// spectrum/direct.hpp: the exact evaluator against an exact-phase long-double oracle.
//
// The stated accuracy is |Ŝ_computed(k) − Ŝ(k)| ≤ 1e-13 · Σ_i|w_i| (issue 2). The
// evaluator's worst-case analysis gives about 4e-14 in 2-D (see direct.hpp); the oracle's
// own error is below 1e-18 (exact phases, long double, compensated).
#include <freqmc/freqmc.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "oracle.hpp"

using namespace freqmc;

namespace {

constexpr double kTolerance = 1e-13;

/// N points with the hard cases first (0, the largest double below 1, the least
/// subnormal, 1/2, a tight cluster), then uniform ones; weights of both signs.
template <int Dim>
SamplingPattern<Dim> hard_pattern(std::size_t n, std::uint64_t seed) {
  const double special[] = {0.0, detail::kBelowOne, std::numeric_limits<double>::denorm_min(), 0.5,
                            0.3, 0.3 + 1e-15, 0.3 - 1e-15, 1e-300};
  PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(n));
  Eigen::VectorXd weights(static_cast<Eigen::Index>(n));
  const RandomStream s(seed, 0, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 0; j < Dim; ++j)
      points(j, static_cast<Eigen::Index>(i)) = i < 8 ? special[(i + 3 * j) % 8] : s.uniform(i * Dim + j);
    weights[static_cast<Eigen::Index>(i)] = s.uniform(n * Dim + i) - 0.3;
  }
  return SamplingPattern<Dim>(std::move(points), std::move(weights));
}

template <int Dim>
double worst_error(const SamplingPattern<Dim>& p, const Spectrum<Dim>& s, std::size_t samples) {
  const auto& g = s.grid();
  double worst = 0.0;
  const std::size_t stride = std::max<std::size_t>(1, g.size() / samples);
  for (std::size_t f = 0; f < g.size(); f += stride) worst = std::max(worst, std::abs(s[f] - oracle::spectrum<Dim>(p, g.frequency(f))));
  // The corners of the grid: the largest |k|.
  for (std::size_t f : {std::size_t{0}, g.size() - 1})
    worst = std::max(worst, std::abs(s[f] - oracle::spectrum<Dim>(p, g.frequency(f))));
  return worst / oracle::mass(p);
}

}  // namespace

TEST_CASE("the grid evaluator matches the oracle in 1, 2 and 3 dimensions", "[direct]") {
  const auto p1 = hard_pattern<1>(3000, 1);
  CHECK(worst_error(p1, direct_spectrum(p1, FrequencyGrid<1>(700)), 200) <= kTolerance);
  const auto p2 = hard_pattern<2>(2000, 2);
  CHECK(worst_error(p2, direct_spectrum(p2, FrequencyGrid<2>(40)), 200) <= kTolerance);
  const auto p3 = hard_pattern<3>(1500, 3);
  CHECK(worst_error(p3, direct_spectrum(p3, FrequencyGrid<3>(9)), 200) <= kTolerance);
  // Grids of every small size, including K = 0 and sizes that do not factor evenly in 1-D.
  for (std::int64_t K : {0, 1, 2, 3, 5, 17, 255, 256, 257}) {
    INFO("K = " << K);
    CHECK(worst_error(p1, direct_spectrum(p1, FrequencyGrid<1>(K)), 50) <= kTolerance);
  }
}

TEST_CASE("the evaluator keeps its accuracy at |k| = 10^6", "[direct][hard]") {
  // 1-D grid up to K = 10^6: every table row comes from the exact phase of the
  // oracle's integer arithmetic, so large k costs nothing.
  const auto p = hard_pattern<1>(1200, 4);
  const Spectrum<1> s = direct_spectrum(p, FrequencyGrid<1>(1000000));
  CHECK(worst_error(p, s, 60) <= kTolerance);
  for (std::int64_t k : {999999, 1000000, -1000000, 524288, 123457})
    CHECK(std::abs(s({k}) - oracle::spectrum<1>(p, Frequency<1>{k})) <= kTolerance * oracle::mass(p));
  // 2-D at ‖k‖∞ = 10^6 through the frequency list.
  const auto q = hard_pattern<2>(5000, 5);
  const std::vector<Frequency<2>> ks = {{1000000, -999999}, {-1000000, 1000000}, {3, 1000000}, {777777, 0}};
  const Eigen::VectorXcd v = direct_spectrum(q, FrequencyList<2>(ks));
  for (std::size_t m = 0; m < ks.size(); ++m)
    CHECK(std::abs(v[static_cast<Eigen::Index>(m)] - oracle::spectrum<2>(q, ks[m])) <= kTolerance * oracle::mass(q));
}

TEST_CASE("the evaluator keeps its accuracy at N = 10^6", "[direct][hard]") {
  const auto p = hard_pattern<2>(1000000, 6);
  const Spectrum<2> s = direct_spectrum(p, FrequencyGrid<2>(3));
  CHECK(worst_error(p, s, 6) <= kTolerance);
  const auto q = hard_pattern<1>(1000000, 7);
  const std::vector<Frequency<1>> ks = {{1}, {1000000}, {-999983}};
  const Eigen::VectorXcd v = direct_spectrum(q, FrequencyList<1>(ks));
  for (std::size_t m = 0; m < ks.size(); ++m)
    CHECK(std::abs(v[static_cast<Eigen::Index>(m)] - oracle::spectrum<1>(q, ks[m])) <= kTolerance * oracle::mass(q));
}

TEST_CASE("real frequencies are evaluated with exact phases too", "[direct]") {
  const auto p = hard_pattern<2>(3000, 8);
  Eigen::Matrix<double, 2, Eigen::Dynamic> omega(2, 4);
  omega << 0.5, -123.456, 1e6 + 0.25, 3.0e9 + 0.125, 1.0 / 3.0, 7.77, -0.001, 12345.678;
  const Eigen::VectorXcd v = direct_spectrum(p, FrequencyList<2>(omega));
  for (Eigen::Index m = 0; m < omega.cols(); ++m) {
    const double w[2] = {omega(0, m), omega(1, m)};
    CHECK(std::abs(v[m] - oracle::spectrum_at<2>(p, w)) <= kTolerance * oracle::mass(p));
  }
}

TEST_CASE("one point: Ŝ(k) = w e^{-2πi k·x}, the grid is Hermitian, list and grid agree", "[direct]") {
  PointMatrix<2> x(2, 1);
  x << 0.123456789, detail::kBelowOne;
  const SamplingPattern<2> p(x, Eigen::VectorXd::Constant(1, -2.5));
  const Spectrum<2> s = direct_spectrum(p, FrequencyGrid<2>(6));
  for (std::size_t f = 0; f < s.size(); ++f) {
    const Frequency<2> k = s.grid().frequency(f);
    CHECK(std::abs(s[f] - oracle::spectrum<2>(p, k)) <= 2.5 * kTolerance);
    CHECK(s({-k[0], -k[1]}) == std::conj(s[f]));
  }
  CHECK(std::abs(direct_spectrum(p, Frequency<2>{3, -5}) - s({3, -5})) <= 2.5 * kTolerance);
  const auto q = hard_pattern<3>(700, 9);
  const Spectrum<3> g = direct_spectrum(q, FrequencyGrid<3>(4));
  std::vector<Frequency<3>> ks;
  for (std::size_t f = 0; f < g.size(); f += 7) ks.push_back(g.grid().frequency(f));
  const Eigen::VectorXcd l = direct_spectrum(q, FrequencyList<3>(ks));
  for (std::size_t m = 0; m < ks.size(); ++m)
    CHECK(std::abs(l[static_cast<Eigen::Index>(m)] - g(ks[m])) <= 2 * kTolerance * oracle::mass(q));
}

TEST_CASE("the rotation recurrence drifts less than its bound between anchors", "[direct]") {
  // Rows between exact anchors come from z ← z·r. The rounding of r (about 2u) is the
  // same at every step, so without anchors the error grows linearly, ~k·2u (4096
  // rows: ~1e-12). With an anchor every 16 rows the bound is 15 steps × (2u for r +
  // 3u for one complex product) + 2u for the anchor = 77u < 1e-14.
  const std::size_t b = 64;
  const RandomStream s(10, 0, 0);
  std::vector<double> x(b), rc(b), rs(b);
  for (std::size_t i = 0; i < b; ++i) x[i] = s.uniform(i);
  x[0] = detail::kBelowOne;
  for (std::int64_t step : {1, 1000, 999983}) {
    const std::int64_t count = 4096;
    std::vector<double> table(2 * count * b);
    detail::trig_table(x.data(), b, step, count, table.data(), b, rc.data(), rs.data());
    double worst = 0.0;
    for (std::int64_t k = 0; k < count; ++k)
      for (std::size_t i = 0; i < b; ++i) {
        const long double angle = 2.0L * oracle::kPi * oracle::turns(step * k, x[i]);
        worst = std::max({worst, std::abs(static_cast<double>(table[k * b + i] - std::cos(angle))),
                          std::abs(static_cast<double>(table[(count + k) * b + i] - std::sin(angle)))});
      }
    INFO("step " << step);
    CHECK(worst <= 1e-14);
  }
}

TEST_CASE("views and mixed layouts give the same spectrum as the owning pattern", "[direct]") {
  const auto p = hard_pattern<2>(600, 11);
  std::vector<double> interleaved(2 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    interleaved[2 * i] = p.coordinate(0, i);
    interleaved[2 * i + 1] = p.coordinate(1, i);
  }
  const SamplingPatternView<2> v(interleaved.data(), p.size(), PointLayout::by_point, p.weights().data());
  const auto a = direct_spectrum(p, FrequencyGrid<2>(5)), b = direct_spectrum(v, FrequencyGrid<2>(5));
  for (std::size_t f = 0; f < a.size(); ++f) CHECK(a[f] == b[f]);
}

#if defined(_OPENMP)
TEST_CASE("results are bit-identical for any thread count", "[direct][openmp]") {
  const auto p = hard_pattern<2>(300000, 12);
  omp_set_num_threads(1);
  const auto one = direct_spectrum(p, FrequencyGrid<2>(20));
  omp_set_num_threads(2);
  const auto two = direct_spectrum(p, FrequencyGrid<2>(20));
  omp_set_num_threads(3);
  const auto three = direct_spectrum(p, FrequencyGrid<2>(20));
  for (std::size_t f = 0; f < one.size(); ++f) {
    REQUIRE(one[f] == two[f]);
    REQUIRE(one[f] == three[f]);
  }
}
#endif
