// SPDX-License-Identifier: MIT
// spectrum/fftw.hpp: plans, their cache, thread safety, wisdom, errors.
#include <freqmc/core/random.hpp>
#include <freqmc/spectrum/fftw.hpp>

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>
#include <thread>
#include <vector>

#include "oracle.hpp"

using namespace freqmc;

namespace {

/// The DFT by definition in long double, exact phases: X(k) = Σ_m x(m) e^{−2πi k·m/n}
/// over row-major dims, for r2c.
std::vector<std::complex<long double>> naive_r2c(const std::vector<double>& x, const std::vector<int>& dims) {
  std::size_t total = 1;
  for (int d : dims) total *= static_cast<std::size_t>(d);
  const int last = dims.back(), half = last / 2 + 1;
  std::vector<std::complex<long double>> out(total / static_cast<std::size_t>(last) * half);
  for (std::size_t o = 0; o < out.size(); ++o) {
    // Output multi-index (row-major, last axis halved).
    std::vector<long> k(dims.size());
    std::size_t rest = o;
    k.back() = static_cast<long>(rest % half);
    rest /= half;
    for (int j = static_cast<int>(dims.size()) - 2; j >= 0; --j) {
      k[j] = static_cast<long>(rest % dims[j]);
      rest /= dims[j];
    }
    oracle::LongSum re, im;
    for (std::size_t m = 0; m < total; ++m) {
      std::size_t r = m;
      long double t = 0;
      for (int j = static_cast<int>(dims.size()) - 1; j >= 0; --j) {
        const long mj = static_cast<long>(r % dims[j]);
        r /= dims[j];
        t += static_cast<long double>((k[j] * mj) % dims[j]) / dims[j];
      }
      const long double a = 2 * oracle::kPi * t;
      re.add(x[m] * std::cos(a));
      im.add(-x[m] * std::sin(a));
    }
    out[o] = {re.value(), im.value()};
  }
  return out;
}

}  // namespace

TEST_CASE("r2c plans agree with the DFT by definition (relative RMS error ≤ 1e-15)", "[fftw]") {
  // FFTW's error grows like u·log2(n) in RMS (Frigo & Johnson 2005): below 1e-15 here.
  for (const std::vector<int>& dims : std::vector<std::vector<int>>{{1}, {7}, {64}, {9, 10}, {6, 5, 4}}) {
    const auto plan = fftw::plan(fftw::Kind::real_to_complex, dims);
    fftw::AlignedArray<double> in(plan->real_size());
    fftw::AlignedArray<std::complex<double>> out(plan->complex_size());
    std::vector<double> x(plan->real_size());
    const RandomStream s(1, dims.size(), static_cast<std::uint32_t>(plan->real_size()));
    for (std::size_t i = 0; i < x.size(); ++i) in[i] = x[i] = s.uniform(i) - 0.5;
    plan->execute(in.data(), out.data());
    const auto exact = naive_r2c(x, dims);
    long double err = 0, norm = 0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
      err += std::norm(std::complex<long double>(out[i].real(), out[i].imag()) - exact[i]);
      norm += std::norm(exact[i]);
    }
    INFO("dims " << dims.size() << "-D, " << plan->real_size() << " cells");
    CHECK(static_cast<double>(std::sqrt(err / norm)) <= 1e-15);
    for (std::size_t i = 0; i < x.size(); ++i) REQUIRE(in[i] == x[i]);  // r2c keeps its input
  }
}

