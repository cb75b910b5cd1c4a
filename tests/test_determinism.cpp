// SPDX-License-Identifier: MIT
// Every parallel path gives the same bits for any thread count, called at top level or
// from inside a user's parallel region (a `single`, every thread of a team, nested
// teams), with dynamic teams, and whatever Eigen::setNbThreads() says (DESIGN §4: fixed
// reduction orders). This file is built with OpenMP whenever the compiler has it, so the
// README's test command runs it; without OpenMP it checks std::thread callers only.
#include <freqmc/fft.hpp>
#include <freqmc/freqmc.hpp>
#include <freqmc/analysis/power.hpp>
#include <freqmc/spectrum/spectrum.hpp>

#include <catch2/catch.hpp>

#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace freqmc;

namespace {

using Bits = std::vector<double>;

template <int Dim>
Bits bits_of(const Spectrum<Dim>& s) {
  Bits b(2 * s.size());
  std::memcpy(b.data(), s.data(), b.size() * sizeof(double));
  return b;
}
template <int Dim>
Bits bits_of(const PowerSpectrum<Dim>& s) {
  return Bits(s.data(), s.data() + s.size());
}

/// Runs `compute` in each calling context and requires the bits of the first, one thread
/// at top level, from every other.
void same_bits_in_every_context(const std::string& what, const std::function<Bits()>& compute) {
  INFO(what);
  std::vector<std::pair<std::string, Bits>> runs;
#if defined(_OPENMP)
  const int threads = omp_get_max_threads();
  const int dynamic = omp_get_dynamic();
  const int levels = omp_get_max_active_levels();
  for (int t : {1, 2, 3}) {
    omp_set_num_threads(t);
    runs.emplace_back("top level, " + std::to_string(t) + " threads", compute());
  }
  omp_set_num_threads(2);
  {
    Bits single;
#pragma omp parallel num_threads(2)
#pragma omp single
    single = compute();
    runs.emplace_back("inside a parallel region's single", std::move(single));
  }
  {
    std::vector<Bits> each(2);
#pragma omp parallel num_threads(2)
    each[static_cast<std::size_t>(omp_get_thread_num())] = compute();
    runs.emplace_back("every thread of a team, thread 0", std::move(each[0]));
    runs.emplace_back("every thread of a team, thread 1", std::move(each[1]));
  }
  {
    omp_set_max_active_levels(2);  // nested teams really run
    Bits nested;
#pragma omp parallel num_threads(2)
#pragma omp single
    nested = compute();
    omp_set_max_active_levels(levels);
    runs.emplace_back("nested parallelism enabled", std::move(nested));
  }
  omp_set_dynamic(1);
  runs.emplace_back("dynamic teams", compute());
  omp_set_dynamic(dynamic);
  Eigen::setNbThreads(3);
  runs.emplace_back("Eigen::setNbThreads(3)", compute());
  Eigen::setNbThreads(0);
  omp_set_num_threads(threads);
#else
  runs.emplace_back("top level", compute());
#endif
  {
    Bits other;
    std::thread t([&] { other = compute(); });
    t.join();
    runs.emplace_back("another std::thread", std::move(other));
  }
  const Bits& first = runs.front().second;
  for (const auto& [context, bits] : runs) {
    INFO("context: " << context);
    REQUIRE(bits.size() == first.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < bits.size(); ++i) differ += std::memcmp(&bits[i], &first[i], sizeof(double)) != 0;
    CHECK(differ == 0);
  }
}

}  // namespace

TEST_CASE("exact spectra are the same bits in every calling context", "[determinism][direct]") {
  // Sizes above one chunk and one segment, so that every parallel loop has work to share.
  const auto p1 = patterns::Poisson<1>{3}(40000, 0);
  const auto p2 = patterns::Jittered<2>{5}(128 * 128, 0);
  const auto p3 = patterns::Poisson<3>{7}(20000, 0);
  same_bits_in_every_context("direct 1-D", [&] { return bits_of(direct_spectrum(p1, FrequencyGrid<1>(3000))); });
  same_bits_in_every_context("direct 2-D", [&] { return bits_of(direct_spectrum(p2, FrequencyGrid<2>(40))); });
  same_bits_in_every_context("direct 3-D", [&] { return bits_of(direct_spectrum(p3, FrequencyGrid<3>(9))); });
  same_bits_in_every_context("direct at real frequencies", [&] {
    Eigen::Matrix<double, 2, Eigen::Dynamic> omega(2, 500);
    for (Eigen::Index m = 0; m < omega.cols(); ++m) omega.col(m) << 0.37 * m, -1234.5 + 3.1 * m;
    const Eigen::VectorXcd s = direct_spectrum(p2, FrequencyList<2>(omega));
    return Bits(reinterpret_cast<const double*>(s.data()), reinterpret_cast<const double*>(s.data()) + 2 * s.size());
  });
}

TEST_CASE("fast spectra are the same bits in every calling context", "[determinism][fast]") {
  // N ≥ 2^16: the bucket sort runs on every thread.
  const auto p1 = patterns::Poisson<1>{3}(100000, 0);
  const auto p2 = patterns::Poisson<2>{4}(100000, 0);
  const auto p3 = patterns::Poisson<3>{5}(100000, 0);
  const FastSpectrum<1> plan1(FrequencyGrid<1>(5000), 1e-9, p1.size());
  const FastSpectrum<2> plan2(FrequencyGrid<2>(60), 1e-9, p2.size());
  const FastSpectrum<3> plan3(FrequencyGrid<3>(12), 1e-9, p3.size());
  same_bits_in_every_context("fast 1-D", [&] { return bits_of(plan1(p1)); });
  same_bits_in_every_context("fast 2-D", [&] { return bits_of(plan2(p2)); });
  same_bits_in_every_context("fast 3-D", [&] { return bits_of(plan3(p3)); });
  // A fine grid of more than 1024 rows: the FFT's column pass through per-thread buffers.
  typename FastSpectrum<2>::Options coarse;
  coarse.upsampling = 1.25;
  const FastSpectrum<2> plan_wide(FrequencyGrid<2>(420), 1e-6, 2000, coarse);
  REQUIRE(plan_wide.fine_size() > fftw::BatchedRealTransform::kBufferedLength);
  const auto few = patterns::Poisson<2>{6}(2000, 0);
  same_bits_in_every_context("fast 2-D, a long column pass", [&] { return bits_of(plan_wide(few)); });
  same_bits_in_every_context("fast_spectrum (cached plans)", [&] { return bits_of(fast_spectrum(p2, FrequencyGrid<2>(33), 1e-7)); });
}

TEST_CASE("periodograms and expected power are the same bits in every calling context", "[determinism][power]") {
  const auto p = patterns::Jittered<2>{9}(64 * 64, 0);
  same_bits_in_every_context("exact periodogram", [&] { return bits_of(periodogram(p, FrequencyGrid<2>(24))); });
  same_bits_in_every_context("fast periodogram", [&] { return bits_of(periodogram(p, FrequencyGrid<2>(24), 1e-8)); });
  same_bits_in_every_context("exact expected power", [&] {
    return bits_of(expected_power(patterns::Jittered<2>{9}, 32 * 32, FrequencyGrid<2>(16), 0, 3).mean());
  });
}
