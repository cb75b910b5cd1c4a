// SPDX-License-Identifier: MIT
// spectrum/fast.hpp: the non-uniform FFT against the exact evaluator.
//
// Contract: |Ŝ_fast(k) − Ŝ(k)| ≤ tol · Σ_i|w_i| for every k of the grid, tol ∈ [1e-14,
// 1e-2]. References: the long-double oracle (tests/oracle.hpp, phases exact, error
// ≈ 2^-64 relative per term: 10^-16 of the smallest tolerance) for small patterns,
// closed forms for the large crowded ones, and the exact evaluator (within
// kDirectAccuracy = 1e-13·Σ|w_i|, added to the allowance) where neither is practical.
#include <freqmc/fft.hpp>
#include <freqmc/freqmc.hpp>
#include <freqmc/spectrum/spectrum.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <limits>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <string>
#include <thread>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "oracle.hpp"

using namespace freqmc;

namespace {

enum class Points { uniform, seams, clustered, single };

/// Hard inputs: points on the torus seams (0 and the largest double below 1), a tight
/// cluster (every point within 1e-9 of one place: the phases of all points align, the
/// worst case of the error model), one point; weights of both signs.
template <int Dim>
SamplingPattern<Dim> hard_points(Points kind, std::size_t n, std::uint64_t seed) {
  if (kind == Points::single) n = 1;
  PointMatrix<Dim> x(Dim, static_cast<Eigen::Index>(n));
  Eigen::VectorXd w(static_cast<Eigen::Index>(n));
  const RandomStream s(seed, static_cast<std::uint64_t>(kind), 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 0; j < Dim; ++j) {
      const double u = s.uniform(i * Dim + static_cast<std::size_t>(j));
      double v = u;
      if (kind == Points::seams) v = (i + static_cast<std::size_t>(j)) % 3 == 0 ? 0.0 : (i + j) % 3 == 1 ? detail::kBelowOne : u;
      if (kind == Points::clustered) v = 0.3141592653 + 1e-9 * u;
      if (kind == Points::single) v = 0.7071067811865476;
      x(j, static_cast<Eigen::Index>(i)) = v;
    }
    w[static_cast<Eigen::Index>(i)] = s.uniform(1000000 + i) - 0.35;
  }
  return SamplingPattern<Dim>(std::move(x), std::move(w));
}

template <int Dim>
double relative_error(const Spectrum<Dim>& fast, const Spectrum<Dim>& exact, double mass) {
  double worst = 0.0;
  for (std::size_t f = 0; f < fast.size(); ++f) worst = std::max(worst, std::abs(fast[f] - exact[f]));
  return worst / mass;
}

template <int Dim>
void check_contract(std::int64_t K, std::size_t n) {
  const FrequencyGrid<Dim> grid(K);
  for (Points kind : {Points::uniform, Points::seams, Points::clustered, Points::single}) {
    const auto p = hard_points<Dim>(kind, n, 7);
    Spectrum<Dim> exact(grid);
    for (std::size_t f = 0; f < grid.size(); ++f) exact[f] = oracle::spectrum<Dim>(p, grid.frequency(f));
    const double mass = oracle::mass(p);
    for (double tol : {1e-2, 1e-4, 1e-6, 1e-9, 1e-12, 1e-14}) {
      const char* names[] = {"uniform", "seams", "clustered", "single"};
      INFO(Dim << "-D, K = " << K << ", " << names[static_cast<int>(kind)] << ", tol " << tol);
      bool reachable = true;
      try {
        FastSpectrum<Dim> plan(grid, tol, p.size());
        const double err = relative_error(plan(p), exact, mass);
        std::printf("  %d-D  K=%-4lld %-9s tol %.0e: W=%2d σ=%.2f  bound %.1e  error %.1e\n", Dim,
                    static_cast<long long>(K), names[static_cast<int>(kind)], tol, plan.width(), plan.upsampling(),
                    plan.error_bound(), err);
        CHECK(err <= tol);
      } catch (const freqmc::invalid_argument& e) {
        reachable = false;
        std::printf("  %d-D  K=%-4lld %-9s tol %.0e: refused (%s)\n", Dim, static_cast<long long>(K),
                    names[static_cast<int>(kind)], tol, "needs the direct evaluator");
      }
      // Only the tightest tolerance may be out of the fast evaluator's reach.
      if (tol > 1e-14) CHECK(reachable);
    }
  }
}

}  // namespace

TEST_CASE("the fast evaluator keeps |error| ≤ tol·Σ|w| on hard inputs, 1-D", "[fast]") {
  std::printf("fast vs direct, max over the grid of |Ŝ_fast − Ŝ| / Σ|w_i|:\n");
  check_contract<1>(100, 300);  // K even
  check_contract<1>(257, 300);  // K odd
}

TEST_CASE("the fast evaluator keeps |error| ≤ tol·Σ|w| on hard inputs, 2-D", "[fast]") {
  check_contract<2>(24, 400);
  check_contract<2>(31, 400);
}

TEST_CASE("the fast evaluator keeps |error| ≤ tol·Σ|w| on hard inputs, 3-D", "[fast]") {
  check_contract<3>(6, 300);
  check_contract<3>(9, 300);
}

namespace {

/// A crowded pattern with a closed-form spectrum: on axis j, m_j points c_j + i·h_j
/// (h_j = ulp(c_j), every coordinate exact), all of them in one cell of the fine grid;
/// the pattern's default weights, all w = fl(1/N), so Ŝ(k) = w·Π_j Ŝ_j(k_j) with
/// Ŝ_j(k) = e^{−2πikc} e^{−iπk(m−1)h} sin(πkmh)/sin(πkh),
/// evaluated in long double (k·c is exact; relative error ≈ 10^-18).
template <int Dim>
struct LatticeCluster {
  std::array<double, Dim> c;
  std::array<std::size_t, Dim> m;