TEST_CASE("c2c and c2r plans invert each other up to the size", "[fftw]") {
  const std::vector<int> dims = {12, 10};
  const auto forward = fftw::plan(fftw::Kind::real_to_complex, dims);
  const auto backward = fftw::plan(fftw::Kind::complex_to_real, dims);
  fftw::AlignedArray<double> x(forward->real_size()), y(forward->real_size());
  fftw::AlignedArray<std::complex<double>> X(forward->complex_size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.37 * i) + 0.1;
  forward->execute(x.data(), X.data());
  backward->execute(X.data(), y.data());
  for (std::size_t i = 0; i < x.size(); ++i) REQUIRE(std::abs(y[i] / 120.0 - x[i]) <= 1e-15);
  const auto cf = fftw::plan(fftw::Kind::complex_forward, {8});
  const auto cb = fftw::plan(fftw::Kind::complex_backward, {8});
  fftw::AlignedArray<std::complex<double>> a(8), b(8), c(8);
  for (int i = 0; i < 8; ++i) a[i] = {double(i), 1.0 - i};
  cf->execute(a.data(), b.data());
  cb->execute(b.data(), c.data());
  for (int i = 0; i < 8; ++i) REQUIRE(std::abs(c[i] / 8.0 - a[i]) <= 1e-15);
}

TEST_CASE("plans are cached by their key and refuse misuse with a clear error", "[fftw]") {
  const auto a = fftw::plan(fftw::Kind::real_to_complex, {16, 16});
  CHECK(a == fftw::plan(fftw::Kind::real_to_complex, {16, 16}));
  CHECK(a != fftw::plan(fftw::Kind::complex_to_real, {16, 16}));
  CHECK(a != fftw::plan(fftw::Kind::real_to_complex, {16, 18}));
  CHECK(a != fftw::plan(fftw::Kind::real_to_complex, {16, 16}, fftw::Rigor::measure));
  fftw::clear_plan_cache();
  CHECK(a != fftw::plan(fftw::Kind::real_to_complex, {16, 16}));  // a new plan; `a` still works
  fftw::AlignedArray<double> in(256);
  fftw::AlignedArray<std::complex<double>> out(16 * 9 + 1);
  CHECK_NOTHROW(a->execute(in.data(), out.data()));
  CHECK_THROWS_WITH(a->execute(in.data() + 1, out.data()), Catch::Matchers::Contains("aligned"));
  CHECK_THROWS_AS(a->execute(out.data(), out.data()), freqmc::invalid_argument);  // wrong kind
  // Plans are made out of place: one array for both sides is refused, not run.
  CHECK_THROWS_WITH(a->execute(reinterpret_cast<double*>(out.data()), out.data()), Catch::Matchers::Contains("out of place"));
  const auto c2c = fftw::plan(fftw::Kind::complex_forward, {16});
  CHECK_THROWS_WITH(c2c->execute(out.data(), out.data()), Catch::Matchers::Contains("out of place"));
  CHECK_NOTHROW(c2c->execute(out.data(), out.data() + 16));
  CHECK_THROWS_AS(fftw::Plan(fftw::Kind::real_to_complex, {0}), freqmc::invalid_argument);
  CHECK_THROWS_AS(fftw::Plan(fftw::Kind::real_to_complex, {}), freqmc::invalid_argument);
}

TEST_CASE("a plan FFTW cannot make is an fft_error, not a crash, and wisdom round-trips", "[fftw]") {
  // Wisdom-only planning of a size no plan was measured for yields FFTW's NULL plan.
  CHECK_THROWS_AS(fftw::Plan(fftw::Kind::real_to_complex, {4099}, fftw::Rigor::wisdom_only), fft_error);
  // Measure a plan, export the wisdom, forget it, import it: wisdom-only planning works.
  { fftw::Plan measured(fftw::Kind::real_to_complex, {4099}, fftw::Rigor::measure); }
  const std::string path = "freqmc_test_wisdom.txt";
  fftw::export_wisdom(path);
  fftw_forget_wisdom();
  CHECK_THROWS_AS(fftw::Plan(fftw::Kind::real_to_complex, {4099}, fftw::Rigor::wisdom_only), fft_error);
  fftw::import_wisdom(path);
  CHECK_NOTHROW(fftw::Plan(fftw::Kind::real_to_complex, {4099}, fftw::Rigor::wisdom_only));
  std::remove(path.c_str());
  CHECK_THROWS_AS(fftw::import_wisdom("/nonexistent/wisdom"), fft_error);
}

