// SPDX-License-Identifier: MIT
// Sweeps and rates: the fit recovers known slopes with its stated coverage, shards
// merge to the bits of one run (and survive JSON), the spectral prediction matches
// measured errors, and known rates come out of real sweeps.
#include <catch2/catch.hpp>

#include <freqmc/fft.hpp>
#include <freqmc/analysis/convergence.hpp>
#include <freqmc/analysis/spectral_mse.hpp>
#include <freqmc/freqmc.hpp>
#ifdef FREQMC_HAVE_JSON
#include <freqmc/analysis/convergence_json.hpp>
#endif

#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

using namespace freqmc;

namespace {

// A standard normal from two uniforms (Box–Muller).
double normal(RandomSequence& random) {
  const double u = 1.0 - random.uniform(), v = random.uniform();
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * 3.14159265358979323846 * v);
}

bool same_bits(const RunningMoments& a, const RunningMoments& b) {
  const auto x = a.state(), y = b.state();
  return x.n == y.n && x.mean == y.mean && x.m2 == y.m2 && x.m3 == y.m3 && x.m4 == y.m4;
}

}  // namespace

TEST_CASE("the rate fit recovers known slopes and its interval covers as stated", "[convergence][fit]") {
  // Synthetic variances v_i = c·N_i^−α·e^{ε_i}, ε_i ~ N(0, s_i²) with s_i the stated
  // relative error: the fit's 95 % interval must contain α in at least 95 % of 4000 data
  // sets. With exact weights the plain interval covers 95 % exactly; the widening by
  // √(χ²/dof) when χ²/dof > 1 makes it conservative (measured 95.4–96.4 %). Misses of
  // an exact 95 % interval are binomial(4000, 0.05), mean 200, SD 13.8: at most
  // 200 + 4.5 SD (one-sided α ≈ 3e-6), and not so few that the interval is useless
  // (at least 100: coverage below 97.5 %).
  RandomSequence random(RandomStream(31, 0, 0, StreamDomain::integrand));
  for (const double alpha : {1.0, 1.5, 2.0, 3.0}) {
    int misses = 0;
    double mean_alpha = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      std::vector<double> N, v, se;
      for (int m = 4; m <= 16; ++m) {
        const double n = std::ldexp(1.0, m), s = 0.05 + 0.01 * m;  // relative errors 9 % … 21 %
        const double value = 3.0 * std::pow(n, -alpha) * std::exp(s * normal(random));
        N.push_back(n);
        v.push_back(value);
        se.push_back(s * value);
      }
      const RateFit fit = fit_rate(N, v, se);
      misses += !fit.contains(alpha);
      mean_alpha += fit.alpha / 4000;
    }
    INFO("alpha " << alpha << ": misses " << misses << " of 4000, mean fitted " << mean_alpha);
    CHECK(misses <= 200 + 4.5 * 13.8);
    CHECK(misses >= 100);
    CHECK(std::abs(mean_alpha - alpha) < 0.01);
  }
  // A curve that is not a power law shows χ²/dof ≫ 1, and its interval then comes from
  // the scatter about the line, not from the stated errors: doubling them changes
  // nothing (were it from the stated errors, it would double).
  std::vector<double> N, v, se;
  for (int m = 4; m <= 16; ++m) {
    const double n = std::ldexp(1.0, m);
    N.push_back(n);
    v.push_back(1 / n + 100 / (n * n * n));  // slope 3 turning into slope 1
    se.push_back(0.01 * v.back());
  }
  const RateFit bent = fit_rate(N, v, se);
  INFO("bent curve: alpha " << bent.alpha << " ± " << bent.alpha_error << ", chi2/dof " << bent.chi2_per_dof);
  CHECK(bent.chi2_per_dof > 10);
  std::vector<double> doubled = se;
  for (double& e : doubled) e *= 2;
  CHECK(fit_rate(N, v, doubled).alpha_error == Approx(bent.alpha_error).epsilon(1e-12));
  CHECK_THROWS_WITH(fit_rate({1, 2}, {1, 1}, {0.1, 0.1}), Catch::Matchers::Contains("3 points"));
}