  SamplingPattern<Dim> pattern() const {
    std::size_t N = 1;
    for (std::size_t mj : m) N *= mj;
    PointMatrix<Dim> x(Dim, static_cast<Eigen::Index>(N));
    for (std::size_t i = 0; i < N; ++i) {
      std::size_t rest = i;
      for (int j = 0; j < Dim; ++j) {
        const double h = std::nextafter(c[j], 2.0) - c[j];
        x(j, static_cast<Eigen::Index>(i)) = c[j] + static_cast<double>(rest % m[j]) * h;
        rest /= m[j];
      }
    }
    return SamplingPattern<Dim>(std::move(x));
  }
  std::complex<double> spectrum(const Frequency<Dim>& k, double weight) const {
    std::complex<long double> s = weight;
    for (int j = 0; j < Dim; ++j) {
      const long double h = std::nextafter(c[j], 2.0) - c[j], kj = static_cast<long double>(k[j]);
      const long double mj = static_cast<long double>(m[j]);
      const long double turn = kj * c[j] - std::floor(kj * c[j]);
      const long double amplitude =
          k[j] == 0 ? mj : std::sin(oracle::kPi * kj * mj * h) / std::sin(oracle::kPi * kj * h);
      const long double phase = -2.0L * oracle::kPi * turn - oracle::kPi * kj * (mj - 1.0L) * h;
      s *= std::complex<long double>(amplitude * std::cos(phase), amplitude * std::sin(phase));
    }
    return {static_cast<double>(s.real()), static_cast<double>(s.imag())};
  }
};

/// Millions of points in one cell: the rounding of their sum must not grow with N
/// (DESIGN §4). A plain sum of 10^7 kernel values in one double errs by up to
/// N·u ≈ 10^-9 (6·10^-13 relative measured at 1-D, 10^7 points): above these tolerances.
template <int Dim>
void check_crowded(const LatticeCluster<Dim>& cluster, std::int64_t K, std::initializer_list<double> tolerances) {
  const auto p = cluster.pattern();
  const FrequencyGrid<Dim> grid(K);
  for (double tol : tolerances) {
    const FastSpectrum<Dim> plan(grid, tol, p.size());
    const Spectrum<Dim> fast = plan(p);
    double worst = 0.0;
    for (std::size_t f = 0; f < grid.size(); ++f)
      worst = std::max(worst, std::abs(fast[f] - cluster.spectrum(grid.frequency(f), p.weight(0))));
    const double err = worst / oracle::mass(p);
    std::printf("  crowded %d-D, N = %zu, K = %lld, tol %.0e: W = %d, error %.1e\n", Dim, p.size(),
                static_cast<long long>(K), tol, plan.width(), err);
    INFO(Dim << "-D, N = " << p.size() << ", tol " << tol << ": error " << err);
    CHECK(err <= tol);
  }
}

}  // namespace

TEST_CASE("the fast evaluator's rounding does not grow with the points per cell", "[fast][crowded]") {
  check_crowded<1>({{{0.25}}, {{10000000}}}, 20, {2e-13, 1e-12});
  check_crowded<2>({{{0.625, 0.375}}, {{1500, 1000}}}, 12, {1e-12, 1e-9});
  check_crowded<3>({{{0.75, 0.3, 0.55}}, {{160, 160, 160}}}, 5, {1e-12});
}

namespace {

/// Points on the fine grid's nodes x = m/n and cell centres x = (m + ½)/n, and one ulp
/// either side: there fl(x·n) and the exact product x·n fall on different sides of the
/// integer (or half-integer) where the leftmost tap ⌈x·n − W/2⌉ changes, so a tap computed
/// two ways (one fused into an FMA, one rounded first) differs by one row. The bucket sort
/// and the spreading must agree: otherwise points are written outside their slab.
/// Each axis draws its coordinate from those values (and 0, and the largest double below
/// 1); weights of both signs. Checked against the exact evaluator for every (σ, W) a plan
/// can choose, with tol set to that pair's bound so the plan takes exactly that width.
/// Allowance: the plan's bound plus the exact evaluator's kDirectAccuracy (1e-13·Σ|w|).
template <int Dim>
void check_nodes_and_centres(std::int64_t K, std::size_t N) {
  const FrequencyGrid<Dim> grid(K);
  std::vector<int> widths;
  for (std::size_t si = 0; si < std::size(detail::kUpsampling); ++si)
    for (int W = detail::kMinWidth; W <= detail::kMaxWidth; ++W) {
      const double bound = detail::kernel_error_bound(si, W, Dim);
      if (!(bound >= 1e-14 && bound <= 1e-2)) continue;
      typename FastSpectrum<Dim>::Options options;
      options.upsampling = detail::kUpsampling[si];
      const FastSpectrum<Dim> plan(grid, bound, N, options);
      if (plan.width() != W) continue;  // a narrower width reaches this bound too
      widths.push_back(W);
      const std::int64_t n = plan.fine_size();
      const double nn = static_cast<double>(n);
      std::vector<double> values{0.0, detail::kBelowOne};
      for (std::int64_t m = 0; m < n; ++m)
        for (double c : {static_cast<double>(m) / nn, (static_cast<double>(m) + 0.5) / nn}) {
          values.push_back(c);
          if (c > 0.0) values.push_back(std::nextafter(c, 0.0));
          if (std::nextafter(c, 1.0) < 1.0) values.push_back(std::nextafter(c, 1.0));
        }
      const RandomStream s(2027, static_cast<std::uint64_t>(si * 100 + static_cast<std::size_t>(W)), Dim);
      PointMatrix<Dim> x(Dim, static_cast<Eigen::Index>(N));
      Eigen::VectorXd w(static_cast<Eigen::Index>(N));
      for (std::size_t i = 0; i < N; ++i) {
        for (int j = 0; j < Dim; ++j)
          x(j, static_cast<Eigen::Index>(i)) = values[i < values.size() && j == 0 ? i : s.bits(i * Dim + j) % values.size()];
        w[static_cast<Eigen::Index>(i)] = s.uniform(N * Dim + i) - 0.4;
      }
      const SamplingPattern<Dim> p(std::move(x), std::move(w));
      const double err = relative_error(plan(p), direct_spectrum(p, grid), oracle::mass(p));
      INFO(Dim << "-D, σ = " << plan.upsampling() << ", W = " << W << ", n = " << n << ": bound " << bound
               << ", error " << err);
      CHECK(err <= bound + detail::kDirectAccuracy);
    }
  // Every width from the narrowest a tolerance ≤ 1e-2 allows up to the widest.
  std::sort(widths.begin(), widths.end());
  widths.erase(std::unique(widths.begin(), widths.end()), widths.end());
  INFO(Dim << "-D: widths " << widths.front() << " … " << widths.back() << ", " << widths.size() << " of them");
  CHECK(widths.back() == detail::kMaxWidth);
  CHECK(widths.size() == static_cast<std::size_t>(detail::kMaxWidth - widths.front() + 1));
}

}  // namespace