TEST_CASE("planning from many threads at once is serialized and gives correct plans", "[fftw][threads]") {
  // Eight threads plan and run transforms of overlapping sizes concurrently, through
  // the cache and around it; every result must equal a plan made alone.
  std::atomic<int> wrong{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([t, &wrong] {
      for (int r = 0; r < 20; ++r) {
        const int n = 8 + (t * 7 + r * 3) % 23;
        const auto cached = fftw::plan(fftw::Kind::real_to_complex, {n, n + 1});
        const fftw::Plan own(fftw::Kind::real_to_complex, {n, n + 1});
        fftw::AlignedArray<double> in(cached->real_size());
        fftw::AlignedArray<std::complex<double>> a(cached->complex_size()), b(cached->complex_size());
        for (std::size_t i = 0; i < in.size(); ++i) in[i] = std::cos(0.1 * i + t);
        cached->execute(in.data(), a.data());
        own.execute(in.data(), b.data());
        for (std::size_t i = 0; i < a.size(); ++i)
          if (a[i] != b[i]) ++wrong;
      }
    });
  for (auto& th : threads) th.join();
  CHECK(wrong == 0);
}

namespace {
std::atomic<int> lock_calls{0};
std::mutex custom_mutex;
}  // namespace

TEST_CASE("an application can install its own planner lock", "[fftw]") {
  fftw::set_planner_lock({[](void*) {
                            ++lock_calls;
                            custom_mutex.lock();
                          },
                          [](void*) { custom_mutex.unlock(); }, nullptr});
  const int before = lock_calls;
  { fftw::Plan p(fftw::Kind::real_to_complex, {33}); }  // plan and destroy: two locked sections
  CHECK(lock_calls - before == 2);
  fftw::set_planner_lock({});
  { fftw::Plan p(fftw::Kind::real_to_complex, {33}); }
  CHECK(lock_calls - before == 2);
  CHECK_THROWS_AS(fftw::set_planner_lock({[](void*) {}, nullptr, nullptr}), freqmc::invalid_argument);
}

TEST_CASE("a batched transform kept to a band gives the whole transform's bits on it", "[fftw][batched]") {
  // The band |k_j| ≤ κ (the last axis' index in [0, κ], the others' in [0, κ] ∪
  // [n − κ, n)) is the whole transform's there, within rounding (both within
  // 8·log2(N)·u·Σ|x| of the truth, Higham §24.1, so of each other within twice that:
  // batches that start elsewhere may get other codelets). Outside it the output is not
  // the transform (checked to differ, so that the test sees the pruning).
  RandomSequence random(RandomStream(9, 0));
  // (1100 rows: the column pass goes through a buffer, kBufferedLength; κ = 5 keeps
  // fewer columns than its batch, κ = 9 a batch and a rest.)
  for (const std::vector<int>& dims : {std::vector<int>{40, 36}, {24, 20, 30}, {17, 16, 9}, {1100, 30}})
    for (const int kept : {1, 5, 7, 9}) {
      if (kept == 9 && dims.back() < 30) continue;  // the band would be everything
      const fftw::BatchedRealTransform whole(dims), band(dims, fftw::Rigor::estimate, kept);
      fftw::AlignedArray<double> x(whole.real_size());
      double mass = 0;
      for (std::size_t i = 0; i < x.size(); ++i) mass += std::abs(x[i] = random.uniform() - 0.3);
      const double bound = 2 * 8 * std::log2(static_cast<double>(x.size())) * 0x1.0p-53 * mass;
      fftw::AlignedArray<std::complex<double>> a(whole.complex_size()), b(whole.complex_size());
      whole.execute(x.data(), a.data());
      band.execute(x.data(), b.data());
      const int rank = static_cast<int>(dims.size()), H = dims.back() / 2 + 1;
      auto inside = [&](int j, int index) { return j == rank - 1 ? index <= kept : index <= kept || index >= dims[static_cast<std::size_t>(j)] - kept; };
      std::size_t in_band = 0, differ = 0;
      for (std::size_t flat = 0; flat < a.size(); ++flat) {
        std::size_t rest = flat;
        bool keep = true;
        for (int j = rank - 1; j >= 0; --j) {
          const int extent = j == rank - 1 ? H : dims[static_cast<std::size_t>(j)];
          keep = keep && (j == 0 || inside(j, static_cast<int>(rest % static_cast<std::size_t>(extent))));
          rest /= static_cast<std::size_t>(extent);
        }
        if (keep) {
          ++in_band;
          REQUIRE(std::abs(a[flat] - b[flat]) <= bound);
        } else {
          differ += std::abs(a[flat] - b[flat]) > bound;
        }
      }
      CHECK(in_band > 0);
      CHECK(differ > 0);
    }
}

TEST_CASE("batched real transforms equal the plain plan within rounding", "[fftw][batched]") {
  // Each output of a length-N FFT carries a rounding error of at most about
  // c·log2(N)·u·Σ|x_i| (Higham, "Accuracy and Stability of Numerical Algorithms",
  // §24.1, c small): both transforms within 8·log2(N)·u·Σ|x| of the truth, so of each
  // other within twice that. Sizes odd and even, not multiples of the batch, 2-D and 3-D;
  // columns longer than kBufferedLength, which go through a buffer (a batch and a rest:
  // 21 → 11 columns, 8 + 3; 3-D, 5 → 3 × 3 lines, a rest alone).
  static_assert(fftw::BatchedRealTransform::kBufferedLength < 1030, "the sizes below reach the buffered pass");
  RandomSequence random(RandomStream(8, 0));
  for (const std::vector<int>& dims : {std::vector<int>{5, 7}, {16, 12}, {33, 40}, {1, 9}, {9, 10, 11}, {12, 12, 12}, {3, 1, 17},
                                       {1030, 21}, {1027, 3, 5}, {2048, 16}}) {
    const fftw::BatchedRealTransform batched(dims);
    const auto plain = fftw::plan(fftw::Kind::real_to_complex, dims);
    REQUIRE(batched.real_size() == plain->real_size());
    REQUIRE(batched.complex_size() == plain->complex_size());
    fftw::AlignedArray<double> x(plain->real_size()), copy(plain->real_size());
    fftw::AlignedArray<std::complex<double>> a(plain->complex_size()), b(plain->complex_size());
    double mass = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = copy[i] = random.uniform() - 0.3;
      mass += std::abs(x[i]);
    }
    batched.execute(x.data(), a.data());
    plain->execute(copy.data(), b.data());
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    const double bound = 2 * 8 * std::log2(static_cast<double>(x.size())) * 0x1.0p-53 * mass;
    INFO("dims " << dims.size() << "-D, first " << dims[0] << ": worst " << worst << ", bound " << bound);
    CHECK(worst <= bound);
    // The input is not modified (it is the caller's fine grid).
    bool same = true;
    for (std::size_t i = 0; i < x.size(); ++i) same = same && x[i] == copy[i];
    CHECK(same);
  }
  CHECK_THROWS_WITH(fftw::BatchedRealTransform({64}), Catch::Matchers::Contains("rank 2 or 3"));
  CHECK_THROWS_WITH(fftw::BatchedRealTransform({8, 8}, fftw::Rigor::estimate, -1), Catch::Matchers::Contains("kept"));
  const fftw::BatchedRealTransform t({8, 8});
  fftw::AlignedArray<double> x(64);
  fftw::AlignedArray<std::complex<double>> y(40);
  CHECK_THROWS_WITH(t.execute(x.data(), reinterpret_cast<std::complex<double>*>(x.data())), Catch::Matchers::Contains("distinct"));
  CHECK_THROWS_WITH(t.execute(x.data() + 1, y.data()), Catch::Matchers::Contains("aligned"));
  CHECK_NOTHROW(t.execute(x.data(), y.data()));
}