TEST_CASE("sweep shards merge to the bits of one run and survive JSON", "[convergence][shards]") {
  const std::vector<SweepSampler<2>> samplers = {sweep_sampler("poisson", patterns::Poisson<2>{4}),
                                                 sweep_sampler("jittered", patterns::Jittered<2>{4})};
  const std::vector<SweepIntegrand<2>> integrands = {
      sweep_integrand("gaussian", integrands::Gaussian<2>::isotropic(Point<2>(0.3, 0.6), 0.1)),
      sweep_integrand("disk", integrands::Disk(Point<2>(0.5, 0.5), 0.25))};
  const std::vector<std::uint64_t> Ns = {16, 64, 256};
  const SweepResult whole = run_sweep(samplers, integrands, Ns, 0, 50);
  SweepResult a = run_sweep(samplers, integrands, Ns, 0, 17), b = run_sweep(samplers, integrands, Ns, 17, 20),
              c = run_sweep(samplers, integrands, Ns, 37, 13);
  SweepResult merged = c;  // out of order on purpose
  merged.merge(a);
  merged.merge(b);
  REQUIRE(merged.cells.size() == whole.cells.size());
  for (std::size_t i = 0; i < whole.cells.size(); ++i) {
    INFO(whole.cells[i].sampler << " × " << whole.cells[i].integrand << " at N = " << whole.cells[i].N);
    CHECK(merged.cells[i].same_key(whole.cells[i]));
    CHECK(merged.cells[i].realizations == whole.cells[i].realizations);
    CHECK(merged.cells[i].errors == whole.cells[i].errors);
    CHECK(same_bits(merged.cells[i].moments(), whole.cells[i].moments()));
    CHECK(merged.cells[i].mse() == whole.cells[i].mse());
  }
#ifdef FREQMC_HAVE_JSON
  std::stringstream json;
  write_sweep_json(json, merged);
  const SweepResult back = read_sweep_json(json);
  REQUIRE(back.cells.size() == whole.cells.size());
  for (std::size_t i = 0; i < whole.cells.size(); ++i) {
    CHECK(back.cells[i].same_key(whole.cells[i]));
    CHECK(back.cells[i].errors == whole.cells[i].errors);
    CHECK(back.cells[i].realizations == whole.cells[i].realizations);
  }
#endif
  // Overlapping shards are refused: their union would count a realization twice.
  SweepResult twice = a;
  CHECK_THROWS_WITH(twice.merge(a), Catch::Matchers::Contains("share realization"));
  // Realization ranges that wrap, and names JSON could not hold, are refused.
  CHECK_THROWS_WITH(run_sweep(samplers, integrands, Ns, ~std::uint64_t{0} - 3, 10), Catch::Matchers::Contains("overflow"));
  const std::vector<SweepSampler<2>> quoted = {sweep_sampler("a\"b", patterns::Poisson<2>{4})};
  CHECK_THROWS_WITH(run_sweep(quoted, integrands, Ns, 0, 2), Catch::Matchers::Contains("quote"));
#ifdef FREQMC_HAVE_JSON
  SweepResult renamed = a;
  renamed.cells[0].sampler = "x\\y";
  std::stringstream bad;
  CHECK_THROWS_AS(write_sweep_json(bad, renamed), invalid_argument);
#endif
}