TEST_CASE("points on the fine grid's nodes and cell centres spread correctly, every width, 1-D to 3-D", "[fast][nodes]") {
  check_nodes_and_centres<1>(40, 3000);
  check_nodes_and_centres<2>(9, 3000);
  check_nodes_and_centres<3>(4, 3000);
  // The library's own regular grids sit on nodes of fine grids that are multiples of their
  // size: 40³ points with K = 12, through spectrum(), and m² points in 2-D.
  const auto grid = patterns::regular_grid<3>(40);
  const FrequencyGrid<3> g(12);
  CHECK(relative_error(spectrum(grid, g, 1e-9), direct_spectrum(grid, g), 1.0) <= 1e-9 + detail::kDirectAccuracy);
  for (std::size_t m : {std::size_t{64}, std::size_t{81}, std::size_t{100}}) {
    const auto regular2 = patterns::regular_grid<2>(m);
    const FrequencyGrid<2> g2(static_cast<std::int64_t>(m / 2));
    CHECK(relative_error(spectrum(regular2, g2, 1e-10), direct_spectrum(regular2, g2), 1.0) <=
          1e-10 + detail::kDirectAccuracy);
  }
}

TEST_CASE("the kernel error table bounds the one-point error at random (ξ, δ)", "[fast][kernel]") {
  // The table was sampled on 1025 × 512 points and multiplied by 1.5. Here 4000 random
  // points per entry must stay below it, and its sampled maximum must be attained to
  // within a factor 3 (the table is an upper bound, not a loose one).
  const RandomStream s(11, 0, 0);
  for (std::size_t si = 0; si < std::size(detail::kUpsampling); ++si)
    for (int W = detail::kMinWidth; W <= detail::kMaxWidth; W += 2) {
      const double sigma = detail::kUpsampling[si], table = detail::kKernelError[si][W - detail::kMinWidth];
      const detail::SpreadKernel kernel = detail::es_kernel(W, sigma);
      const detail::KernelTransform transform(kernel);
      double worst = 0.0;
      for (int t = 0; t < 4000; ++t) {
        const double xi = s.uniform(2 * t) / (2 * sigma), delta = s.uniform(2 * t + 1);
        worst = std::max(worst, detail::one_point_error_at(kernel, transform, xi, delta));
      }
      INFO("σ = " << sigma << ", W = " << W << ": table " << table << ", random max " << worst);
      CHECK(worst <= table);
      CHECK(worst * 3.0 >= table / 1.5);
    }
}

TEST_CASE("the tabulated fit error is what the polynomials make", "[fast][kernel]") {
  // kKernelFitError was written by the generator from the same computation, times 1.5
  // and rounded up by 0.1 %: it must be at least the computed value, and not more than
  // 1.6 times it (at W ≥ 13 the value is rounding, which this build's compiler may do
  // differently from the generator's: 2 % measured with and without FMA contraction,
  // 6 % allowed).
  for (std::size_t si = 0; si < std::size(detail::kUpsampling); ++si)
    for (int W = detail::kMinWidth; W <= detail::kMaxWidth; ++W) {
      const detail::SpreadKernel kernel = detail::es_kernel(W, detail::kUpsampling[si]);
      const detail::KernelPolynomials poly(kernel, (W + 3) / 4 * 4, detail::kernel_degree(W));
      const double fit = poly.relative_fit_error(kernel, 0.5 / detail::kUpsampling[si]);
      const double table = detail::kKernelFitError[si][W - detail::kMinWidth];
      INFO("σ = " << detail::kUpsampling[si] << ", W = " << W << ": computed " << fit << ", table " << table);
      CHECK(table >= fit);
      CHECK(table <= 1.6 * fit);
    }
}

TEST_CASE("the taps' summed fit error, counted in the bound, is sampled well", "[fast][kernel]") {
  // The bound counts 2·tap_sum_fit_error (the sum over a point's W taps of |p_j − φ_j|,
  // its maximum over 513 offsets): at 20 000 random offsets the sum must stay below it,
  // for every width and upsampling, the edge taps' √ behaviour included.
  const RandomStream s(13, 0, 0);
  for (std::size_t si = 0; si < std::size(detail::kUpsampling); ++si)
    for (int W = detail::kMinWidth; W <= detail::kMaxWidth; ++W) {
      const detail::SpreadKernel kernel = detail::es_kernel(W, detail::kUpsampling[si]);
      const detail::KernelPolynomials poly(kernel, (W + 3) / 4 * 4, detail::kernel_degree(W));
      const double bound = 2.0 * poly.tap_sum_fit_error(kernel);
      double worst = 0.0;
      for (int t = 0; t < 20000; ++t) worst = std::max(worst, poly.tap_sum_fit_error_at(kernel, s.uniform(static_cast<std::uint64_t>(t))));
      INFO("σ = " << detail::kUpsampling[si] << ", W = " << W << ": random max " << worst << ", bound " << bound);
      CHECK(worst <= bound);
      // The sum is a real quantity, not a zero that would make the check vacuous.
      CHECK(worst > 0.0);
    }
}

namespace {
// N points of which a share `crowd` lies within 10^-3 of (0.3, 0.3) (crowded buckets),
// the others uniform (plain buckets beside them).
SamplingPattern<2> partly_crowded(std::size_t N, double crowd, std::uint64_t r) {
  const SamplingPattern<2> u = patterns::Poisson<2>{8}(N, r);
  PointMatrix<2> x = u.points();
  Eigen::VectorXd w(static_cast<Eigen::Index>(N));
  for (std::size_t i = 0; i < N; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    if (static_cast<double>(i) < crowd * static_cast<double>(N))
      for (int j = 0; j < 2; ++j) x(j, c) = 0.3 + 1e-3 * x(j, c);
    w[c] = 0.7 - x(0, c);
  }
  return SamplingPattern<2>(std::move(x), std::move(w));
}
}  // namespace

TEST_CASE("crowded buckets leave the plan's scratch clean for the next pattern", "[fast][crowded]") {
  // Crowded buckets use scratch buffers that must be zero again after each evaluation:
  // a plan evaluating A, then B, then A must give A's bits both times and B the bits
  // of a fresh plan; and the crowded result must hold the tolerance against the exact
  // evaluator on sampled frequencies (error ≤ tol·Σ|w_i|, the a-priori bound).
  const FrequencyGrid<2> grid(24);
  const double tol = 1e-11;
  const SamplingPattern<2> a = partly_crowded(400000, 0.8, 1), b = partly_crowded(300000, 0.5, 2);
  const FastSpectrum<2> plan(grid, tol, a.size());
  const Spectrum<2> a1 = plan(a), b1 = plan(b), a2 = plan(a);
  const Spectrum<2> b_fresh = FastSpectrum<2>(grid, tol, a.size())(b);
  for (std::size_t f = 0; f < grid.size(); ++f) {
    REQUIRE(a1[f] == a2[f]);
    REQUIRE(b1[f] == b_fresh[f]);
  }
  double mass = 0;
  for (std::size_t i = 0; i < a.size(); ++i) mass += std::abs(a.weight(i));
  std::vector<Frequency<2>> ks;
  for (std::int64_t k = -24; k <= 24; k += 7) ks.push_back({k, 24 - std::abs(k)});
  const Eigen::VectorXcd exact = direct_spectrum(a, FrequencyList<2>(ks));
  for (std::size_t m = 0; m < ks.size(); ++m) CHECK(std::abs(a1(ks[m]) - exact[static_cast<Eigen::Index>(m)]) <= tol * mass);
}

TEST_CASE("fast spectra are Hermitian, and a plan serves many patterns and threads", "[fast][threads]") {
  const FrequencyGrid<2> grid(40);
  const FastSpectrum<2> plan(grid, 1e-10, 2000);
  std::vector<SamplingPattern<2>> patterns;
  for (std::uint64_t r = 0; r < 8; ++r) patterns.push_back(patterns::Jittered<2>{5}(2025, r));
  std::vector<Spectrum<2>> alone;
  for (const auto& p : patterns) alone.push_back(plan(p));
  for (std::size_t f = 0; f < alone[0].size(); ++f) {
    const auto k = grid.frequency(f);
    REQUIRE(alone[0]({-k[0], -k[1]}) == std::conj(alone[0][f]));
  }
  // A plan measured by FFTW gives the same spectrum up to FFT rounding.
  FastSpectrum<2>::Options measured;
  measured.rigor = fftw::Rigor::measure;
  const FastSpectrum<2> tuned(grid, 1e-10, 2000, measured);
  const Spectrum<2> again = tuned(patterns[0]);
  for (std::size_t f = 0; f < grid.size(); ++f) REQUIRE(std::abs(again[f] - alone[0][f]) <= 1e-13);
  // Eight threads at once on the same plan: the same bits as one at a time.
  std::vector<Spectrum<2>> together(patterns.size(), Spectrum<2>(grid));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < patterns.size(); ++t)
    threads.emplace_back([&, t] { together[t] = plan(patterns[t]); });
  for (auto& th : threads) th.join();
  for (std::size_t t = 0; t < patterns.size(); ++t)
    for (std::size_t f = 0; f < grid.size(); ++f) REQUIRE(together[t][f] == alone[t][f]);
}

TEST_CASE("the fast evaluator refuses what it cannot do, naming the value", "[fast]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(FastSpectrum<2>(FrequencyGrid<2>(10), 1e-15), Contains("1e-14"));
  CHECK_THROWS_WITH(FastSpectrum<2>(FrequencyGrid<2>(10), 0.5), Contains("tolerance"));
  CHECK_THROWS_AS(FastSpectrum<1>(FrequencyGrid<1>(10), std::nan("")), freqmc::invalid_argument);
  FastSpectrum<2>::Options o;
  o.upsampling = 1.75;
  CHECK_THROWS_WITH(FastSpectrum<2>(FrequencyGrid<2>(10), 1e-6, 0, o), Contains("1.75"));
  o.upsampling = 1.25;  // σ = 1.25 cannot reach 1e-12 with W ≤ 16
  CHECK_THROWS_WITH(FastSpectrum<2>(FrequencyGrid<2>(10), 1e-12, 0, o), Contains("direct_spectrum"));
}

TEST_CASE("the fast evaluator refuses grids beyond FFTW's sizes or the machine's memory", "[fast]") {
  using Catch::Matchers::Contains;
  // 1-D, K = 1.5·10^9: every σ needs more than INT_MAX cells; 3-D, K = 10^5: ≥ 10^16 cells.
  CHECK(detail::choose_spread_parameters(1, 1500000000, 1000, 1e-6).fine == 0);
  CHECK(detail::choose_spread_parameters(3, 100000, 1000, 1e-6).fine == 0);
  CHECK_THROWS_WITH(FastSpectrum<1>(FrequencyGrid<1>(1500000000), 1e-6, 1000), Contains("direct_spectrum"));
  CHECK_THROWS_WITH(FastSpectrum<3>(FrequencyGrid<3>(100000), 1e-6, 1000), Contains("memory"));
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FREQMC_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define FREQMC_TEST_SANITIZED 1
#endif
#endif

#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33)) && !defined(FREQMC_TEST_SANITIZED)
// The heap in use (glibc: every arena's allocated chunks, and the mmap'ed blocks).
double heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks) + static_cast<double>(m.hblkhd);
}