TEST_CASE("the spectral prediction matches measured errors of stationary samplers", "[convergence][prediction]") {
  // Stationary samplers (independent points; jitter and Sobol' under a random toroidal
  // shift) × integrands (a Gaussian bump, a disk, a random family of bumps), N = 64.
  // Measured MSE over R = 4000 realizations against the prediction from E P(k) over 400
  // other realizations (K = 48): |measured − predicted| within 4.42 combined standard
  // errors, two-sided α = 1e-5 per check, 9 checks. The white tail beyond K is small
  // for the bump and is added; for the disk the tail is ‖f‖² − Σ_K |f̂|².
  const std::size_t N = 64;
  const FrequencyGrid<2> grid(48);
  const auto bump = integrands::Gaussian<2>::isotropic(Point<2>(0.35, 0.6), 0.12);
  const integrands::Disk disk(Point<2>(0.5, 0.45), 0.3);
  auto bumps = [](std::uint64_t r) {
    RandomStream s(5, r, 0, StreamDomain::integrand);
    return integrands::Gaussian<2>::isotropic(Point<2>(s.uniform(0), s.uniform(1)), 0.08 + 0.1 * s.uniform(2));
  };
  const FamilyPower<2> family = family_power(bumps, grid, 0, 4000);
  CHECK_THROWS_AS(family_power(bumps, grid, 0, 0), invalid_argument);
  auto check = [&](const char* name, const auto& generator) {
    const ExpectedPower<2> power = expected_power(generator, N, grid, 10000, 400, 1e-12);
    const std::vector<SweepSampler<2>> samplers = {sweep_sampler(name, generator)};
    const std::vector<SweepIntegrand<2>> integrands = {sweep_integrand("bump", bump), sweep_integrand("disk", disk),
                                                       sweep_family("bumps", bumps)};
    const SweepResult result = run_sweep(samplers, integrands, {N}, 0, 4000);
    const SpectralPrediction predictions[] = {
        spectral_mse(power, N, integrand_power(bump, grid), -1),
        spectral_mse(power, N, integrand_power(disk, grid), disk.squared_norm()),
        spectral_mse(power, N, family.power, -1)};
    const char* names[] = {"bump", "disk", "bumps"};
    for (int j = 0; j < 3; ++j) {
      const SweepCell& cell = *result.find(name, names[j], N);
      const double measured = cell.mse(), predicted = predictions[j].mse();
      const double error = std::hypot(cell.mse_standard_error(), predictions[j].band_error);
      INFO(name << " × " << names[j] << ": measured " << measured << " ± " << cell.mse_standard_error()
                << ", predicted " << predicted << " ± " << predictions[j].band_error << " (tail " << predictions[j].tail << ")");
      CHECK(std::abs(measured - predicted) < 4.42 * error);
    }
  };
  check("independent", patterns::Poisson<2>{9});
  check("jittered + shift", patterns::CranleyPatterson<patterns::Jittered<2>>{{9}, 9});
  check("sobol + shift", patterns::CranleyPatterson<patterns::Sobol<2>>{{9}, 9});
}

TEST_CASE("known rates come out of short sweeps", "[convergence][rates]") {
  // Independent points: Var = σ²/N exactly, α = 1. Jittered 2-D on a smooth bump: α = 2
  // (Durand 2011 §4; the bump's spectrum decays fast). 1-D jitter on a smooth function:
  // α = 3. 256 realizations per N; the fitted 99 % interval must contain the rate.
  const auto bump = integrands::Gaussian<2>::isotropic(Point<2>(0.4, 0.55), 0.15);
  const std::vector<SweepSampler<2>> samplers = {sweep_sampler("poisson", patterns::Poisson<2>{2}),
                                                 sweep_sampler("jittered", patterns::Jittered<2>{2})};
  const SweepResult two = run_sweep(samplers, std::vector<SweepIntegrand<2>>{sweep_integrand("bump", bump)},
                                    {64, 256, 1024, 4096}, 0, 256);
  const RateFit poisson = two.rate("poisson", "bump", 0, 0.99), jitter = two.rate("jittered", "bump", 0, 0.99);
  const auto smooth = integrands::Gaussian<1>::isotropic(Point<1>(0.4), 0.15);
  const SweepResult one =
      run_sweep(std::vector<SweepSampler<1>>{sweep_sampler("jittered", patterns::Jittered<1>{2})},
                std::vector<SweepIntegrand<1>>{sweep_integrand("bump", smooth)}, {64, 256, 1024, 4096, 16384}, 0, 256);
  const RateFit jitter1 = one.rate("jittered", "bump", 0, 0.99);
  INFO("poisson " << poisson.alpha << " ± " << poisson.alpha_error << ", jittered 2-D " << jitter.alpha << " ± "
                  << jitter.alpha_error << ", jittered 1-D " << jitter1.alpha << " ± " << jitter1.alpha_error);
  CHECK(poisson.contains(1.0));
  CHECK(jitter.contains(2.0));
  CHECK(jitter1.contains(3.0));
  // The interval is as narrow as 256 realizations allow. Each variance estimate has
  // relative SD σ = √(2/255) = 0.0886 (Gaussian errors: the mean of N ≥ 64 values), so
  // the slope over ln N = ln 64 … ln 4096 (Σ(x − x̄)² = 5·ln²4 = 9.61) has SD
  // σ/√9.61 = 0.0286, and the 99 % half-width is 2.576·0.0286 = 0.074, widened by
  // √(χ²/dof) when the points scatter more than their errors say. χ² with 2 degrees of
  // freedom exceeds 13.8 (χ²/dof > 6.9) with probability 10⁻³: so the half-width stays
  // below 0.074·√6.9 = 0.194 but for a chance of 10⁻³.
  CHECK(poisson.alpha_error < 0.194);
}