// What one evaluation leaves allocated in a plan's workspace pool (the fine grid, its
// transform, the slab buffers, the sorted copy of the pattern), measured on the heap,
// against fast_memory_bytes (which leaves out the sorted copy: N records of Dim + 1
// doubles, on whole 2 MiB pages where large enough, and a 4-byte bucket index; measured
// on the heap too, by a sort of its own).
template <int Dim>
void check_memory_estimate(std::int64_t K, double tol, std::size_t N, bool crowded) {
  const auto p = patterns::Poisson<Dim>{3}(N, 0);
  const FastSpectrum<Dim> plan(FrequencyGrid<Dim>(K), tol, N);
#if defined(_OPENMP)
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);  // one arena's worth of scratch, no other thread's caches
#endif
  const int W = plan.width();
  const detail::SpreadLayout<Dim> layout(plan.fine_size(), W, (W + 3) / 4 * 4);
  // The sorted copy, alone: N records and bucket indices, one offset per bucket.
  double sorted = heap_in_use();
  {
    detail::SortedPoints<Dim> copy;
    detail::sort_by_bucket<Dim>(detail::as_view(p), detail::WeightScale(detail::as_view(p)), layout, copy);
    sorted = heap_in_use() - sorted;
    // (at least its records and indices: a sort that allocated nothing would pass)
    REQUIRE(sorted >= static_cast<double>(N) * (8.0 * (Dim + 1) + 4.0));
  }
  const double before = heap_in_use();
  { const Spectrum<Dim> s = plan(p); }
  const double held = heap_in_use() - before - sorted;
#if defined(_OPENMP)
  omp_set_num_threads(threads);
#endif
  const double estimate = detail::fast_memory_bytes(Dim, plan.fine_size(), plan.width());
  INFO(Dim << "-D, K = " << K << ", tol = " << tol << ", N = " << N << ": held " << held << " B, estimate " << estimate);
  // An upper bound (what the refusal of large grids relies on): the estimate counts the
  // grid, its transform and three buffers per slab; the heap adds to each allocation its
  // header and alignment (≤ 64 bytes with fftw_malloc's), over ≤ 4·16 slab vectors (three
  // buffers and the crowded footprints), the two FFT arrays and the sorted copy's five
  // vectors.
  CHECK(held <= estimate + 64.0 * (4 * 16 + 7));
  // Not far above: every slab has its sum buffer, so held ≥ grid + one buffer per slab
  // and the estimate ≤ 3·held; when every slab is crowded all three buffers exist and
  // the estimate is what is held, to the allocator's headers and the bucket offsets
  // (one 8-byte word per bucket, < 0.5 %), less the row group the model adds for each
  // slab boundary that may fall inside one (these uniform points balance on whole
  // groups: three buffers of S − 1 groups' rows).
  CHECK(estimate <= 3.0 * held);
  const double inside_groups = Dim == 1 ? 0.0
                                        : 3.0 * 8.0 * static_cast<double>((layout.slabs - 1) * detail::SpreadLayout<Dim>::rows_per_bucket * layout.row_cells());
  if (crowded) CHECK(std::abs(estimate - inside_groups - held) <= 0.005 * held);
}

TEST_CASE("the fast evaluator's memory estimate bounds what an evaluation allocates", "[fast][memory]") {
  check_memory_estimate<1>(100000, 1e-6, 10, false);
  check_memory_estimate<1>(3000, 1e-12, 1000000, false);
  check_memory_estimate<2>(256, 1e-6, 10, false);
  check_memory_estimate<2>(256, 1e-6, 1000000, false);
  // 2·10^6 points on a fine grid of about 80²: every slab has crowded buckets (their
  // points times the buckets a cell sees exceed kPlainContributions).
  check_memory_estimate<2>(12, 1e-12, 2000000, true);
  check_memory_estimate<3>(32, 1e-6, 10, false);
  check_memory_estimate<3>(20, 1e-12, 200000, false);
}
#endif

TEST_CASE("fast_spectrum caches its plans until cleared", "[fast]") {
  const auto p = patterns::Poisson<2>{5}(3000, 0);
  const FrequencyGrid<2> grid(33);
  clear_fast_plan_cache();
  CHECK(fast_plan_cache_size() == 0);
  const Spectrum<2> first = fast_spectrum(p, grid, 1e-8);
  const Spectrum<2> second = fast_spectrum(p, grid, 1e-8);  // the cached plan
  CHECK(fast_plan_cache_size() == 1);
  clear_fast_plan_cache();
  CHECK(fast_plan_cache_size() == 0);
  const Spectrum<2> third = fast_spectrum(p, grid, 1e-8);  // a new plan, the same choices
  for (std::size_t f = 0; f < grid.size(); ++f) {
    REQUIRE(second[f] == first[f]);
    REQUIRE(third[f] == first[f]);
  }
}

namespace {

/// fold_buffer_row with `assign` on a row of NaNs, then another row added, against the
/// same on a zeroed row without it: the same bits in every cell (a cell it failed to
/// assign stays NaN).
template <int Dim>
void check_fold_assign(std::int64_t n, int W) {
  const detail::SpreadLayout<Dim> layout(n, W, (W + 3) / 4 * 4);
  const auto cells = static_cast<std::size_t>(layout.row_cells());
  const RandomStream s(11, static_cast<std::uint64_t>(Dim), 0);
  std::vector<double> first(cells), second(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    first[c] = s.uniform(c) - 0.5;
    second[c] = (s.uniform(cells + c) - 0.5) * 1e-3;
  }
  const std::size_t row = Dim == 2 ? static_cast<std::size_t>(n) : static_cast<std::size_t>(n * n);
  std::vector<double> added(row, 0.0), assigned(row, std::numeric_limits<double>::quiet_NaN());
  detail::fold_buffer_row<Dim>(first.data(), layout, added.data(), false);
  detail::fold_buffer_row<Dim>(first.data(), layout, assigned.data(), true);
  detail::fold_buffer_row<Dim>(second.data(), layout, added.data(), false);
  detail::fold_buffer_row<Dim>(second.data(), layout, assigned.data(), false);
  std::size_t differ = 0;
  for (std::size_t c = 0; c < row; ++c) differ += std::memcmp(&added[c], &assigned[c], sizeof(double)) != 0;
  INFO(Dim << "-D, n = " << n << ", W = " << W);
  CHECK(differ == 0);
}

}  // namespace

TEST_CASE("folding a slab row into the grid by assignment gives the bits of zeroing and adding", "[fast][fold]") {
  for (int W : {2, 7, 16}) {
    check_fold_assign<2>(40, W);
    check_fold_assign<3>(36, W);
  }
}

namespace {

/// N points within ±0.02 of the seam on every axis (as bench/compare_nufft.py's "seam"
/// class): all of them in the first and last rows of the fine grid.
template <int Dim>
SamplingPattern<Dim> seam_band(std::size_t N, std::uint64_t seed) {
  const RandomStream s(seed, 0, Dim);
  PointMatrix<Dim> x(Dim, static_cast<Eigen::Index>(N));
  Eigen::VectorXd w(static_cast<Eigen::Index>(N));
  for (std::size_t i = 0; i < N; ++i) {
    for (int j = 0; j < Dim; ++j) {
      const double v = 0.04 * s.uniform(i * Dim + static_cast<std::size_t>(j)) - 0.02;
      x(j, static_cast<Eigen::Index>(i)) = v < 0.0 ? std::min(1.0 + v, detail::kBelowOne) : v;
    }
    w[static_cast<Eigen::Index>(i)] = s.uniform(N * Dim + i) - 0.35;
  }
  return SamplingPattern<Dim>(std::move(x), std::move(w));
}

}  // namespace

namespace {

/// SpreadLayout::balance on a pattern: slab s starts at the boundary nearest to where
/// the work so far is s/S of the total, so each slab holds less than total/S plus one
/// step's work (a row group, or a bucket where a group holds more
/// than 1.5 shares; clamps aside, which these inputs do not reach). Checked against
/// the work recounted here, beside the equal rows it replaces; and the spectrum against
/// the exact one at a sample of frequencies, within its bound.
template <int Dim>
void check_balance(const SamplingPattern<Dim>& p, std::int64_t K, double tol, bool split_groups, double gain) {
  const FastSpectrum<Dim> plan(FrequencyGrid<Dim>(K), tol, p.size());
  const int W = plan.width();
  detail::SpreadLayout<Dim> layout(plan.fine_size(), W, (W + 3) / 4 * 4);
  const detail::SpreadLayout<Dim> equal = layout;
  detail::SortedPoints<Dim> sorted;
  detail::sort_by_bucket<Dim>(detail::as_view(p), detail::WeightScale(detail::as_view(p)), layout, sorted);
  layout.balance(sorted.bucket_start);
  REQUIRE(layout.slabs >= 4);
  double quads = std::ceil(W / 4.0);
  for (int j = 1; j < Dim; ++j) quads *= W;
  const double group_cells = static_cast<double>(detail::SpreadLayout<Dim>::rows_per_bucket * layout.row_cells()) / 8.0;
  auto work = [&](std::int64_t b0, std::int64_t b1) {  // of buckets [b0, b1)
    return static_cast<double>(sorted.bucket_start[static_cast<std::size_t>(b1)] - sorted.bucket_start[static_cast<std::size_t>(b0)]) * quads +
           group_cells * static_cast<double>(b1 - b0) / static_cast<double>(layout.sub_buckets);
  };
  const std::int64_t step = split_groups ? 1 : layout.sub_buckets;
  double largest_step = 0.0;
  for (std::int64_t b = 0; b < layout.buckets; b += step) largest_step = std::max(largest_step, work(b, b + step));
  const double share = work(0, layout.buckets) / static_cast<double>(layout.slabs);
  double balanced = 0.0, before = 0.0;
  std::int64_t rows = 0, inside = 0;
  CHECK(layout.slab_first_bucket(0) == 0);
  CHECK(layout.slab_first_bucket(layout.slabs) == layout.buckets);
  for (std::int64_t s = 0; s < layout.slabs; ++s) {
    CHECK(layout.slab_first_bucket(s + 1) > layout.slab_first_bucket(s));
    inside += layout.slab_first_bucket(s + 1) % layout.sub_buckets != 0;
    const double w = work(layout.slab_first_bucket(s), layout.slab_first_bucket(s + 1));
    CHECK(w == Approx(layout.slab_work[static_cast<std::size_t>(s)]).epsilon(1e-9));
    balanced = std::max(balanced, w);
    before = std::max(before, work(equal.slab_first_bucket(s), equal.slab_first_bucket(s + 1)));
    rows += layout.slab_rows(s);
  }
  INFO(Dim << "-D: share " << share << ", largest step " << largest_step << ", balanced max " << balanced
           << ", equal rows max " << before << ", boundaries inside a group " << inside);
  CHECK((inside > 0) == split_groups);
  CHECK(balanced < share + largest_step);
  CHECK(before > gain * balanced);
  // The rows the slab buffers hold together: n + S·W and a group's rows per boundary
  // inside a group, within what fast_memory_bytes counts.
  CHECK(rows == layout.n + layout.slabs * W + inside * detail::SpreadLayout<Dim>::rows_per_bucket);
  const auto fast = plan(p);
  const double mass = oracle::mass(p);
  const FrequencyGrid<Dim> grid(K);
  // About 16 frequencies all over the grid, within the plan's bound plus the reference's
  // allowance the other fast tests give (kDirectAccuracy; this long-double oracle is far
  // more accurate).
  for (std::size_t f = 0; f < grid.size(); f += 16411)
    CHECK(std::abs(fast[f] - oracle::spectrum<Dim>(p, grid.frequency(f))) <= (plan.error_bound() + detail::kDirectAccuracy) * mass);
}

}  // namespace

TEST_CASE("slabs share the spreading work where points crowd the seam", "[fast][balance]") {
  // 2-D: the band's points lie in about 40 rows, five row groups, one of them with
  // more than 1.5 shares: with equal rows they fall into the first and last slabs;
  // balanced, between the buckets of those groups.
  check_balance<2>(seam_band<2>(200000, 3), 256, 1e-9, true, 3.0);
  // 3-D: within ±0.02 of the seam on a 128³ grid every point's taps start in the same
  // row group, so only boundaries between its buckets (2 × 2 tiles of 8 × 8 cells) can
  // share it out.
  check_balance<3>(seam_band<3>(100000, 4), 32, 1e-9, true, 1.9);
  // Uniform points: whole groups, and no worse than equal rows.
  check_balance<2>(patterns::Poisson<2>{5}(200000, 0), 256, 1e-9, false, 0.9);
}

namespace {

/// The bucket sort against its definition: bucket b holds exactly the points whose
/// leftmost taps fall in it, in index order (weights w_i = i + 1, scaled by a power of
/// two, so a record's weight names its point), whatever the thread count and however
/// the ranges' lengths fall (N = 2^16 + 3 cuts into ranges of unequal lengths).
template <int Dim>
void check_sort_order(const SamplingPattern<Dim>& shape, std::int64_t n, int W) {
  const std::size_t N = shape.size();
  Eigen::VectorXd w(static_cast<Eigen::Index>(N));
  for (std::size_t i = 0; i < N; ++i) w[static_cast<Eigen::Index>(i)] = static_cast<double>(i + 1);
  const SamplingPattern<Dim> p(shape.points(), std::move(w));
  const detail::SpreadLayout<Dim> layout(n, W, (W + 3) / 4 * 4);
  const detail::WeightScale scale(detail::as_view(p));
  // Each point's bucket, from its taps (the definition the spreading relies on).
  std::vector<std::size_t> count(static_cast<std::size_t>(layout.buckets), 0), bucket_of(N);
  for (std::size_t i = 0; i < N; ++i) {
    std::int64_t c[3] = {0, 0, 0};
    for (int j = 0; j < Dim; ++j) c[j] = detail::leftmost_tap(p.point(i)[j], static_cast<double>(n), 0.5 * W).left;
    const std::int64_t row = layout.wrap_row(c[Dim - 1]);
    const std::int64_t b = layout.bucket_of(row, Dim == 3 ? c[1] + layout.halo : 0, Dim >= 2 ? c[0] + layout.halo : 0);
    bucket_of[i] = static_cast<std::size_t>(b);
    ++count[bucket_of[i]];
  }
#if defined(_OPENMP)
  const int threads_before = omp_get_max_threads();
#endif
  for (int threads : {1, 2, 3}) {
#if defined(_OPENMP)
    omp_set_num_threads(threads);
#else
    if (threads > 1) break;
#endif
    detail::SortedPoints<Dim> sorted;
    detail::sort_by_bucket<Dim>(detail::as_view(p), scale, layout, sorted);
    std::size_t misplaced = 0, out_of_order = 0, wrong_count = 0;
    for (std::size_t b = 0; b < count.size(); ++b) {
      const std::size_t first = sorted.bucket_start[b], last = sorted.bucket_start[b + 1];
      wrong_count += last - first != count[b];
      for (std::size_t r = first; r < last; ++r) {
        const auto i = static_cast<std::size_t>(scale.restore(sorted.w(r))) - 1;
        misplaced += i >= N || bucket_of[i] != b;
        if (r > first) out_of_order += !(sorted.w(r) > sorted.w(r - 1));
      }
    }
    INFO(Dim << "-D, N = " << N << ", threads " << threads);
    CHECK(wrong_count == 0);
    CHECK(misplaced == 0);
    CHECK(out_of_order == 0);
  }
#if defined(_OPENMP)
  omp_set_num_threads(threads_before);
#endif
}

}  // namespace

TEST_CASE("the bucket sort puts each point in its bucket, in index order, for any thread count", "[fast][sort]") {
  constexpr std::size_t N = (std::size_t{1} << 16) + 3;
  check_sort_order<1>(seam_band<1>(N, 8), 4096, 9);  // a few hot buckets
  check_sort_order<2>(seam_band<2>(N, 9), 256, 7);
  check_sort_order<2>(patterns::Poisson<2>{6}(N, 0), 256, 12);
  check_sort_order<3>(patterns::Poisson<3>{7}(N, 0), 48, 8);
}

#if FREQMC_CPU_DISPATCH
namespace {

/// The spreading's two versions (a build for a CPU without AVX2: the baseline loop and
/// its AVX2 + FMA version, which spread_slab chooses on this CPU) into every slab of a
/// layout, cell by cell. Both compute each tap by Horner's rule in degree d from the
/// same coefficients (|s| ≤ 1, so |tap| ≤ H = max_j Σ_r |c_rj|, and its rounding is at
/// most γ_2d·H with or without fusing), a term w·Π taps (Dim more roundings) and a cell
/// as a sum of at most N terms in the same order (γ_N of Σ|terms|). So each version is
/// within (Dim·2d + Dim + N)·u·H^Dim·Σ|w| of the exact cells (first order in u), and
/// the two within twice that (Higham, Accuracy and Stability, §3.1 and §5.1). A tap
/// in the wrong cell, or a wrong offset, is a difference of the order of |w|.
template <int Dim, int W>
void check_spreading_versions(const SamplingPattern<Dim>& p, std::int64_t n, double sigma) {
  constexpr int Lanes = (W + 3) / 4 * 4;
  const detail::KernelPolynomials poly(detail::es_kernel(W, sigma), Lanes, detail::kernel_degree(W));
  detail::SpreadLayout<Dim> layout(n, W, Lanes);
  detail::SortedPoints<Dim> sorted;
  detail::sort_by_bucket<Dim>(detail::as_view(p), detail::WeightScale(detail::as_view(p)), layout, sorted);
  layout.balance(sorted.bucket_start);
  double H = 0.0, mass = 0.0;
  for (int j = 0; j < Lanes; ++j) {
    double h = 0.0;
    for (int r = 0; r <= poly.degree; ++r) h += std::abs(poly.coefficients[static_cast<std::size_t>(r * Lanes + j)]);
    H = std::max(H, h);
  }
  for (std::size_t i = 0; i < p.size(); ++i) mass += std::abs(sorted.w(i));
  const double u = 0x1.0p-53;
  const double allowed = 2.0 * (Dim * 2.0 * poly.degree + Dim + static_cast<double>(p.size())) * u * std::pow(H, Dim) * mass;
  double worst = 0.0, largest = 0.0;
  for (std::int64_t s = 0; s < layout.slabs; ++s) {
    const std::int64_t rows = layout.slab_rows(s), b0 = layout.slab_first_bucket(s), b1 = layout.slab_first_bucket(s + 1);
    const auto cells = static_cast<std::size_t>(rows * layout.row_cells()) + Lanes;
    std::vector<double> baseline(cells, 0.0), avx2(cells, 0.0);
    const std::size_t first = sorted.bucket_start[static_cast<std::size_t>(b0)], last = sorted.bucket_start[static_cast<std::size_t>(b1)];
    const std::int64_t row0 = layout.bucket_row(b0);
    detail::spread_slab_loop<Dim, W, Lanes>(sorted, first, last, row0, rows, layout, poly, baseline.data());
    detail::spread_slab_avx2<Dim, W, Lanes>(sorted, first, last, row0, rows, layout, poly, avx2.data());
    for (std::size_t c = 0; c < cells; ++c) {
      worst = std::max(worst, std::abs(baseline[c] - avx2[c]));
      largest = std::max(largest, std::abs(baseline[c]));
    }
  }
  INFO(Dim << "-D, n = " << n << ", W = " << W << ": H = " << H << ", Σ|w| = " << mass << ", largest cell " << largest
           << ", worst difference " << worst << ", allowed " << allowed);
  CHECK(largest > 0.01 * mass / static_cast<double>(p.size()));  // the points were spread
  CHECK(worst <= allowed);
}

}  // namespace

TEST_CASE("the spreading's AVX2 + FMA version agrees with its baseline to rounding", "[fast][dispatch]") {
  if (!detail::cpu_runs_avx2_fma()) {
    WARN("this CPU has no AVX2 + FMA: only the baseline spreading runs here");
    return;
  }
  check_spreading_versions<1, 7>(patterns::Poisson<1>{2}(3000, 0), 600, 2.0);
  check_spreading_versions<1, 16>(seam_band<1>(3000, 5), 600, 2.0);
  check_spreading_versions<2, 6>(patterns::Poisson<2>{3}(3000, 0), 96, 2.0);
  check_spreading_versions<2, 13>(seam_band<2>(3000, 6), 96, 2.0);
  check_spreading_versions<3, 8>(patterns::Poisson<3>{4}(2000, 0), 40, 2.0);
  check_spreading_versions<3, 15>(seam_band<3>(2000, 7), 40, 2.0);
}
#endif

#if defined(_OPENMP)
TEST_CASE("fast spectra are bit-identical for any thread count", "[fast][openmp]") {
  const auto p = patterns::Poisson<2>{3}(200000, 0);
  const FastSpectrum<2> plan(FrequencyGrid<2>(60), 1e-9, p.size());
  omp_set_num_threads(1);
  const auto one = plan(p);
  omp_set_num_threads(2);
  const auto two = plan(p);
  omp_set_num_threads(3);
  const auto three = plan(p);
  for (std::size_t f = 0; f < one.size(); ++f) {
    REQUIRE(one[f] == two[f]);
    REQUIRE(one[f] == three[f]);
  }
  // 1-D and 3-D, above the size (2^16) from which the bucket sort runs on every thread.
  auto same_for_thread_counts = [](const auto& pattern, const auto& grid) {
    using P = std::decay_t<decltype(pattern)>;
    const FastSpectrum<P::dimension> plan(grid, 1e-9, pattern.size());
    omp_set_num_threads(1);
    const auto a = plan(pattern);
    omp_set_num_threads(3);
    const auto b = plan(pattern);
    for (std::size_t f = 0; f < a.size(); ++f) REQUIRE(a[f] == b[f]);
  };
  same_for_thread_counts(patterns::Poisson<1>{3}(100000, 0), FrequencyGrid<1>(5000));
  // Points crowding the seam: slabs of unequal rows (SpreadLayout::balance).
  same_for_thread_counts(seam_band<2>(200000, 4), FrequencyGrid<2>(100));
  same_for_thread_counts(seam_band<3>(100000, 5), FrequencyGrid<3>(12));
  // Called from inside a parallel region (the inner team may have one thread) and with
  // dynamic teams: the same bits, since no step relies on the team's size.
  {
    const auto p2 = patterns::Jittered<2>{5}(512 * 512, 0);
    const FastSpectrum<2> plan2(FrequencyGrid<2>(16), 1e-10, p2.size());
    omp_set_num_threads(2);
    const auto top = plan2(p2);
    std::vector<Spectrum<2>> inner(2, Spectrum<2>(FrequencyGrid<2>(16)));
#pragma omp parallel num_threads(2)
    inner[static_cast<std::size_t>(omp_get_thread_num())] = plan2(p2);
    omp_set_dynamic(1);
    const auto dynamic = plan2(p2);
    omp_set_dynamic(0);
    for (std::size_t f = 0; f < top.size(); ++f) {
      REQUIRE(inner[0][f] == top[f]);
      REQUIRE(inner[1][f] == top[f]);
      REQUIRE(dynamic[f] == top[f]);
    }
  }
  same_for_thread_counts(patterns::Poisson<3>{3}(100000, 0), FrequencyGrid<3>(12));
  omp_set_num_threads(2);
}
#endif

TEST_CASE("spectrum() chooses: exact when asked, fast when it is faster and accurate enough", "[fast][spectrum]") {
  const auto p = patterns::Poisson<2>{4}(20000, 0);
  const FrequencyGrid<2> grid(64);
  const Spectrum<2> exact = direct_spectrum(p, grid);
  const double mass = oracle::mass(p);
  // tol = 0 is exact: the same bits as the direct evaluator.
  const Spectrum<2> zero = spectrum(p, grid, 0.0);
  for (std::size_t f = 0; f < grid.size(); ++f) REQUIRE(zero[f] == exact[f]);
  // Below the fast path's reach (1e-15), exact too.
  const Spectrum<2> tight = spectrum(p, grid, 1e-15);
  for (std::size_t f = 0; f < grid.size(); ++f) REQUIRE(tight[f] == exact[f]);
  // 20 000 points × 16 641 frequencies: the fast path is cheaper, and within tol.
  for (double tol : {1e-3, 1e-8, 1e-12}) {
    const Spectrum<2> s = spectrum(p, grid, tol);
    const double err = relative_error(s, exact, mass);
    INFO("tol " << tol << ": error " << err);
    CHECK(err <= tol + detail::kDirectAccuracy);
    CHECK(err > 0.0);  // it did take the fast path
  }
  // A handful of points: direct is cheaper, and chosen (exact bits).
  const auto few = patterns::Poisson<2>{4}(5, 0);
  const Spectrum<2> d = spectrum(few, FrequencyGrid<2>(8), 1e-6), e = direct_spectrum(few, FrequencyGrid<2>(8));
  for (std::size_t f = 0; f < d.size(); ++f) REQUIRE(d[f] == e[f]);
  CHECK_THROWS_AS(spectrum(p, grid, -1.0), freqmc::invalid_argument);
}
